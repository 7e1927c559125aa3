#pragma once
// The one error every world loader throws (world-and-runtime.md: "a clear error naming the file,
// the field and the problem; never a crash, never a half-loaded world").
//
// A loader either returns a complete value or throws LoadError; it never returns something
// partly filled in. what() reads, for example:
//   house.yaml: field 'resolution': expected a positive number, got 'abc'
//   house.pgm: line 7: expected a sample value, got 'x'
//   robot.urdf: not a valid URDF: Error reading end tag.

#include <stdexcept>
#include <string>

namespace rcl::verifier {

class LoadError : public std::runtime_error {
public:
  /// `file` is the path as the user would recognise it (relative paths stay relative);
  /// `field` is a dotted path into a YAML file ("robot.arm.tip", "objects[2].size", 0-based) or
  /// empty; `line` is 1-based, 0 when unknown. With a field, what() names the field; without
  /// one, it names the line when there is one.
  LoadError(std::string file, std::string field, std::string problem, int line = 0);

  /// An error with a place in the file but no field (PGM text, XML, YAML syntax).
  static LoadError atLine(std::string file, int line, std::string problem);

  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }
  int line() const { return line_; }

private:
  std::string file_;
  std::string field_;
  std::string problem_;
  int line_ = 0;
};

} // namespace rcl::verifier
