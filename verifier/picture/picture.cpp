// The verification picture: layers drawn bottom to top (map, objects, footprints, paths,
// exploration, suspension, failure, start), a caption under the map and a legend beside it.
#include "picture/picture.h"

#include "picture/map_layer.h"
#include "picture/svg_text.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string_view>

namespace rcl::verifier {

namespace {

using svg::escape;
using svg::number;

// Layout, in SVG pixels.
constexpr double kMapPixels = 900; // the map's longer side
constexpr double kMaxPixelsPerMetre = 200;
constexpr double kPad = 16;
constexpr double kTitleHeight = 28;
constexpr double kLegendWidth = 290;
constexpr double kCaptionLine = 16;
constexpr std::size_t kCaptionChars = 120;
constexpr std::size_t kMaxFootprints = 400; // along all paths, so long runs stay small

// Colours: ROS map_server's greys for the map, then one hue per kind of mark.
constexpr std::string_view kFree = "#ffffff";
constexpr std::string_view kOccupied = "#262626";
constexpr std::string_view kUnknown = "#b4b4b4";
constexpr std::string_view kExplore = "#ff7f0e";
constexpr std::string_view kSuspend = "#b8860b";
constexpr std::string_view kFailure = "#d62728";
constexpr std::string_view kDetected = "#3b6fb6";
constexpr std::string_view kHidden = "#6b6b6b";
constexpr std::string_view kStart = "#008b45";
constexpr std::array<std::string_view, 5> kRoundColours = {"#1f5fbf", "#8e44ad", "#16a085",
                                                           "#c0392b", "#7f8c1d"};

std::string_view roundColour(std::size_t round) {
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
  std::string point(double x, double y) const { return number(px(x)) + "," + number(py(y)); }
};

Point2 transformed(const Pose2D& pose, double bx, double by) {
  const double c = std::cos(pose.yaw);
  const double s = std::sin(pose.yaw);
  return {pose.x + c * bx - s * by, pose.y + s * bx + c * by};
}

std::vector<Point2> footprintOutline(const Footprint& footprint, const Pose2D& pose) {
  std::vector<Point2> out;
  if (footprint.empty() || footprint.hull().vertices.empty()) {
    // No footprint: a 0.2 m circle as a 16-gon, so the robot is still visible.
    for (int i = 0; i < 16; ++i) {
      const double a = i * std::numbers::pi / 8;
      out.push_back(transformed(pose, 0.2 * std::cos(a), 0.2 * std::sin(a)));
    }
    return out;
  }
  for (const auto& v : footprint.hull().vertices) {
    out.push_back(transformed(pose, v.x(), v.y()));
  }
  return out;
}

double robotRadius(const Footprint& footprint) {
  return footprint.empty() ? 0.2 : std::max(0.1, footprint.boundingRadius());
}

std::string polygon(const Frame& f, const std::vector<Point2>& points, std::string_view attrs) {
  std::string out = "<polygon points=\"";
  for (std::size_t i = 0; i < points.size(); ++i) {
    out += (i ? " " : "") + f.point(points[i].x, points[i].y);
  }
  return out + "\" " + std::string(attrs) + "/>\n";
}

/// The heading tick of a pose: a line from the centre to the front of the robot.
std::string headingTick(const Frame& f, const Pose2D& pose, double length,
                        std::string_view colour) {
  const Point2 tip = transformed(pose, length, 0);
  return "<line x1=\"" + number(f.px(pose.x)) + "\" y1=\"" + number(f.py(pose.y)) + "\" x2=\"" +
         number(f.px(tip.x)) + "\" y2=\"" + number(f.py(tip.y)) + "\" stroke=\"" +
         std::string(colour) + "\" stroke-width=\"2\"/>\n";
}

/// A label with a white halo, readable over any part of the map.
std::string label(double x, double y, std::string_view text, std::string_view colour,
                  std::string_view extra = {}) {
  return "<text x=\"" + number(x) + "\" y=\"" + number(y) + "\" fill=\"" + std::string(colour) +
         "\" stroke=\"#ffffff\" stroke-width=\"3\" paint-order=\"stroke\"" +
         (extra.empty() ? "" : " " + std::string(extra)) + ">" + escape(text) + "</text>\n";
}

double normalizedAngle(double a) {
  while (a > std::numbers::pi) {
    a -= 2 * std::numbers::pi;
  }
  while (a < -std::numbers::pi) {
    a += 2 * std::numbers::pi;
  }
  return a;
}

/// Poses every `spacing` metres along a path (and both ends); a turn on the spot gives its
/// start and end.
std::vector<Pose2D> posesAlong(const std::vector<Pose2D>& path, double spacing) {
  std::vector<Pose2D> out;
  if (path.empty()) {
    return out;
  }
  out.push_back(path.front());
  double sinceLast = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Pose2D& a = path[i - 1];
    const Pose2D& b = path[i];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    double along = spacing - sinceLast;
    while (along < length) {
      const double t = along / length;
      out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y),
                     a.yaw + t * normalizedAngle(b.yaw - a.yaw)});
      along += spacing;
    }
    sinceLast = length - (along - spacing);
  }
  const Pose2D& last = path.back();
  const Pose2D& prev = out.back();
  if (std::hypot(last.x - prev.x, last.y - prev.y) > 1e-6 ||
      std::abs(normalizedAngle(last.yaw - prev.yaw)) > 1e-6) {
    out.push_back(last);
  }
  return out;
}

