#include "support/trim.h"

#include <gtest/gtest.h>

namespace rcl {
namespace {

TEST(Trimmed, CutsTheNamedCharactersAtBothEnds) {
  EXPECT_EQ(trimmed("  forward 1;\t", " \t"), "forward 1;");
  EXPECT_EQ(trimmed("\nx\n", " "), "\nx\n"); // only the characters the caller names
}

TEST(Trimmed, IsAlwaysAViewIntoTheText) {
  // Callers take offsets from the result (the diagnostic fragment of an empty range), so an
  // all-blank text gives the empty view at its end, not a null view.
  const std::string_view text = "    ";
  const std::string_view blank = trimmed(text, " ");
  EXPECT_TRUE(blank.empty());
  EXPECT_EQ(blank.data(), text.data() + text.size());
  const std::string_view inner = trimmed(text.substr(0, 0), " ");
  EXPECT_EQ(inner.data(), text.data());
}

} // namespace
} // namespace rcl
