#include "analysis/hover.h"
#include "annotated.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rcl::lsp {
namespace {

using testing::Annotated;
using testing::compile;
using ::testing::HasSubstr;

TEST(Hover, ACommandShowsItsSignatureArgumentsRangesAndPrerequisite) {
  const Annotated a("slam;\n[[go^to]] 1, 2, 90;\n");
  const auto unit = compile(a.code);
  const auto info = hover(*unit, a.point());
  ASSERT_TRUE(info);
  EXPECT_EQ(info->range, a.range());
  EXPECT_THAT(info->markdown, HasSubstr("goto x, y, yaw"));
  EXPECT_THAT(info->markdown, HasSubstr("-360 <= yaw <= 360"));
  EXPECT_THAT(info->markdown, HasSubstr("(deg)"));
  EXPECT_THAT(info->markdown, HasSubstr("Requires `slam`"));
}

TEST(Hover, APerceptionCallShowsWhatItReturns) {
  const Annotated a("objs = get_obj^ects;\nsay objs;\n");
  const auto unit = compile(a.code);
  const auto info = hover(*unit, a.point());
  ASSERT_TRUE(info);
  EXPECT_THAT(info->markdown, HasSubstr("Returns a list."));
}

TEST(Hover, AVariableShowsItsInferredTypeAndDefinition) {
  const Annotated a("slam;\np = get_position(\"cup\");\ngoto [[^p]];\n");
  const auto unit = compile(a.code);
  const auto info = hover(*unit, a.point());
  ASSERT_TRUE(info);
  EXPECT_EQ(info->range, a.range());
  EXPECT_THAT(info->markdown, HasSubstr("p: position"));
  EXPECT_THAT(info->markdown, HasSubstr("Assigned on line 2"));
}

TEST(Hover, TheCursorJustAfterAWordStillHoversIt) {
  const Annotated a("d = 2;\nforward d^;\n");
  const auto unit = compile(a.code);
  const auto info = hover(*unit, a.point());
  ASSERT_TRUE(info);
  EXPECT_THAT(info->markdown, HasSubstr("d: number"));
}

TEST(Hover, NothingOnANumber) {
  const Annotated a("forward 1^2;\n");
  const auto unit = compile(a.code);
  EXPECT_FALSE(hover(*unit, a.point()));
}

} // namespace
} // namespace rcl::lsp