double pathLength(const std::vector<Pose2D>& path) {
  double total = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    total += std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
  }
  return total;
}

std::string polyline(const Frame& f, const std::vector<Pose2D>& path, std::string_view attrs) {
  std::string out = "<polyline points=\"";
  for (std::size_t i = 0; i < path.size(); ++i) {
    out += (i ? " " : "") + f.point(path[i].x, path[i].y);
  }
  return out + "\" fill=\"none\" " + std::string(attrs) + "/>\n";
}

/// A diamond around a point, `r` pixels from centre to corner.
std::string diamond(double x, double y, double r, std::string_view attrs) {
  return "<polygon points=\"" + number(x) + "," + number(y - r) + " " + number(x + r) + "," +
         number(y) + " " + number(x) + "," + number(y + r) + " " + number(x - r) + "," + number(y) +
         "\" " + std::string(attrs) + "/>\n";
}

/// A cross of two strokes, `r` pixels from centre to each end.
std::string cross(double x, double y, double r, std::string_view colour) {
  const std::string c(colour);
  return "<path d=\"M" + number(x - r) + " " + number(y - r) + "L" + number(x + r) + " " +
         number(y + r) + "M" + number(x - r) + " " + number(y + r) + "L" + number(x + r) + " " +
         number(y - r) + "\" stroke=\"" + c + "\" stroke-width=\"3\" stroke-linecap=\"round\"/>\n";
}

/// The pause mark of a suspension: a ring with two bars.
std::string pauseMark(double x, double y, std::string_view colour) {
  const std::string c(colour);
  return "<circle cx=\"" + number(x) + "\" cy=\"" + number(y) +
         "\" r=\"8\" fill=\"#ffffff\" stroke=\"" + c + "\" stroke-width=\"2\"/>\n" + "<path d=\"M" +
         number(x - 2.5) + " " + number(y - 4) + "v8M" + number(x + 2.5) + " " + number(y - 4) +
         "v8\" stroke=\"" + c + "\" stroke-width=\"2\"/>\n";
}

/// Text cut into lines of at most `width` code points at spaces.
std::vector<std::string> wrap(std::string_view text, std::size_t width) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t lineChars = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string_view::npos) {
      end = text.size();
    }
    const std::string word(text.substr(start, end - start));
    std::size_t wordChars = 0;
    for (char c : word) {
      wordChars += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    }
    if (lineChars > 0 && lineChars + 1 + wordChars > width) {
      lines.push_back(line);
      line.clear();
      lineChars = 0;
    }
    line += (lineChars ? " " : "") + word;
    lineChars += (lineChars ? 1 : 0) + wordChars;
    start = end + 1;
  }
  if (!line.empty()) {
    lines.push_back(line);
  }
  return lines;
}

struct CaptionLine {
  std::string text;
  std::string_view colour;
};

