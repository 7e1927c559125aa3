// The picture of real verification passes on the example world: the layers are there, the
// failure is marked where the verifier said, output is deterministic, and a 2000 x 2000 map
// stays small.
#include "picture/picture.h"
#include "picture/picture_input.h"
#include "picture/svg_text.h"
#include "runtime/verifier.h"
#include "world/world_loader.h"

#include <chrono>
#include <fstream>
#include <gtest/gtest.h>
#include <iostream>
#include <random>
#include <sstream>

namespace rcl::verifier {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Pass {
  std::unique_ptr<Compilation> compilation;
  VerificationResult result;
};

Pass verifyText(const World& world, const std::string& name, const std::string& text) {
  Pass pass;
  pass.compilation = std::make_unique<Compilation>(SourceText(name, text));
  EXPECT_FALSE(pass.compilation->hasErrors()) << name;
  pass.result = verifyProgram(*pass.compilation, world);
  return pass;
}

Pass verifyExample(const World& world, const std::string& name) {
  return verifyText(world, name, readFile(std::string(RCL_EXAMPLE_PROGRAMS) + "/" + name));
}

class PictureTest : public ::testing::Test {
protected:
  static void SetUpTestSuite() { world_ = new World(loadWorld(RCL_EXAMPLE_WORLD)); }
  static void TearDownTestSuite() { delete world_; }
  static World* world_;
};
World* PictureTest::world_ = nullptr;

TEST_F(PictureTest, ACollisionIsMarkedAtTheContactPoint) {
  // From (3, 2) facing east, backwards into the coffee table (x 1.75..2.25) in the known map.
  const Pass pass = verifyText(*world_, "back.rcl", "slam;\nbackward 1.5;\n");
  ASSERT_EQ(pass.result.status, VerificationStatus::Error);
  ASSERT_TRUE(pass.result.errorAt.has_value());
  EXPECT_GT(pass.result.errorAt->x, 1.7);
  EXPECT_LT(pass.result.errorAt->x, 2.7);
  const PictureInput input =
      verificationPicture(*world_, pass.compilation->source(), pass.result, "back");
  ASSERT_TRUE(input.failure.has_value());
  EXPECT_EQ(input.failure->line, 2);
  EXPECT_EQ(input.failure->code, "R001");
  const std::string svg = renderVerificationSvg(*world_, world_->map, input);
  EXPECT_NE(svg.find("<g class=\"failure-point\" data-line=\"2\">"), std::string::npos);
  EXPECT_NE(svg.find("Error at line 2 (R001)"), std::string::npos);
  // The remote is hidden at start, the bottle detected.
  EXPECT_NE(svg.find("remote (hidden)"), std::string::npos);
  EXPECT_NE(svg.find(">bottle</text>"), std::string::npos);
}

TEST_F(PictureTest, AnExplorationIsMarkedAtItsTarget) {
  // forward 5.1 runs into the unknown part of the start map east of x = 6.55.
  const Pass pass = verifyExample(*world_, "drive_into_hidden_box.rcl");
  ASSERT_FALSE(pass.result.explore.empty());
  const PictureInput input =
      verificationPicture(*world_, pass.compilation->source(), pass.result, "hidden box");
  const std::string svg = renderVerificationSvg(*world_, world_->map, input);
  EXPECT_NE(svg.find("class=\"explore-target\" data-line=\"6\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"suspension-mark\""), std::string::npos);
  EXPECT_EQ(svg.find("failure-point"), std::string::npos);
}

TEST_F(PictureTest, AVerifiedPassDrawsPathsAndFootprints) {
  // East 1 m, then south 0.5 m: both in the known free part of the living room.
  const Pass pass =
      verifyText(*world_, "drive.rcl", "slam;\nforward 1.0;\nturnright 90;\nforward 0.5;\n");
  ASSERT_EQ(pass.result.status, VerificationStatus::Complete);
  const PictureInput input =
      verificationPicture(*world_, pass.compilation->source(), pass.result, "fetch");
  ASSERT_FALSE(input.rounds.at(0).motions.empty());
  const std::string svg = renderVerificationSvg(*world_, world_->map, input);
  EXPECT_NE(svg.find("class=\"path round-1\""), std::string::npos);
  EXPECT_NE(svg.find("<g id=\"footprints\""), std::string::npos);
  EXPECT_EQ(svg.find("failure-point"), std::string::npos);
  // Deterministic: the same input gives the same bytes.
  EXPECT_EQ(svg, renderVerificationSvg(*world_, world_->map, input));
}

TEST_F(PictureTest, EachMotionsClearanceIsMarkedAtItsNearestObstacle) {
  const Pass pass =
      verifyText(*world_, "drive.rcl", "slam;\nforward 1.0;\nturnright 90;\nforward 0.5;\n");
  ASSERT_EQ(pass.result.status, VerificationStatus::Complete);
  const PictureInput input =
      verificationPicture(*world_, pass.compilation->source(), pass.result, "drive");
  const std::string svg = renderVerificationSvg(*world_, world_->map, input);
  // One ring per motion with a known obstacle in range, at the point the verifier measured to,
  // carrying its line and margin.
  std::size_t rings = 0;
  const PictureMotion* closest = nullptr;
  for (const PictureMotion& m : input.rounds.at(0).motions) {
    if (!m.clearance) {
      continue;
    }
    ++rings;
    if (closest == nullptr || m.clearance->metres < closest->clearance->metres) {
      closest = &m;
    }
    const std::string ring = "class=\"clearance-point\" data-line=\"" + std::to_string(m.line) +
                             "\" data-metres=\"" + svg::number(m.clearance->metres, 3) + "\"";
    EXPECT_NE(svg.find(ring), std::string::npos) << ring;
  }
  ASSERT_NE(closest, nullptr) << "the living room's furniture is within 1 m of these motions";
  std::size_t found = 0;
  for (std::size_t at = svg.find("class=\"clearance-point\""); at != std::string::npos;
       at = svg.find("class=\"clearance-point\"", at + 1)) {
    ++found;
  }
  EXPECT_EQ(found, rings);
  // The smallest is labelled (bold) and named in the caption.
  const std::string metres = svg::number(closest->clearance->metres, 3);
  EXPECT_NE(svg.find("class=\"clearance-label smallest\" font-weight=\"bold\">" + metres + " m<"),
            std::string::npos);
  EXPECT_NE(svg.find("Smallest clearance: " + metres + " m to a known obstacle (line " +
                     std::to_string(closest->line) + ")"),
            std::string::npos);
  EXPECT_NE(svg.find("nearest obstacle, clearance (m)"), std::string::npos);
}

TEST_F(PictureTest, CrowdedClearanceLabelsAreDrawnOnce) {
  // Three motions measured to nearly the same point: three rings, one label, the smallest.
  PictureInput input;
  input.start = {1, 1, 0};
  input.footprint = world_->robot.paddedFootprint;
  PictureRound round;
  for (int i = 0; i < 3; ++i) {
    round.motions.push_back(
        {{{1, 1, 0}, {2, 1, 0}}, i + 1, PictureClearance{{2.0 + 0.01 * i, 1.5}, 0.3 - 0.1 * i}});
  }
  input.rounds.push_back(round);
  const std::string svg = renderVerificationSvg(*world_, world_->map, input);
  std::size_t labels = 0;
  for (std::size_t at = svg.find("class=\"clearance-label"); at != std::string::npos;
       at = svg.find("class=\"clearance-label", at + 1)) {
    ++labels;
  }
  EXPECT_EQ(labels, 1u);
  EXPECT_NE(svg.find(">0.1 m<"), std::string::npos);
  EXPECT_NE(svg.find("data-line=\"1\" data-metres=\"0.3\""), std::string::npos);
}

TEST_F(PictureTest, ABigNoisyMapStaysSmall) {
  OccupancyGrid map(2000, 2000, 0.05, {}, OccupancyGrid::kFree);
  std::mt19937 random(3);
  auto cells = map.mutableCells();
  // Rooms of 10 m with walls, and a scatter of unknown specks: a worst-ish realistic SLAM map.
  for (int y = 0; y < 2000; ++y) {
    for (int x = 0; x < 2000; ++x) {
      auto& c = cells[static_cast<size_t>(y) * 2000 + x];
      if (x % 200 < 3 || y % 200 < 3) {
        c = OccupancyGrid::kOccupied;
      } else if (random() % 50 == 0) {
        c = OccupancyGrid::kUnknown;
      }
    }
  }
  PictureInput input;
  input.start = {5, 5, 0};
  input.footprint = world_->robot.paddedFootprint;
  const auto begin = std::chrono::steady_clock::now();
  const std::string svg = renderVerificationSvg(*world_, map, input);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                      std::chrono::steady_clock::now() - begin)
                      .count();
  std::cout << "2000x2000 map: " << svg.size() << " bytes in " << ms << " ms\n";
  EXPECT_LT(svg.size(), 4u << 20);
  EXPECT_NE(svg.find("id=\"map-occupied\""), std::string::npos);
}

} // namespace
} // namespace rcl::verifier
