#pragma once
// The objects of the world a document runs in, for completing object names inside "...".
// The world is the rcl.world setting, or else the first rcl-world.yaml found in the document's
// folder or above it. Only the file's object list is read (verifier::loadWorldObjects: the same
// checks as the verifier's loader, but no map, URDF or OctoMap is opened, so rcl-lsp does not
// link the libraries that load them); it is cached until the file changes. A world file whose
// object list is wrong is logged once per change and offers no names; one whose map or robot
// is wrong still offers its objects (rcl.runtimeVerify reports that problem).

#include "server/settings.h"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rcl::lsp {

class Logger;

/// The world file for a document at `documentPath` (empty when it names no file).
std::optional<std::filesystem::path> findWorldFile(const std::string& documentPath,
                                                   const Settings& settings);

class WorldObjects {
public:
  explicit WorldObjects(Logger& log) : log_(log) {}

  /// Names of the objects the robot has detected at start (visible ones), in file order.
  std::vector<std::string> objectNames(const std::string& documentPath, const Settings& settings);

private:
  struct Entry {
    std::filesystem::file_time_type modified;
    std::vector<std::string> names;
  };
  Logger& log_;
  std::map<std::filesystem::path, Entry> cache_;
};

} // namespace rcl::lsp