std::string mapLayer(const OccupancyGrid& map, const Frame& f, const MapLayer& layer) {
  // Grid cells to pixels in one matrix, so the map's origin yaw is honoured and the path data
  // stays in small integers.
  const double res = map.resolution();
  const double c = std::cos(map.origin().yaw);
  const double s = std::sin(map.origin().yaw);
  const double k = f.scale * res;
  const std::string matrix = number(k * c, 6) + " " + number(-k * s, 6) + " " + number(-k * s, 6) +
                             " " + number(-k * c, 6) + " " + number(f.px(map.origin().x), 3) + " " +
                             number(f.py(map.origin().y), 3);
  std::string out = "<g id=\"map\" transform=\"matrix(" + matrix +
                    ")\" shape-rendering=\"crispEdges\" data-block=\"" +
                    std::to_string(layer.block) + "\">\n";
  out += "<rect id=\"map-unknown\" x=\"0\" y=\"0\" width=\"" + std::to_string(map.width()) +
         "\" height=\"" + std::to_string(map.height()) + "\" fill=\"" + std::string(kUnknown) +
         "\"/>\n";
  out +=
      "<path id=\"map-free\" fill=\"" + std::string(kFree) + "\" d=\"" + layer.freePath + "\"/>\n";
  out += "<path id=\"map-occupied\" fill=\"" + std::string(kOccupied) + "\" d=\"" +
         layer.occupiedPath + "\"/>\n";
  return out + "</g>\n";
}

std::string objectsLayer(const Frame& f, const std::vector<PictureObject>& objects) {
  std::string out = "<g id=\"objects\" font-size=\"11\">\n";
  for (const PictureObject& o : objects) {
    const double w = std::max(o.sizeX, 0.04) * f.scale;
    const double h = std::max(o.sizeY, 0.04) * f.scale;
    const double x = f.px(o.x) - w / 2;
    const double y = f.py(o.y) - h / 2;
    const std::string_view colour = o.detected ? kDetected : kHidden;
    out += "<rect class=\"" + std::string(o.detected ? "object detected" : "object hidden") +
           "\" x=\"" + number(x) + "\" y=\"" + number(y) + "\" width=\"" + number(w) +
           "\" height=\"" + number(h) + "\" fill=\"" + std::string(colour) + "\" fill-opacity=\"" +
           (o.detected ? "0.3" : "0.08") + "\" stroke=\"" + std::string(colour) +
           "\" stroke-width=\"1.5\"" + (o.detected ? "" : " stroke-dasharray=\"4 3\"") + "/>\n";
    out += label(f.px(o.x), y - 3, o.detected ? o.name : o.name + " (hidden)", colour,
                 "text-anchor=\"middle\"");
  }
  return out + "</g>\n";
}

std::string motionLayers(const Frame& f, const PictureInput& input) {
  double total = 0;
  for (const auto& round : input.rounds) {
    for (const auto& motion : round.motions) {
      total += pathLength(motion.path);
    }
  }
  const double spacing = std::max(input.footprintSpacing, total / kMaxFootprints);
  std::string footprints = "<g id=\"footprints\" fill=\"none\" stroke-width=\"1\">\n";
  std::string paths = "<g id=\"paths\" stroke-width=\"2.5\" stroke-linejoin=\"round\">\n";
  for (std::size_t r = 0; r < input.rounds.size(); ++r) {
    const std::string colour(roundColour(r));
    for (const PictureMotion& motion : input.rounds[r].motions) {
      for (const Pose2D& pose : posesAlong(motion.path, spacing)) {
        footprints += polygon(f, footprintOutline(input.footprint, pose),
                              "stroke=\"" + colour + "\" stroke-opacity=\"0.45\"");
      }
      paths += polyline(f, motion.path,
                        "class=\"path round-" + std::to_string(r + 1) + "\" data-line=\"" +
                            std::to_string(motion.line) + "\" stroke=\"" + colour + "\"");
      const Pose2D& end = motion.path.back();
      paths += "<circle cx=\"" + number(f.px(end.x)) + "\" cy=\"" + number(f.py(end.y)) +
               "\" r=\"3\" fill=\"" + colour + "\"/>\n";
    }
  }
  return footprints + "</g>\n" + paths + "</g>\n";
}

