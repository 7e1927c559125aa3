#pragma once
// Opening and reading the files a world names, with the checks every loader needs: the path
// exists, is a regular file (not a directory), is readable, and is not larger than the caller's
// cap. Every failure is a LoadError naming the file. Internal to world/.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace rcl::verifier::detail {

namespace fs = std::filesystem;

/// How a path appears in messages: as given, lexically normalised ("a/./b.pgm" -> "a/b.pgm").
std::string displayPath(const fs::path& path);

/// "12.3 MB", "512 bytes": sizes in messages.
std::string formatBytes(std::uintmax_t bytes);

/// A path named inside `referencingFile` (map -> image, world -> URDF), relative to its folder
/// unless absolute.
fs::path resolveRelativeTo(const fs::path& referencingFile, const std::string& name);

/// Why `path` cannot be opened as a regular file ("file not found", "is a directory, not a
/// file"), or empty when it looks fine.
std::string regularFileProblem(const fs::path& path);

/// Throws LoadError(file = referencingFile, field) when the file a field names does not exist or
/// is not a regular file, so "map: hose.yaml" is reported where the typo is.
void requireReferencedFile(const fs::path& referencingFile, const std::string& field,
                           const fs::path& target, int line);

/// Reads a whole file that must not exceed `maxBytes`; the size is checked before reading.
std::string readFileCapped(const fs::path& path, std::uintmax_t maxBytes);

/// A file read front to back in pieces (images can be large); closes itself.
class InputFile {
public:
  explicit InputFile(const fs::path& path); // throws LoadError
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  std::FILE* handle() const { return file_; }
  std::uintmax_t size() const { return size_; }
  const std::string& display() const { return display_; }

  /// Reads up to `count` bytes; fewer only at end of file. Throws LoadError on a read error.
  std::size_t read(void* buffer, std::size_t count);
  /// The next byte, or -1 at end of file. Throws LoadError on a read error.
  int get();
  /// Back to the first byte.
  void rewind();
  /// Bytes consumed so far.
  std::uintmax_t position() const { return position_; }

private:
  std::FILE* file_ = nullptr;
  std::uintmax_t size_ = 0;
  std::uintmax_t position_ = 0;
  std::string display_;
};

} // namespace rcl::verifier::detail
