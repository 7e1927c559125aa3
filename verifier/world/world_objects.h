#pragma once
// The `objects:` list of a world file (world_loader.h's format) without the rest of the world:
// the YAML is read and its top-level keys and every object checked exactly as loadWorld checks
// them, but nothing the file names (map, truth, OctoMap, URDF) is opened. The language server
// completes object names from it (lsp/server/world_objects.h) and so links only this and
// yaml-cpp, not the libraries loadWorld needs (issue 16: rcl-lsp's start-up).

#include "world/world.h"

#include <filesystem>
#include <vector>

namespace rcl::verifier {

/// The objects of `worldFile`, in file order; LoadError when the file, its top-level keys or an
/// object is wrong. A world whose map or robot does not load still lists its objects.
std::vector<WorldObject> loadWorldObjects(const std::filesystem::path& worldFile);

namespace detail {

class Fields;

/// Rejects top-level keys a world file does not have (a misspelt `objetcs:`).
void rejectUnknownWorldKeys(const Fields& top);

/// The `objects:` list of the world file whose top-level mapping is `top` (empty without one).
std::vector<WorldObject> readObjects(const Fields& top);

} // namespace detail

} // namespace rcl::verifier
