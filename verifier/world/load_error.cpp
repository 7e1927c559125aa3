#include "world/load_error.h"

#include <utility>

namespace rcl::verifier {
namespace {

std::string compose(const std::string& file, const std::string& field, const std::string& problem,
                    int line) {
  std::string text = file + ": ";
  if (!field.empty()) {
    text += "field '" + field + "': ";
  } else if (line > 0) {
    text += "line " + std::to_string(line) + ": ";
  }
  return text + problem;
}

} // namespace

LoadError::LoadError(std::string file, std::string field, std::string problem, int line)
    : std::runtime_error(compose(file, field, problem, line)), file_(std::move(file)),
      field_(std::move(field)), problem_(std::move(problem)), line_(line) {}

LoadError LoadError::atLine(std::string file, int line, std::string problem) {
  return LoadError(std::move(file), "", std::move(problem), line);
}

} // namespace rcl::verifier
