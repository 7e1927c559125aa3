#include "server/world_objects.h"

#include "transport/logger.h"
#include "world/world_objects.h"

#include <exception>
#include <system_error>

namespace rcl::lsp {

namespace fs = std::filesystem;

std::optional<fs::path> findWorldFile(const std::string& documentPath, const Settings& settings) {
  if (!settings.worldPath.empty()) {
    return fs::path(settings.worldPath);
  }
  if (documentPath.empty() || documentPath.front() != '/') {
    return std::nullopt;
  }
  std::error_code error;
  for (fs::path dir = fs::path(documentPath).parent_path(); !dir.empty(); dir = dir.parent_path()) {
    const fs::path candidate = dir / "rcl-world.yaml";
    if (fs::is_regular_file(candidate, error)) {
      return candidate;
    }
    if (dir == dir.root_path()) {
      break;
    }
  }
  return std::nullopt;
}

std::vector<std::string> WorldObjects::objectNames(const std::string& documentPath,
                                                   const Settings& settings) {
  const auto file = findWorldFile(documentPath, settings);
  if (!file) {
    return {};
  }
  std::error_code error;
  const auto modified = fs::last_write_time(*file, error);
  if (error) {
    log_.warning("world " + file->string() + ": " + error.message());
    return {};
  }
  if (auto it = cache_.find(*file); it != cache_.end() && it->second.modified == modified) {
    return it->second.names;
  }
  Entry entry{modified, {}};
  try {
    for (const verifier::WorldObject& object : verifier::loadWorldObjects(*file)) {
      if (object.visible) {
        entry.names.push_back(object.name);
      }
    }
    log_.info("world " + file->string() + ": " + std::to_string(entry.names.size()) +
              " detected objects");
  } catch (const std::exception& e) {
    log_.warning(std::string("world could not be loaded: ") + e.what());
  }
  cache_[*file] = entry;
  return entry.names;
}

} // namespace rcl::lsp