std::string exploreLayer(const Frame& f, const PictureInput& input) {
  std::string out = "<g id=\"explore\" font-size=\"11\">\n";
  int n = 0;
  for (const auto& round : input.rounds) {
    for (const PictureExploration& e : round.explore) {
      ++n;
      const std::string colour(kExplore);
      if (e.path.size() >= 2) {
        out += polyline(f, e.path,
                        "class=\"explore-path\" stroke=\"" + colour +
                            "\" stroke-width=\"2.5\" stroke-dasharray=\"7 4\"");
      }
      // Where the instruction wanted to go, beyond the known map.
      out += "<line class=\"explore-goal\" x1=\"" + number(f.px(e.target.x)) + "\" y1=\"" +
             number(f.py(e.target.y)) + "\" x2=\"" + number(f.px(e.goal.x)) + "\" y2=\"" +
             number(f.py(e.goal.y)) + "\" stroke=\"" + colour +
             "\" stroke-width=\"1.5\" stroke-dasharray=\"2 3\"/>\n";
      out += "<circle cx=\"" + number(f.px(e.goal.x)) + "\" cy=\"" + number(f.py(e.goal.y)) +
             "\" r=\"5\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"1.5\"/>\n";
      out += diamond(f.px(e.target.x), f.py(e.target.y), 8,
                     "class=\"explore-target\" data-line=\"" + std::to_string(e.line) +
                         "\" fill=\"" + colour + "\" stroke=\"#ffffff\" stroke-width=\"1.5\"");
      out +=
          label(f.px(e.target.x) + 11, f.py(e.target.y) + 4,
                "explore " + std::to_string(n) + " (line " + std::to_string(e.line) + ")", colour);
    }
  }
  return out + "</g>\n";
}

std::string suspensionLayer(const Frame& f, const PictureInput& input) {
  std::string out = "<g id=\"suspension\" font-size=\"11\">\n";
  for (const auto& round : input.rounds) {
    if (!round.suspension) {
      continue;
    }
    const PictureSuspension& s = *round.suspension;
    const double x = f.px(s.robot.x);
    const double y = f.py(s.robot.y);
    out += "<g class=\"suspension-mark\" data-line=\"" + std::to_string(s.line) + "\">\n" +
           pauseMark(x, y, kSuspend) + "</g>\n";
    out += label(x + 11, y - 8, "suspended (line " + std::to_string(s.line) + ")", kSuspend);
  }
  return out + "</g>\n";
}

std::string failureLayer(const Frame& f, const PictureInput& input) {
  std::string out = "<g id=\"failure\" font-size=\"12\" font-weight=\"bold\">\n";
  if (input.failure) {
    const PictureFailure& e = *input.failure;
    const std::string colour(kFailure);
    out += polygon(f, footprintOutline(input.footprint, e.robot),
                   "class=\"failure-robot\" fill=\"none\" stroke=\"" + colour +
                       "\" stroke-width=\"1.5\" stroke-dasharray=\"5 3\"");
    const Point2 at = e.at.value_or(Point2{e.robot.x, e.robot.y});
    const double x = f.px(at.x);
    const double y = f.py(at.y);
    out += "<g class=\"failure-point\" data-line=\"" + std::to_string(e.line) + "\">\n" +
           "<circle cx=\"" + number(x) + "\" cy=\"" + number(y) +
           "\" r=\"10\" fill=\"#ffffff\" fill-opacity=\"0.7\" stroke=\"" + colour +
           "\" stroke-width=\"2\"/>\n" + cross(x, y, 5, kFailure) + "</g>\n";
    out += label(x + 13, y + 4, "line " + std::to_string(e.line) + ": " + e.code, kFailure);
  }
  return out + "</g>\n";
}

std::string startLayer(const Frame& f, const PictureInput& input) {
  const std::string colour(kStart);
  std::string out = "<g id=\"start\" font-size=\"11\">\n";
  out += polygon(f, footprintOutline(input.footprint, input.start),
                 "fill=\"" + colour + "\" fill-opacity=\"0.25\" stroke=\"" + colour +
                     "\" stroke-width=\"2\"");
  out += headingTick(f, input.start, robotRadius(input.footprint) * 1.3, kStart);
  out +=
      label(f.px(input.start.x), f.py(input.start.y) + robotRadius(input.footprint) * f.scale + 13,
            "start", kStart, "text-anchor=\"middle\"");
  return out + "</g>\n";
}

/// 1 m (or 0.5 m, 2 m, 5 m...) bar under the map's lower-left corner.
std::string scaleBar(const Frame& f, double x, double y) {
  double metres = 1;
  for (double m : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0}) {
    if (m * f.scale >= 60) {
      metres = m;
      break;
    }
    metres = m;
  }
  const double w = metres * f.scale;
  return "<g id=\"scale\" font-size=\"11\">\n<path d=\"M" + number(x) + " " + number(y) + "v6h" +
         number(w) + "v-6\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1.5\"/>\n" +
         "<text x=\"" + number(x + w + 6) + "\" y=\"" + number(y + 8) + "\">" + number(metres) +
         " m</text>\n</g>\n";
}

