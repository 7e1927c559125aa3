#include "world/footprint.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace rcl::verifier {
namespace {

TEST(ConvexHull, DropsInteriorAndCollinearPoints) {
  const ConvexPolygon2D hull = convexHull({{0, 0}, {2, 0}, {1, 0}, {2, 2}, {0, 2}, {1, 1}, {0, 2}});
  ASSERT_EQ(hull.vertices.size(), 4u);
  // Counter-clockwise from the lowest-left point.
  EXPECT_EQ(hull.vertices[0], Eigen::Vector2d(0, 0));
  EXPECT_EQ(hull.vertices[1], Eigen::Vector2d(2, 0));
  EXPECT_EQ(hull.vertices[2], Eigen::Vector2d(2, 2));
  EXPECT_EQ(hull.vertices[3], Eigen::Vector2d(0, 2));
  EXPECT_TRUE(hull.contains({1, 1}));
  EXPECT_TRUE(hull.contains({2, 1})); // boundary
  EXPECT_FALSE(hull.contains({2.01, 1}));
}

TEST(Footprint, CircumscribedPolygonContainsTheCircle) {
  const Circle2D circle{{1, -1}, 0.5};
  const ConvexPolygon2D polygon = convexHull(circumscribedPolygon(circle));
  EXPECT_EQ(polygon.vertices.size(), 16u);
  for (int i = 0; i < 360; ++i) {
    const double a = i * std::numbers::pi / 180;
    EXPECT_TRUE(polygon.contains(circle.center + 0.5 * Eigen::Vector2d(std::cos(a), std::sin(a))));
  }
}

TEST(Footprint, HullBoundingRadiusAndContains) {
  const Footprint footprint({{{0.5, 0}, 0.25}},
                            {convexHull({{-0.3, -0.2}, {0.3, -0.2}, {0.3, 0.2}, {-0.3, 0.2}})});
  EXPECT_DOUBLE_EQ(footprint.boundingRadius(), 0.75);
  EXPECT_TRUE(footprint.contains({0.7, 0}));   // in the circle only
  EXPECT_TRUE(footprint.contains({-0.25, 0})); // in the box only
  EXPECT_FALSE(footprint.contains({0.3, 0.22}));
  EXPECT_TRUE(footprint.hull().contains({0.3, 0.22})); // the hull bridges them
  EXPECT_TRUE(footprint.hull().contains({0.75, 0}));
}

TEST(Footprint, InflatedGrowsEveryShapeByTheMargin) {
  const Footprint footprint({{{0, 0}, 0.2}},
                            {convexHull({{1, -0.1}, {1.4, -0.1}, {1.4, 0.1}, {1, 0.1}})});
  const Footprint padded = footprint.inflated(0.05);
  EXPECT_DOUBLE_EQ(padded.circles()[0].radius, 0.25);
  EXPECT_TRUE(padded.contains({1.2, 0.149}));
  EXPECT_TRUE(padded.contains({1.449, 0}));
  EXPECT_TRUE(padded.contains({1.4 + 0.05 * std::cos(0.8), 0.1 + 0.05 * std::sin(0.8)}));
  EXPECT_FALSE(padded.contains({1.2, 0.16}));
  EXPECT_NEAR(padded.boundingRadius(), std::hypot(1.4, 0.1) + 0.05, 0.005);
  EXPECT_DOUBLE_EQ(footprint.inflated(0).circles()[0].radius, 0.2);
}

} // namespace
} // namespace rcl::verifier
