#include "runtime_fixture.h"

#include "world/world_loader.h"

namespace rcl::verifier::test {

World roomWorld() {
  static const World example = loadWorld(RCL_EXAMPLE_WORLD);
  World world = example;
  world.map = OccupancyGrid(200, 100, 0.05, Pose2D{0, 0, 0}, OccupancyGrid::kFree);
  fill(world.map, 0, 0, 10, 0.1, OccupancyGrid::kOccupied);
  fill(world.map, 0, 4.9, 10, 5, OccupancyGrid::kOccupied);
  fill(world.map, 0, 0, 0.1, 5, OccupancyGrid::kOccupied);
  fill(world.map, 9.9, 0, 10, 5, OccupancyGrid::kOccupied);
  world.truth = world.map;
  world.hasSeparateTruth = false;
  world.start = Pose2D{1.0, 2.5, 0};
  world.objects.clear();
  world.octomap.reset();
  return world;
}

void fill(OccupancyGrid& map, double x0, double y0, double x1, double y1, std::int8_t value) {
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      const Point2 c = map.cellCenter({x, y});
      if (c.x >= x0 && c.x <= x1 && c.y >= y0 && c.y <= y1) {
        map.set({x, y}, value);
      }
    }
  }
}

WorldObject object(std::string name, double x, double y, double z, double sx, double sy,
                   double sz) {
  WorldObject o;
  o.name = std::move(name);
  o.x = x;
  o.y = y;
  o.z = z;
  o.sizeX = sx;
  o.sizeY = sy;
  o.sizeZ = sz;
  return o;
}

std::unique_ptr<Compilation> compile(const std::string& program) {
  auto c = std::make_unique<Compilation>(SourceText("test.rcl", program));
  for (const Diagnostic& d : c->diagnostics()) {
    EXPECT_NE(d.severity, Severity::Error) << d.code << " " << d.message;
  }
  return c;
}

std::vector<uint32_t> verifiedLines(const Compilation& compilation, const VerificationResult& r) {
  std::vector<uint32_t> lines;
  for (const VerifiedStep& step : r.verified) {
    lines.push_back(compilation.source().lineColumn(step.range.begin).line);
  }
  return lines;
}

Diagnostic onlyError(const VerificationResult& result) {
  const Diagnostic none;
  const Diagnostic* found = nullptr;
  int count = 0;
  for (const Diagnostic& d : result.diagnostics) {
    if (d.severity == Severity::Error) {
      found = &d;
      ++count;
    }
  }
  EXPECT_EQ(count, 1);
  return found != nullptr ? *found : none;
}

} // namespace rcl::verifier::test
