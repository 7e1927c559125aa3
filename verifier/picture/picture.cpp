// The verification picture: layers drawn bottom to top (map, objects, footprints, paths,
// exploration, suspension, failure, start), a caption under the map and a legend beside it.
#include "picture/picture.h"

#include "picture/layers.h"
#include "picture/legend.h"
#include "picture/map_layer.h"
#include "picture/picture_style.h"
#include "picture/shapes.h"
#include "picture/svg_text.h"

#include <algorithm>
#include <cmath>

namespace rcl::verifier {

using picture_detail::CaptionLine;
using picture_detail::captions;
using picture_detail::exploreLayer;
using picture_detail::failureLayer;
using picture_detail::Frame;
using picture_detail::kCaptionLine;
using picture_detail::kLegendWidth;
using picture_detail::kMapPixels;
using picture_detail::kMaxPixelsPerMetre;
using picture_detail::kPad;
using picture_detail::legend;
using picture_detail::mapLayer;
using picture_detail::motionLayers;
using picture_detail::objectsLayer;
using picture_detail::robotRadius;
using picture_detail::scaleBar;
using picture_detail::startLayer;
using picture_detail::suspensionLayer;
using svg::escape;
using svg::number;

std::string renderVerificationSvg(const World& world, const OccupancyGrid& map,
                                  const PictureInput& input) {
  // The drawn area: the map's corners, widened to take in the start and every path so nothing
  // is cut off when a pose lies outside the map.
  double minX = 1e300, minY = 1e300, maxX = -1e300, maxY = -1e300;
  const auto take = [&](double x, double y) {
    if (std::isfinite(x) && std::isfinite(y)) {
      minX = std::min(minX, x), maxX = std::max(maxX, x);
      minY = std::min(minY, y), maxY = std::max(maxY, y);
    }
  };
  if (!map.empty()) {
    for (const Point2 corner :
         {Point2{0, 0}, Point2{double(map.width()), 0}, Point2{0, double(map.height())},
          Point2{double(map.width()), double(map.height())}}) {
      const Point2 w = map.gridToWorld(corner);
      take(w.x, w.y);
    }
  }
  const double r = robotRadius(input.footprint);
  take(input.start.x - r, input.start.y - r);
  take(input.start.x + r, input.start.y + r);
  for (const auto& round : input.rounds) {
    for (const auto& m : round.motions) {
      for (const auto& p : m.path) {
        take(p.x, p.y);
      }
    }
    for (const auto& e : round.explore) {
      take(e.target.x, e.target.y);
      take(e.goal.x, e.goal.y);
    }
  }
  if (input.failure && input.failure->at) {
    take(input.failure->at->x, input.failure->at->y);
  }
  minX -= 0.3, minY -= 0.3, maxX += 0.3, maxY += 0.3;

  Frame f;
  f.minX = minX;
  f.maxY = maxY;
  const double widthM = maxX - minX;
  const double heightM = maxY - minY;
  f.scale = std::min(kMaxPixelsPerMetre, kMapPixels / std::max(widthM, heightM));
  const double mapW = widthM * f.scale;
  const double mapH = heightM * f.scale;

  const MapLayer layer = buildMapLayer(map, kMaxMapRects);
  const std::vector<CaptionLine> caption = captions(input);
  const double captionTop = f.top + mapH + 34;
  const double width = kPad + mapW + kPad + kLegendWidth;
  const double height =
      std::max(captionTop + caption.size() * kCaptionLine + kPad, f.top + 330 + kPad);

  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + number(width, 0) + "\" height=\"" +
         number(height, 0) + "\" viewBox=\"0 0 " + number(width, 0) + " " + number(height, 0) +
         "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
  out += "<title>" + escape(input.title.empty() ? "rcl verification" : input.title) + "</title>\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#f7f7f7\"/>\n";
  out += "<text id=\"title\" x=\"" + number(kPad) + "\" y=\"" + number(kPad + 14) +
         "\" font-size=\"16\" font-weight=\"bold\">" +
         escape(svg::shorten(input.title.empty() ? "rcl verification" : input.title, 100)) +
         "</text>\n";
  if (!map.empty()) {
    out += mapLayer(map, f, layer);
  }
  out += "<rect x=\"" + number(f.left) + "\" y=\"" + number(f.top) + "\" width=\"" + number(mapW) +
         "\" height=\"" + number(mapH) + "\" fill=\"none\" stroke=\"#808080\"/>\n";
  out += objectsLayer(f, input.objects);
  out += motionLayers(f, input);
  out += clearanceLayer(f, input);
  out += exploreLayer(f, input);
  out += suspensionLayer(f, input);
  out += failureLayer(f, input);
  out += startLayer(f, input);
  out += scaleBar(f, f.left, f.top + mapH + 8);
  out += "<g id=\"caption\" font-size=\"12\">\n";
  for (std::size_t i = 0; i < caption.size(); ++i) {
    out += "<text x=\"" + number(kPad) + "\" y=\"" + number(captionTop + i * kCaptionLine) +
           "\" fill=\"" + std::string(caption[i].colour) + "\">" + escape(caption[i].text) +
           "</text>\n";
  }
  out += "</g>\n";
  out += legend(kPad + mapW + kPad, f.top, world, map, layer);
  return out + "</svg>\n";
}

} // namespace rcl::verifier
