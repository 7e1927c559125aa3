#include "scenario.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

namespace rcl::verifier::test {
namespace {

constexpr double kRes = 0.05;
constexpr std::int8_t kFree = 0;
constexpr std::int8_t kWall = 100;
constexpr std::int8_t kUnknown = -1;

// The example robot's base box (examples/world/robot.urdf), before the margin.
constexpr double kBaseLength = 0.45;
constexpr double kBaseWidth = 0.35;

class Random {
public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double real(double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(engine_);
  }
  int integer(int low, int high) { // inclusive
    return std::uniform_int_distribution<int>(low, high)(engine_);
  }
  bool chance(double p) { return real(0, 1) < p; }
  template <class T> const T& pick(const std::vector<T>& items) {
    return items[static_cast<std::size_t>(integer(0, static_cast<int>(items.size()) - 1))];
  }

private:
  std::mt19937_64 engine_;
};

struct Grid {
  int width = 0;
  int height = 0;
  std::vector<std::int8_t> cells;
  std::int8_t& at(int x, int y) { return cells[static_cast<std::size_t>(y) * width + x]; }
  std::int8_t at(int x, int y) const { return cells[static_cast<std::size_t>(y) * width + x]; }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  // Every cell whose square overlaps the open box (metres).
  template <class F> void forBox(double x0, double y0, double x1, double y1, F f) {
    const int cx0 = std::max(0, static_cast<int>(std::floor(x0 / kRes)));
    const int cy0 = std::max(0, static_cast<int>(std::floor(y0 / kRes)));
    const int cx1 = std::min(width - 1, static_cast<int>(std::ceil(x1 / kRes)) - 1);
    const int cy1 = std::min(height - 1, static_cast<int>(std::ceil(y1 / kRes)) - 1);
    for (int y = cy0; y <= cy1; ++y) {
      for (int x = cx0; x <= cx1; ++x) {
        f(x, y);
      }
    }
  }
};

struct Box {
  std::string name;
  double x, y, sx, sy, sz; // centre and size, metres
  double z = 0;
  bool visible = true;
};

std::string number(double v) {
  std::ostringstream out;
  out.precision(6);
  out << std::fixed << v;
  std::string s = out.str();
  while (s.size() > 1 && s.back() == '0') {
    s.pop_back();
  }
  if (s.back() == '.') {
    s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

std::string pgm(const Grid& grid) {
  std::string out =
      "P5\n" + std::to_string(grid.width) + " " + std::to_string(grid.height) + "\n255\n";
  for (int y = grid.height - 1; y >= 0; --y) { // the image's first row is the map's top
    for (int x = 0; x < grid.width; ++x) {
      const std::int8_t v = grid.at(x, y);
      out.push_back(static_cast<char>(v == kFree ? 254 : v == kWall ? 0 : 205));
    }
  }
  return out;
}

std::string mapYaml(const std::string& image) {
  return "image: " + image +
         "\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\n"
         "free_thresh: 0.196\nmode: trinary\n";
}

// Whether a rectangle robot (the padded base, approximated by its box plus the margin) at a
// pose stays on free cells: the generator only needs a plausible start, the verifier decides.
bool roughlyFree(const Grid& grid, double x, double y, double yaw, double length, double width) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  for (double u = -length / 2 - kRes; u <= length / 2 + kRes; u += kRes / 2) {
    for (double v = -width / 2 - kRes; v <= width / 2 + kRes; v += kRes / 2) {
      const int cx = static_cast<int>(std::floor((x + c * u - s * v) / kRes));
      const int cy = static_cast<int>(std::floor((y + s * u + c * v) / kRes));
      if (!grid.inside(cx, cy) || grid.at(cx, cy) != kFree) {
        return false;
      }
    }
  }
  return true;
}

} // namespace

Scenario generateScenario(std::uint64_t seed) {
  Random rng(seed);
  Scenario scenario;
  scenario.seed = seed;

  const double margin = rng.pick(std::vector<double>{0.0, 0.05, 0.1});
  const double length = kBaseLength + 2 * margin;
  const double width = kBaseWidth + 2 * margin;
  const double outer = std::hypot(length / 2, width / 2);

  Grid truth;
  truth.width = rng.integer(90, 170);
  truth.height = rng.integer(90, 170);
  truth.cells.assign(static_cast<std::size_t>(truth.width) * truth.height, kFree);
  const double w = truth.width * kRes;
  const double h = truth.height * kRes;

  // Outer walls, one or two cells thick.
  const int border = rng.integer(1, 2);
  for (int y = 0; y < truth.height; ++y) {
    for (int x = 0; x < truth.width; ++x) {
      if (x < border || y < border || x >= truth.width - border || y >= truth.height - border) {
        truth.at(x, y) = kWall;
      }
    }
  }

  // Interior walls with doorways near the robot's width: some narrower than its width, some
  // between its width and its circumscribed circle, some wider.
  const int walls = rng.integer(0, 2);
  std::vector<std::string> doorways;
  for (int i = 0; i < walls; ++i) {
    const bool vertical = i % 2 == 0 ? rng.chance(0.5) : !rng.chance(0.5);
    const int thickness = rng.integer(1, 3);
    const int span = vertical ? truth.height : truth.width;
    const int at = rng.integer((vertical ? truth.width : truth.height) * 3 / 10,
                               (vertical ? truth.width : truth.height) * 7 / 10);
    std::vector<char> open(static_cast<std::size_t>(span), 0);
    const int doors = rng.integer(1, 2);
    for (int d = 0; d < doors; ++d) {
      const double doorWidth = rng.real(width - 0.05, 2 * outer + 0.2);
      const int cells = std::max(1, static_cast<int>(std::lround(doorWidth / kRes)));
      const int start = rng.integer(border + 1, std::max(border + 1, span - border - cells - 1));
      for (int k = start; k < std::min(span, start + cells); ++k) {
        open[static_cast<std::size_t>(k)] = 1;
      }
      doorways.push_back(number(cells * kRes));
    }
    for (int k = 0; k < span; ++k) {
      for (int t = 0; t < thickness; ++t) {
        const int x = vertical ? at + t : k;
        const int y = vertical ? k : at + t;
        if (truth.inside(x, y) && !open[static_cast<std::size_t>(k)]) {
          truth.at(x, y) = kWall;
        }
      }
    }
  }

  // Furniture: boxes, about half of them flush against an outer wall.
  std::vector<Box> furniture;
  const std::vector<std::string> kinds{"table", "shelf", "sofa", "desk", "cabinet"};
  const int pieces = rng.integer(2, 7);
  const double inner = border * kRes;
  for (int i = 0; i < pieces; ++i) {
    Box b;
    b.name = kinds[static_cast<std::size_t>(i) % kinds.size()] + "_" + std::to_string(i + 1);
    b.sx = rng.real(0.3, 1.4);
    b.sy = rng.real(0.3, 1.4);
    b.sz = rng.real(0.4, 1.0);
    b.x = rng.real(inner + b.sx / 2, w - inner - b.sx / 2);
    b.y = rng.real(inner + b.sy / 2, h - inner - b.sy / 2);
    if (rng.chance(0.5)) {
      switch (rng.integer(0, 3)) {
      case 0:
        b.x = inner + b.sx / 2;
        break;
      case 1:
        b.x = w - inner - b.sx / 2;
        break;
      case 2:
        b.y = inner + b.sy / 2;
        break;
      default:
        b.y = h - inner - b.sy / 2;
        break;
      }
    }
    furniture.push_back(b);
    truth.forBox(b.x - b.sx / 2, b.y - b.sy / 2, b.x + b.sx / 2, b.y + b.sy / 2,
                 [&](int x, int y) { truth.at(x, y) = kWall; });
  }

  // Small items on the furniture; some hidden until the robot sees them.
  std::vector<Box> items;
  const std::vector<std::string> things{"cup", "bottle", "book", "remote"};
  const int count = rng.integer(1, 4);
  for (int i = 0; i < count; ++i) {
    const Box& on = furniture[static_cast<std::size_t>(rng.integer(0, pieces - 1))];
    Box item;
    item.name = things[static_cast<std::size_t>(i) % things.size()] + "_" + std::to_string(i + 1);
    item.sx = rng.real(0.05, 0.15);
    item.sy = rng.real(0.05, 0.15);
    item.sz = rng.real(0.05, 0.25);
    item.x = on.x + rng.real(-0.4, 0.4) * on.sx;
    item.y = on.y + rng.real(-0.4, 0.4) * on.sy;
    item.z = on.sz;
    item.visible = rng.chance(0.6);
    items.push_back(item);
  }

  // A start the robot fits at.
  double sx = w / 2;
  double sy = h / 2;
  int yawDegrees = 0;
  for (int attempt = 0; attempt < 500; ++attempt) {
    sx = rng.real(0.5, w - 0.5);
    sy = rng.real(0.5, h - 0.5);
    yawDegrees = 15 * rng.integer(-11, 12);
    if (roughlyFree(truth, sx, sy, yawDegrees * M_PI / 180, length + 0.1, width + 0.1)) {
      break;
    }
  }
  sx = std::round(sx * 1000) / 1000;
  sy = std::round(sy * 1000) / 1000;

  // The start map: the truth within `known` metres of the start, unknown beyond.
  const double known = rng.pick(std::vector<double>{1.5, 2.5, 4.0, 100.0});
  Grid map = truth;
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      if (std::hypot((x + 0.5) * kRes - sx, (y + 0.5) * kRes - sy) > known) {
        map.at(x, y) = kUnknown;
      }
    }
  }

