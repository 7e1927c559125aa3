#pragma once
// The picture's layout, colours and frame, shared by the files that draw it (picture.cpp puts
// the layers together; shapes.h, layers.h and legend.h draw the parts). Private to
// verifier/picture.

#include "picture/svg_text.h"

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace rcl::verifier::picture_detail {

// Layout, in SVG pixels.
inline constexpr double kMapPixels = 900; // the map's longer side
inline constexpr double kMaxPixelsPerMetre = 200;
inline constexpr double kPad = 16;
inline constexpr double kTitleHeight = 28;
inline constexpr double kLegendWidth = 290;
inline constexpr double kCaptionLine = 16;
inline constexpr std::size_t kCaptionChars = 120;
inline constexpr std::size_t kMaxFootprints = 400; // along all paths, so long runs stay small

// Colours: ROS map_server's greys for the map, then one hue per kind of mark.
inline constexpr std::string_view kFree = "#ffffff";
inline constexpr std::string_view kOccupied = "#262626";
inline constexpr std::string_view kUnknown = "#b4b4b4";
inline constexpr std::string_view kExplore = "#ff7f0e";
inline constexpr std::string_view kSuspend = "#b8860b";
inline constexpr std::string_view kFailure = "#d62728";
inline constexpr std::string_view kDetected = "#3b6fb6";
inline constexpr std::string_view kHidden = "#6b6b6b";
inline constexpr std::string_view kStart = "#008b45";
inline constexpr std::string_view kClearance = "#c2185b";
inline constexpr double kClearanceLabelSpacing = 40; // pixels between clearance labels
inline constexpr std::array<std::string_view, 5> kRoundColours = {"#1f5fbf", "#8e44ad", "#16a085",
                                                                  "#c0392b", "#7f8c1d"};

inline std::string_view roundColour(std::size_t round) {
  return kRoundColours[round % kRoundColours.size()];
}

/// Map frame (metres, y up) to SVG pixels (y down).
struct Frame {
  double minX = 0;
  double maxY = 0;
  double scale = 1;   // pixels per metre
  double left = kPad; // where minX lands
  double top = kPad + kTitleHeight;

  double px(double x) const { return left + (x - minX) * scale; }
  double py(double y) const { return top + (maxY - y) * scale; }
  std::string point(double x, double y) const {
    return svg::number(px(x)) + "," + svg::number(py(y));
  }
};

} // namespace rcl::verifier::picture_detail
