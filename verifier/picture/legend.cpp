#include "picture/legend.h"

#include "picture/shapes.h"

#include <string_view>

namespace rcl::verifier::picture_detail {

using svg::escape;
using svg::number;

namespace {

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

} // namespace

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
  entry("<circle cx=\"" + number(sx + 11) + "\" cy=\"" + number(row) +
            "\" r=\"4\" fill=\"none\" stroke=\"" + std::string(kClearance) +
            "\" stroke-width=\"1.5\"/>\n",
        "nearest obstacle, clearance (m)");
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
  const PictureMotion* closest = nullptr;
  for (const auto& round : input.rounds) {
    for (const auto& m : round.motions) {
      if (m.clearance && (closest == nullptr || m.clearance->metres < closest->clearance->metres)) {
        closest = &m;
      }
    }
  }
  if (closest != nullptr) {
    add("Smallest clearance: " + number(closest->clearance->metres, 3) +
            " m to a known obstacle (line " + std::to_string(closest->line) + ")",
        kClearance);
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

} // namespace rcl::verifier::picture_detail