  // Moved furniture: in about half the worlds a piece or two now stands where the start map
  // shows free floor (the truth has it, the start map does not). Driving into it is a changed
  // environment, which the simulator must see and stop for, never a collision; the robot's
  // start stays clear of it.
  int moved = 0;
  if (rng.chance(0.5)) {
    const int wanted = rng.integer(1, 2);
    for (int attempt = 0; attempt < 100 && moved < wanted; ++attempt) {
      const double bx = rng.real(0.2, 1.0);
      const double by = rng.real(0.2, 1.0);
      const double cx = rng.real(bx / 2, w - bx / 2);
      const double cy = rng.real(by / 2, h - by / 2);
      if (std::hypot(cx - sx, cy - sy) < outer + std::hypot(bx, by) / 2 + 0.1) {
        continue; // on or against the robot
      }
      bool knownFree = true;
      map.forBox(cx - bx / 2, cy - by / 2, cx + bx / 2, cy + by / 2,
                 [&](int x, int y) { knownFree = knownFree && map.at(x, y) == kFree; });
      if (!knownFree) {
        continue;
      }
      truth.forBox(cx - bx / 2, cy - by / 2, cx + bx / 2, cy + by / 2,
                   [&](int x, int y) { truth.at(x, y) = kWall; });
      ++moved;
    }
  }

