#include "world/map_loader.h"

#include "support/number_format.h"
#include "world/file_io.h"
#include "world/image_reader.h"
#include "world/load_error.h"
#include "world/pixel_to_cell.h"
#include "world/yaml_fields.h"

#include <cmath>

namespace rcl::verifier {
namespace {

constexpr std::uintmax_t kMaxYamlBytes = 1u << 20; // a map YAML is a handful of lines

double threshold(const detail::Fields& fields, std::string_view key) {
  const YAML::Node node = fields.require(key);
  const double value =
      detail::toNumber(node, fields.file(), fields.path(key), "a number between 0 and 1");
  if (value < 0 || value > 1) {
    fields.fail(
        key, "expected a number between 0 and 1, got " + formatNumber(value, NumberFormat::yaml()),
        node);
  }
  return value;
}

/// Converts decoded rows into cells, flipping rows so that the last image row is grid row 0.
class GridSink final : public detail::ImageSink {
public:
  explicit GridSink(const MapMetadata& metadata) : metadata_(metadata) {}

  void begin(const detail::ImageInfo& info) override {
    info_ = info;
    // As ROS 1's image_loader.cpp: trinary mode averages every channel, alpha included;
    // scale and raw average the colour channels and use alpha only for transparency.
    colourChannels_ =
        info.hasAlpha() && metadata_.mode != MapMode::Trinary ? info.channels - 1 : info.channels;
    cells_.assign(static_cast<std::size_t>(info.width) * info.height, OccupancyGrid::kUnknown);
    // A grey image without alpha (every Nav2 map): a cell is a function of one sample, so it
    // is looked up, where converting each of a large map's million pixels was a tenth of a
    // whole `rclc verify`. The table holds exactly what cellOf gives.
    table_.clear();
    if (info.channels == 1 && !info.hasAlpha() && info.maxValue <= 65535) {
      table_.resize(static_cast<std::size_t>(info.maxValue) + 1);
      for (std::size_t v = 0; v < table_.size(); ++v) {
        table_[v] = cellOf(static_cast<int>(v), false);
      }
    }
  }

  void row(int row, std::span<const std::uint16_t> samples) override {
    const std::size_t gridRow = static_cast<std::size_t>(info_.height - 1 - row);
    std::int8_t* out = cells_.data() + gridRow * info_.width;
    const int channels = info_.channels;
    if (!table_.empty()) {
      for (int x = 0; x < info_.width; ++x) {
        const std::uint16_t v = samples[x];
        out[x] = v < table_.size() ? table_[v] : cellOf(v, false);
      }
      return;
    }
    for (int x = 0; x < info_.width; ++x) {
      const std::uint16_t* pixel = samples.data() + static_cast<std::size_t>(x) * channels;
      int sum = 0;
      for (int k = 0; k < colourChannels_; ++k) {
        sum += pixel[k];
      }
      const bool transparent = info_.hasAlpha() && pixel[channels - 1] == 0;
      out[x] = cellOf(sum, transparent);
    }
  }

  OccupancyGrid finish() {
    return OccupancyGrid(info_.width, info_.height, metadata_.resolution, metadata_.origin,
                         std::move(cells_));
  }

private:
  // A pixel from the sum of its colour channels and whether it is transparent.
  std::int8_t cellOf(int sum, bool transparent) const {
    double mean = sum / static_cast<double>(colourChannels_);
    if (info_.maxValue != 255) {
      mean = mean * 255.0 / info_.maxValue;
    }
    return pixelToCell(metadata_, mean, transparent);
  }

  const MapMetadata& metadata_;
  std::vector<std::int8_t> table_; // by sample value, for one-channel images
  detail::ImageInfo info_;
  int colourChannels_ = 1;
  std::vector<std::int8_t> cells_;
};

} // namespace

MapMetadata loadMapMetadata(const std::filesystem::path& yamlPath) {
  const std::string file = detail::displayPath(yamlPath);
  const YAML::Node root = detail::loadYamlMapping(yamlPath, kMaxYamlBytes);
  const detail::Fields fields(file, root, "");

  MapMetadata map;
  const std::string image = fields.text("image");
  map.image = detail::resolveRelativeTo(yamlPath, image);
  map.resolution = fields.positiveNumber("resolution");
  const std::vector<double> origin = fields.numbers("origin", 3, "[x, y, yaw]");
  map.origin = {origin[0], origin[1], origin[2]};
  map.negate = fields.boolean("negate", false);
  map.occupiedThresh = threshold(fields, "occupied_thresh");
  map.freeThresh = threshold(fields, "free_thresh");
  if (map.freeThresh >= map.occupiedThresh) {
    fields.fail("free_thresh",
                "must be less than occupied_thresh (" +
                    formatNumber(map.occupiedThresh, NumberFormat::yaml()) + "), got " +
                    formatNumber(map.freeThresh, NumberFormat::yaml()),
                fields.require("free_thresh"));
  }
  if (const auto mode = fields.find("mode")) {
    const std::string name = mode->IsScalar() ? mode->Scalar() : std::string();
    if (name == "trinary") {
      map.mode = MapMode::Trinary;
    } else if (name == "scale") {
      map.mode = MapMode::Scale;
    } else if (name == "raw") {
      map.mode = MapMode::Raw;
    } else {
      fields.fail("mode",
                  "unknown mode " + detail::describe(*mode) + " (expected trinary, scale or raw)",
                  *mode);
    }
  }
  detail::requireReferencedFile(yamlPath, "image", map.image,
                                detail::lineOf(fields.require("image")));
  return map;
}

OccupancyGrid loadMapImage(const MapMetadata& metadata) {
  GridSink sink(metadata);
  detail::readImage(metadata.image, sink);
  return sink.finish();
}

OccupancyGrid loadMap(const std::filesystem::path& yamlPath) {
  return loadMapImage(loadMapMetadata(yamlPath));
}

} // namespace rcl::verifier