std::string legend(double x, double y, const World& world, const OccupancyGrid& map,
                   const MapLayer& layer) {
  std::string out = "<g id=\"legend\" font-size=\"12\">\n";
  out += "<rect x=\"" + number(x) + "\" y=\"" + number(y) + "\" width=\"" +
         number(kLegendWidth - kPad) + "\" height=\"330\" fill=\"#ffffff\" stroke=\"#999999\"/>\n";
  out += "<text x=\"" + number(x + 10) + "\" y=\"" + number(y + 18) +
         "\" font-weight=\"bold\">Legend</text>\n";
  double row = y + 38;
  const auto entry = [&](const std::string& swatch, std::string_view text) {
    out += "<g class=\"legend-entry\">\n" + swatch + "<text x=\"" + number(x + 44) + "\" y=\"" +
           number(row + 4) + "\">" + escape(text) + "</text>\n</g>\n";
    row += 21;
  };
  const double sx = x + 12;
  const auto box = [&](std::string_view fill, std::string_view stroke = "#666666",
                       std::string_view extra = {}) {
    return "<rect x=\"" + number(sx) + "\" y=\"" + number(row - 6) +
           "\" width=\"22\" height=\"12\" fill=\"" + std::string(fill) + "\" stroke=\"" +
           std::string(stroke) + "\"" + (extra.empty() ? "" : " " + std::string(extra)) + "/>\n";
  };
  const auto stroke = [&](std::string_view colour, std::string_view extra = {}) {
    return "<path d=\"M" + number(sx) + " " + number(row) + "h22\" stroke=\"" +
           std::string(colour) + "\" stroke-width=\"2.5\"" +
           (extra.empty() ? "" : " " + std::string(extra)) + "/>\n";
  };
  entry(box(kFree), "free (known)");
  entry(box(kOccupied), "occupied");
  entry(box(kUnknown), "unknown (not yet seen)");
  entry(box(kStart, kStart, "fill-opacity=\"0.25\""), "robot at start");
  entry(stroke(roundColour(0)), "verified path (one colour per round)");
  entry(box("none", roundColour(0), "stroke-opacity=\"0.45\""), "robot footprint along it");
  entry(stroke(kExplore, "stroke-dasharray=\"7 4\"") + diamond(sx + 22, row, 6, "fill=\"#ff7f0e\""),
        "exploration target (I*)");
  entry(pauseMark(sx + 11, row, kSuspend), "suspended: waits for execution");
  entry(cross(sx + 11, row, 5, kFailure), "failing instruction's point");
  entry(box(kDetected, kDetected, "fill-opacity=\"0.3\""), "object (detected)");
  entry(box("none", kHidden, "stroke-dasharray=\"4 3\""), "object (hidden)");
  row += 6;
  const std::string mapText =
      "map: " + std::to_string(map.width()) + " x " + std::to_string(map.height()) + " cells of " +
      number(map.resolution(), 3) + " m" +
      (layer.block > 1
           ? " (drawn " + std::to_string(layer.block) + " x " + std::to_string(layer.block) + ")"
           : "");
  out += "<text x=\"" + number(x + 10) + "\" y=\"" + number(row) + "\" font-size=\"11\">" +
         escape(mapText) + "</text>\n";
  row += 16;
  if (!world.robot.name.empty()) {
    out += "<text x=\"" + number(x + 10) + "\" y=\"" + number(row) + "\" font-size=\"11\">" +
           escape(svg::shorten("robot: " + world.robot.name, 36)) + "</text>\n";
  }
  return out + "</g>\n";
}

std::vector<CaptionLine> captions(const PictureInput& input) {
  std::vector<CaptionLine> out;
  const auto add = [&](const std::string& text, std::string_view colour) {
    for (const std::string& line : wrap(text, kCaptionChars)) {
      out.push_back({line, colour});
    }
  };
  if (input.failure) {
    add("Error at line " + std::to_string(input.failure->line) +
            (input.failure->code.empty() ? "" : " (" + input.failure->code + ")") + ": " +
            svg::shorten(input.failure->message, 400),
        kFailure);
  }
  int n = 0;
  for (const auto& round : input.rounds) {
    for (const auto& e : round.explore) {
      ++n;
      add("Explore " + std::to_string(n) + ": line " + std::to_string(e.line) +
              " targets unknown space; drive to (" + number(e.target.x) + ", " +
              number(e.target.y) + ") first",
          kExplore);
    }
    if (round.suspension) {
      add("Suspended at line " + std::to_string(round.suspension->line) + ": " +
              svg::shorten(round.suspension->reason, 300),
          kSuspend);
    }
  }
  return out;
}

} // namespace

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