  const double lidar = rng.pick(std::vector<double>{2.0, 4.0, 8.0});
  std::ostringstream world;
  world << "# soundness scenario, seed " << seed << "\nmap: map.yaml\ntruth: truth.yaml\n"
        << "robot:\n  urdf: robot.urdf\n  base_link: base_link\n"
        << "  arm: {root: arm_base_link, tip: tcp_link}\n  gripper_joint: finger_joint\n"
        << "  footprint_margin: " << number(margin) << "\n  lidar_range: " << number(lidar)
        << "\nstart: {x: " << number(sx) << ", y: " << number(sy) << ", yaw: " << yawDegrees
        << "}\nobjects:\n";
  for (const Box& b : furniture) {
    world << "  - {name: " << b.name << ", x: " << number(b.x) << ", y: " << number(b.y)
          << ", z: 0, size: [" << number(b.sx) << ", " << number(b.sy) << ", " << number(b.sz)
          << "]}\n";
  }
  for (const Box& b : items) {
    world << "  - {name: " << b.name << ", x: " << number(b.x) << ", y: " << number(b.y)
          << ", z: " << number(b.z) << ", size: [" << number(b.sx) << ", " << number(b.sy) << ", "
          << number(b.sz) << "], visible: " << (b.visible ? "true" : "false") << "}\n";
  }
  world << "user_inputs: [\"yes\"]\n";
  scenario.files = {{"world.yaml", world.str()},
                    {"map.yaml", mapYaml("map.pgm")},
                    {"map.pgm", pgm(map)},
                    {"truth.yaml", mapYaml("truth.pgm")},
                    {"truth.pgm", pgm(truth)}};

