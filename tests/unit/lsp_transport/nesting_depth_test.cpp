#include "transport/nesting_depth.h"

#include <gtest/gtest.h>
#include <string>

namespace rcl::lsp {
namespace {

TEST(NestingDepth, CountsArraysAndObjectsTogether) {
  EXPECT_FALSE(exceedsNestingDepth(R"({"a":[{"b":[]}]})", 4));
  EXPECT_TRUE(exceedsNestingDepth(R"({"a":[{"b":[]}]})", 3));
  EXPECT_FALSE(exceedsNestingDepth("[][][][]", 1));
}

TEST(NestingDepth, IgnoresBracketsInsideStrings) {
  EXPECT_FALSE(exceedsNestingDepth(R"(["[[[[", "{{{{"])", 1));
  // An escaped quote does not end the string.
  EXPECT_FALSE(exceedsNestingDepth(R"(["\"[[[[", "\\"])", 1));
  // An escaped backslash does: the '[' after it counts.
  EXPECT_TRUE(exceedsNestingDepth(R"(["\\",[[]])", 2));
}

TEST(NestingDepth, HandlesDeepAndUnbalancedInputInLinearTime) {
  const std::string deep(100000, '[');
  EXPECT_TRUE(exceedsNestingDepth(deep, 1000));
  EXPECT_FALSE(exceedsNestingDepth(std::string(1000, '[') + std::string(1000, ']'), 1000));
  EXPECT_FALSE(exceedsNestingDepth(std::string(100000, ']'), 1));
}

} // namespace
} // namespace rcl::lsp
