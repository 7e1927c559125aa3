// rcl-fuzz-{map-image,map-yaml,urdf,octomap,world}: one loader of verifier/world per binary
// (RCL_FUZZ_WORLD_KIND selects it). The loaders take paths, so the input is written to a file in
// a private temporary folder that also holds the tests' world fixtures (tests/data/world), so a
// fuzzed world or map YAML can name real files.
//
// Invariant beyond no crash (CONTRIBUTING: "errors from user input never crash and never
// half-load"): a loader returns a complete value or throws LoadError; any other exception is a
// bug. A loaded grid has a positive size within kMaxMapCells.
#include "world/load_error.h"
#include "world/map_loader.h"
#include "world/map_metadata.h"
#include "world/octomap_loader.h"
#include "world/urdf_loader.h"
#include "world/world_loader.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <typeinfo>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

enum Kind { MapImage, MapYaml, Urdf, Octomap, WorldYaml };
constexpr Kind kKind = static_cast<Kind>(RCL_FUZZ_WORLD_KIND);

fs::path& folder() {
  static fs::path path;
  return path;
}

void removeFolder() {
  std::error_code ignored;
  fs::remove_all(folder(), ignored);
}

void write(const fs::path& file, const uint8_t* data, size_t size) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

void require(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "invariant broken: %s\n", what);
    std::abort();
  }
}

void checkGrid(const rcl::verifier::OccupancyGrid& grid) {
  require(grid.width() > 0 && grid.height() > 0 && grid.size() <= rcl::verifier::kMaxMapCells,
          "a loaded grid has an impossible size");
}

void load(const fs::path& file) {
  using namespace rcl::verifier;
  switch (kKind) {
  case MapImage:
  case MapYaml:
    checkGrid(loadMap(kKind == MapImage ? folder() / "image_map.yaml" : file));
    break;
  case Urdf: {
    RobotSpec spec;
    spec.urdf = file;
    spec.armRoot = "arm_base_link";
    spec.armTip = "tcp_link";
    spec.gripperJoint = "finger_joint";
    (void)loadRobotModel(spec);
    break;
  }
  case Octomap:
    require(loadOctomap(file) != nullptr, "loadOctomap returned null");
    break;
  case WorldYaml: {
    const World world = loadWorld(file);
    checkGrid(world.map);
    checkGrid(world.truth);
    break;
  }
  }
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  folder() = fs::temp_directory_path() / ("rcl-fuzz-world-" + std::to_string(::getpid()));
  fs::create_directories(folder());
  for (const auto& entry : fs::directory_iterator(RCL_WORLD_TEST_DATA)) {
    fs::copy_file(entry.path(), folder() / entry.path().filename(),
                  fs::copy_options::overwrite_existing);
  }
  std::ofstream(folder() / "image_map.yaml")
      << "image: fuzzed_image\nresolution: 0.5\norigin: [-1.0, -1.0, 0.0]\nnegate: 0\n"
         "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  std::atexit(removeFolder);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const char* const kNames[] = {"fuzzed_image", "fuzzed_map.yaml", "fuzzed.urdf",
                                       "fuzzed.bt", "fuzzed_world.yaml"};
  const fs::path file = folder() / kNames[kKind];
  write(file, data, size);
  try {
    load(file);
  } catch (const rcl::verifier::LoadError&) {
    // the expected outcome for most inputs
  } catch (const std::exception& e) {
    std::fprintf(stderr, "invariant broken: a loader threw %s: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
  return 0;
}
