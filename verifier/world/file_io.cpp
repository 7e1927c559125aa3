#include "world/file_io.h"

#include "world/load_error.h"

#include <cerrno>
#include <cstring>
#include <system_error>

namespace rcl::verifier::detail {

std::string displayPath(const fs::path& path) {
  return path.lexically_normal().string();
}

std::string formatBytes(std::uintmax_t bytes) {
  constexpr double kMiB = 1024.0 * 1024.0;
  if (bytes < std::uintmax_t{1024} * 1024) {
    return std::to_string(bytes) + " bytes";
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MB", static_cast<double>(bytes) / kMiB);
  return text;
}

fs::path resolveRelativeTo(const fs::path& referencingFile, const std::string& name) {
  const fs::path target(name);
  if (target.is_absolute()) {
    return target.lexically_normal();
  }
  return (referencingFile.parent_path() / target).lexically_normal();
}

std::string regularFileProblem(const fs::path& path) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (error || !fs::exists(status)) {
    if (error && error != std::errc::no_such_file_or_directory) {
      return "cannot open: " + error.message();
    }
    return "file not found";
  }
  if (fs::is_directory(status)) {
    return "is a directory, not a file";
  }
  if (!fs::is_regular_file(status)) {
    return "is not a regular file";
  }
  return {};
}

void requireReferencedFile(const fs::path& referencingFile, const std::string& field,
                           const fs::path& target, int line) {
  const std::string problem = regularFileProblem(target);
  if (!problem.empty()) {
    throw LoadError(displayPath(referencingFile), field,
                    "'" + displayPath(target) + "': " + problem, line);
  }
}

InputFile::InputFile(const fs::path& path) : display_(displayPath(path)) {
  if (const std::string problem = regularFileProblem(path); !problem.empty()) {
    throw LoadError(display_, "", problem);
  }
  errno = 0;
  file_ = std::fopen(path.c_str(), "rb");
  if (file_ == nullptr) {
    throw LoadError(display_, "", std::string("cannot open: ") + std::strerror(errno));
  }
  std::error_code error;
  size_ = fs::file_size(path, error);
  if (error) {
    size_ = 0;
  }
}

InputFile::~InputFile() {
  if (file_ != nullptr) {
    std::fclose(file_);
  }
}

std::size_t InputFile::read(void* buffer, std::size_t count) {
  const std::size_t got = std::fread(buffer, 1, count, file_);
  position_ += got;
  if (got < count && std::ferror(file_) != 0) {
    throw LoadError(display_, "", std::string("cannot read: ") + std::strerror(errno));
  }
  return got;
}

void InputFile::rewind() {
  std::rewind(file_);
  position_ = 0;
}

int InputFile::get() {
  const int c = std::fgetc(file_);
  if (c == EOF) {
    if (std::ferror(file_) != 0) {
      throw LoadError(display_, "", std::string("cannot read: ") + std::strerror(errno));
    }
    return -1;
  }
  ++position_;
  return c;
}

std::string readFileCapped(const fs::path& path, std::uintmax_t maxBytes) {
  InputFile file(path);
  if (file.size() > maxBytes) {
    throw LoadError(file.display(), "",
                    "file is " + formatBytes(file.size()) + ", larger than the limit of " +
                        formatBytes(maxBytes));
  }
  std::string text;
  text.resize(static_cast<std::size_t>(file.size()));
  std::size_t got = file.read(text.data(), text.size());
  text.resize(got);
  // The size can change between stat and read (or be 0 for special files); read on, capped.
  char chunk[4096];
  while (true) {
    const std::size_t more = file.read(chunk, sizeof chunk);
    if (more == 0) {
      break;
    }
    if (text.size() + more > maxBytes) {
      throw LoadError(file.display(), "",
                      "file is larger than the limit of " + formatBytes(maxBytes));
    }
    text.append(chunk, more);
  }
  return text;
}

} // namespace rcl::verifier::detail