  // The program: slam, then a few commands, sometimes a branch on what the robot sees.
  std::ostringstream program;
  program << "slam;\n";
  const int statements = rng.integer(2, 6);
  bool holding = false;
  for (int i = 0; i < statements; ++i) {
    switch (rng.integer(0, 8)) {
    case 0:
      program << (rng.chance(0.7) ? "forward " : "backward ") << number(rng.real(0.1, 1.5))
              << ";\n";
      break;
    case 1:
      program << (rng.chance(0.5) ? "turnleft " : "turnright ") << rng.integer(10, 180) << ";\n";
      break;
    case 2:
    case 3: {
      // Mostly a place the robot fits (maybe behind a doorway, maybe in unknown space),
      // sometimes anywhere: a wall, the map's edge, outside it.
      double gx = rng.real(-0.3, w + 0.3);
      double gy = rng.real(-0.3, h + 0.3);
      if (rng.chance(0.8)) {
        for (int attempt = 0; attempt < 200; ++attempt) {
          gx = rng.real(0.3, w - 0.3);
          gy = rng.real(0.3, h - 0.3);
          if (roughlyFree(truth, gx, gy, 0, 2 * outer + 0.05, 2 * outer + 0.05)) {
            break;
          }
        }
      }
      program << "goto " << number(std::round(gx * 100) / 100) << ", "
              << number(std::round(gy * 100) / 100) << ", " << 15 * rng.integer(-12, 12) << ";\n";
      break;
    }
    case 4:
      program << "approach \"" << rng.pick(furniture).name << "\";\n";
      break;
    case 5: {
      const Box& item = rng.pick(items);
      program << "approach \"" << item.name << "\";\n";
      if (!holding) {
        program << "grasp \"" << item.name << "\";\n";
        holding = true;
      }
      break;
    }
    case 6:
      if (holding) {
        const Box& surface = rng.pick(furniture);
        program << "approach \"" << surface.name << "\";\nplace \"" << surface.name << "\";\n";
        holding = false;
      } else {
        program << "turnleft " << rng.integer(30, 360) << ";\n";
      }
      break;
    default: {
      const Box& item = rng.pick(items);
      program << "objs = get_objects;\nif \"" << item.name << "\" in objs:\n    approach \""
              << item.name << "\";\n";
      if (!holding) {
        program << "    grasp \"" << item.name << "\";\n";
      }
      program << "else:\n    turnright " << rng.integer(20, 120) << ";\n    forward "
              << number(rng.real(0.2, 1.5)) << ";\n";
      holding = false; // the program does not know which branch ran
      break;
    }
    }
  }
  scenario.program = program.str();

  std::ostringstream summary;
  summary << number(w) << " x " << number(h) << " m, " << walls << " inner wall(s)";
  if (!doorways.empty()) {
    summary << " (doorways";
    for (const auto& d : doorways) {
      summary << " " << d;
    }
    summary << " m)";
  }
  summary << ", " << pieces << " furniture, " << moved << " moved into known space, " << count
          << " item(s), known " << number(known) << " m, lidar " << number(lidar) << " m, margin "
          << number(margin) << " m";
  scenario.summary = summary.str();
  return scenario;
}

std::filesystem::path writeScenario(const Scenario& scenario, const std::filesystem::path& dir,
                                    const std::filesystem::path& urdf) {
  std::filesystem::create_directories(dir);
  for (const auto& [name, content] : scenario.files) {
    std::ofstream(dir / name, std::ios::binary) << content;
  }
  std::filesystem::copy_file(urdf, dir / "robot.urdf",
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir / "program.rcl") << scenario.program;
  return dir / "world.yaml";
}

} // namespace rcl::verifier::test
