#include "world/world_objects.h"

#include "support/number_format.h"
#include "world/file_io.h"
#include "world/world_loader.h"
#include "world/yaml_fields.h"

#include <algorithm>
#include <map>

namespace rcl::verifier {

namespace detail {

void rejectUnknownWorldKeys(const Fields& top) {
  top.rejectUnknown({"map", "truth", "octomap", "robot", "start", "objects", "user_inputs"});
}

std::vector<WorldObject> readObjects(const Fields& top) {
  std::vector<WorldObject> objects;
  const auto list = top.find("objects");
  if (!list) {
    return objects;
  }
  if (!list->IsSequence()) {
    top.fail("objects", "expected a list of objects, got " + describe(*list), *list);
  }
  std::map<std::string, std::size_t, std::less<>> seen;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const YAML::Node item = (*list)[i];
    const std::string prefix = "objects[" + std::to_string(i) + "]";
    const Fields fields(top.file(), item, prefix);
    fields.rejectUnknown({"name", "x", "y", "z", "size", "visible"});
    WorldObject object;
    object.name = fields.text("name");
    if (const auto [it, inserted] = seen.emplace(object.name, i); !inserted) {
      fields.fail("name",
                  "duplicate object name '" + object.name + "' (also objects[" +
                      std::to_string(it->second) + "])",
                  fields.require("name"));
    }
    object.x = fields.number("x");
    object.y = fields.number("y");
    object.z = fields.number("z");
    const std::vector<double> size = fields.numbers("size", 3, "[sx, sy, sz]");
    if (*std::min_element(size.begin(), size.end()) <= 0) {
      fields.fail("size",
                  "sizes must be positive, got [" + formatNumber(size[0], NumberFormat::yaml()) +
                      ", " + formatNumber(size[1], NumberFormat::yaml()) + ", " +
                      formatNumber(size[2], NumberFormat::yaml()) + "]",
                  fields.require("size"));
    }
    object.sizeX = size[0];
    object.sizeY = size[1];
    object.sizeZ = size[2];
    object.visible = fields.boolean("visible", true);
    objects.push_back(std::move(object));
  }
  return objects;
}

} // namespace detail

std::vector<WorldObject> loadWorldObjects(const std::filesystem::path& worldFile) {
  const YAML::Node root = detail::loadYamlMapping(worldFile, kMaxWorldYamlBytes);
  const detail::Fields top(detail::displayPath(worldFile), root, "");
  detail::rejectUnknownWorldKeys(top);
  return detail::readObjects(top);
}

} // namespace rcl::verifier
