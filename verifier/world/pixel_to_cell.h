#pragma once
// The map_server rule from a pixel to a cell value (ROS 1 map_server/src/image_loader.cpp).
//
// `colourMean` is the mean over the pixel's colour channels on a 0..255 scale (alpha is not a
// colour channel); `transparent` is true when the pixel has an alpha channel whose value is 0.
//   x = colourMean, or 255 - colourMean when negate
//   raw:      v = (int) x; cells hold 0..100 as is, larger values become -1 (unknown), as Nav2
//             does (ROS 1 would wrap them into negative int8 values)
//   p = (255 - x) / 255
//   p > occupied_thresh -> 100; p < free_thresh -> 0 (strict comparisons, trinary and scale)
//   otherwise trinary -> -1; scale -> -1 when transparent, else (int)(1 + 98 * ratio) with
//   ratio = (p - free_thresh) / (occupied_thresh - free_thresh)
// Trinary mode ignores alpha. (ROS 1 and Nav2 average alpha into the mean in trinary mode, which
// turns an opaque 205-grey "unknown" pixel of an RGBA image into free; we do not.)

#include "world/map_metadata.h"

#include <cstdint>

namespace rcl::verifier {

std::int8_t pixelToCell(const MapMetadata& map, double colourMean, bool transparent);

} // namespace rcl::verifier
