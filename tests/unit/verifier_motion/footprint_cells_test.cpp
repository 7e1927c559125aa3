// The two footprint-versus-cell tests agree: FCL (the sweeps) and the separating-axis test
// (the planner's stencils). Plus the footprint measures the planner relies on.
#include "motion/fcl_footprint.h"
#include "motion/footprint_geometry.h"
#include "test_maps.h"

#include <gtest/gtest.h>
#include <random>

namespace rcl::verifier::test {
namespace {

using motion::FclFootprint;
using motion::PlacedFootprint;

TEST(FootprintGeometry, RadiiOfARectangleAndADisk) {
  const Footprint box = rectangle(0.55, 0.45);
  EXPECT_NEAR(motion::inscribedRadius(box), 0.225, 1e-12);
  EXPECT_NEAR(motion::circumscribedRadius(box), std::hypot(0.275, 0.225), 1e-12);
  EXPECT_NEAR(motion::frontReach(box), 0.275, 1e-12);
  EXPECT_NEAR(motion::inscribedRadius(disk(0.3)), 0.3, 1e-12);
  // An off-centre disk holds a smaller one about the origin.
  EXPECT_NEAR(motion::inscribedRadius(Footprint({Circle2D{{0.1, 0}, 0.3}}, {})), 0.2, 1e-12);
}

TEST(FootprintGeometry, FclAndSeparatingAxesAgreeOnRandomPoses) {
  const double cell = 0.05;
  const Footprint shapes[] = {
      rectangle(0.55, 0.45), rectangle(0.55, 0.45).inflated(0.05), disk(0.2),
      Footprint({Circle2D{{0.2, 0}, 0.1}}, {rectangle(0.4, 0.3).polygons()})};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> position(-0.5, 0.5);
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
  int overlaps = 0;
  int apart = 0;
  for (const Footprint& footprint : shapes) {
    const FclFootprint fcl(footprint, cell);
    for (int trial = 0; trial < 3000; ++trial) {
      const Pose2D pose{position(rng), position(rng), yaw(rng)};
      const double x0 = std::floor(position(rng) / cell) * cell;
      const double y0 = std::floor(position(rng) / cell) * cell;
      const bool sat = PlacedFootprint(footprint, pose).overlapsSquare(x0, y0, cell);
      const bool byFcl = fcl.overlapsCell(pose, x0, y0);
      ASSERT_EQ(sat, byFcl) << "pose (" << pose.x << ", " << pose.y << ", " << pose.yaw
                            << ") cell at (" << x0 << ", " << y0 << ")";
      (sat ? overlaps : apart) += 1;
    }
  }
  // Both outcomes were exercised.
  EXPECT_GT(overlaps, 1000);
  EXPECT_GT(apart, 1000);
}

} // namespace
} // namespace rcl::verifier::test
