#pragma once
// The layers of the picture, each one SVG group, drawn bottom to top in this order.

#include "picture/map_layer.h"
#include "picture/picture.h"
#include "picture/picture_style.h"

#include <string>
#include <vector>

namespace rcl::verifier::picture_detail {

std::string mapLayer(const OccupancyGrid& map, const Frame& f, const MapLayer& layer);

std::string objectsLayer(const Frame& f, const std::vector<PictureObject>& objects);

std::string motionLayers(const Frame& f, const PictureInput& input);

/// g#clearance: each motion's nearest obstacle point and its margin.
std::string clearanceLayer(const Frame& f, const PictureInput& input);

std::string exploreLayer(const Frame& f, const PictureInput& input);

std::string suspensionLayer(const Frame& f, const PictureInput& input);

std::string failureLayer(const Frame& f, const PictureInput& input);

std::string startLayer(const Frame& f, const PictureInput& input);

} // namespace rcl::verifier::picture_detail
