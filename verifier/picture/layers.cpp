#include "picture/layers.h"

#include "picture/shapes.h"

#include <algorithm>
#include <cmath>
#include <string_view>

namespace rcl::verifier::picture_detail {

using svg::number;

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

std::string clearanceLayer(const Frame& f, const PictureInput& input) {
  // Every motion gets its ring; labels only where no other label is near, so a path of many
  // motions past one wall stays readable. The smallest margin is always labelled, first.
  struct Mark {
    const PictureMotion* motion;
    double x;
    double y;
  };
  std::vector<Mark> marks;
  for (const auto& round : input.rounds) {
    for (const PictureMotion& motion : round.motions) {
      if (motion.clearance) {
        marks.push_back({&motion, f.px(motion.clearance->at.x), f.py(motion.clearance->at.y)});
      }
    }
  }
  std::stable_sort(marks.begin(), marks.end(), [](const Mark& a, const Mark& b) {
    return a.motion->clearance->metres < b.motion->clearance->metres;
  });
  const std::string colour(kClearance);
  std::string out = "<g id=\"clearance\" font-size=\"10\">\n";
  std::vector<Mark> labelled;
  for (std::size_t i = 0; i < marks.size(); ++i) {
    const Mark& m = marks[i];
    const std::string metres = number(m.motion->clearance->metres, 3);
    out += "<circle class=\"clearance-point\" data-line=\"" + std::to_string(m.motion->line) +
           "\" data-metres=\"" + metres + "\" cx=\"" + number(m.x) + "\" cy=\"" + number(m.y) +
           "\" r=\"4\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"1.5\"/>\n";
    const bool crowded = std::any_of(labelled.begin(), labelled.end(), [&](const Mark& l) {
      return std::hypot(l.x - m.x, l.y - m.y) < kClearanceLabelSpacing;
    });
    if (crowded) {
      continue;
    }
    labelled.push_back(m);
    out += label(m.x + 6, m.y - 6, metres + " m", colour,
                 i == 0 ? "class=\"clearance-label smallest\" font-weight=\"bold\""
                        : "class=\"clearance-label\"");
  }
  return out + "</g>\n";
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

} // namespace rcl::verifier::picture_detail
