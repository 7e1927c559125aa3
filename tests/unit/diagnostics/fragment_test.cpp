// The fragment rules of render.h and the position helper every renderer uses.

#include "diagnostics/render.h"
#include "diagnostics/render_text.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <random>

namespace rcl {
namespace {

using test::after;
using test::rangeOf;

std::string fragment(const SourceText& source, TextRange range) {
  Diagnostic d;
  d.range = range;
  return diagnosticFragment(source, d);
}

TEST(Fragment, IsTheTextOfTheRange) {
  const SourceText source("a.rcl", "slam;goto 1, 4;\n");
  EXPECT_EQ(fragment(source, rangeOf(source, "goto 1, 4")), "goto 1, 4");
}

TEST(Fragment, OfARangeOverSeveralLinesIsItsFirstLineAndDots) {
  const SourceText source("a.rcl", "x = (1 +\n  2;\n");
  EXPECT_EQ(fragment(source, {4, 13}), "(1 + ...");
}

TEST(Fragment, OfARangeEndingWithItsLineBreakStaysOnOneLine) {
  const SourceText source("a.rcl", "say \"hi\nforward 1;\n");
  EXPECT_EQ(fragment(source, {4, 8}), "\"hi");
  const SourceText crlf("a.rcl", "say \"hi\r\nforward 1;\r\n");
  EXPECT_EQ(fragment(crlf, {4, 9}), "\"hi");
}

TEST(Fragment, OfAnEmptyRangeIsTheTrimmedLineUpToIt) {
  const SourceText source("a.rcl", "if x:\n    forward 1\n    turnleft 90;\n");
  EXPECT_EQ(fragment(source, after(source, "forward 1")), "forward 1");
  EXPECT_EQ(fragment(source, after(source, "forward")), "forward");
  EXPECT_EQ(fragment(source, {0, 0}), "");
}

TEST(Fragment, OfARangeHoldingOnlyALineBreakCountsAsEmpty) {
  const SourceText source("a.rcl", "  forward 1\nslam;\n");
  const TextRange lineBreak = {11, 12};
  ASSERT_EQ(source.slice(lineBreak), "\n");
  EXPECT_EQ(fragment(source, lineBreak), "forward 1");
}

TEST(Fragment, ClampsRangesPastTheEnd) {
  const SourceText source("a.rcl", "forward 1");
  EXPECT_EQ(fragment(source, {8, 500}), "1");
  EXPECT_EQ(fragment(source, {500, 600}), "forward 1");
  EXPECT_EQ(fragment(source, {7, 2}), "forward") << "an end before the begin is the begin";
}

TEST(Fragment, IsCutWhenLong) {
  const std::string name(1000, 'a');
  const SourceText source("a.rcl", "say " + name + ";\n");
  EXPECT_EQ(fragment(source, rangeOf(source, name)),
            std::string(kMaxFragmentCodePoints, 'a') + " ...");
  EXPECT_EQ(fragment(source, after(source, name)),
            "... " + std::string(kMaxFragmentCodePoints, 'a'));
}

TEST(Fragment, CutsAtCodePoints) {
  std::string text = "say ";
  for (int i = 0; i < 300; ++i) {
    text += "\xC3\xA9"; // é
  }
  const SourceText source("a.rcl", text);
  std::string expected;
  for (uint32_t i = 0; i < kMaxFragmentCodePoints; ++i) {
    expected += "\xC3\xA9";
  }
  EXPECT_EQ(fragment(source, {4, source.size()}), expected + " ...");
  EXPECT_EQ(fragment(source, {source.size(), source.size()}), "... " + expected);
}

TEST(Fragment, RepairsInvalidUtf8) {
  const SourceText source("a.rcl", "say \xFF\xFE;\n");
  EXPECT_EQ(fragment(source, {4, 6}), "\xEF\xBF\xBD\xEF\xBF\xBD");
}

TEST(PositionMap, AgreesWithLineColumnInAnyOrder) {
  std::string text = "slam;\r\n\tgoto 1, 4;\n";
  text += "say \"\xF0\x9F\x98\x80 caf\xC3\xA9\";\n"; // astral and two-byte characters
  text += "x = \xFF\xE2\x82;\n";                     // invalid and truncated sequences
  text += std::string(500, 'y') + "\n\nend";
  const SourceText source("a.rcl", text);

  std::vector<uint32_t> offsets;
  for (uint32_t i = 0; i <= source.size() + 2; ++i) {
    offsets.push_back(i);
  }
  std::vector<std::vector<uint32_t>> orders{offsets, {offsets.rbegin(), offsets.rend()}};
  std::mt19937 random(7);
  for (int i = 0; i < 3; ++i) {
    std::shuffle(offsets.begin(), offsets.end(), random);
    orders.push_back(offsets);
  }
  for (const auto& order : orders) {
    render::PositionMap positions(source);
    for (const uint32_t offset : order) {
      ASSERT_EQ(positions.at(offset), source.lineColumn(offset)) << "offset " << offset;
    }
  }
}

TEST(DisplayText, ReplacesWhatATerminalWouldObey) {
  EXPECT_EQ(render::displayText("a\x1b[31mb"), "a\xEF\xBF\xBD[31mb");
  EXPECT_EQ(render::displayText("a\nb\tc"), "a b c");
  EXPECT_EQ(render::displayText("\xE2\x80\xAE"
                                "evil"),
            "\xEF\xBF\xBD"
            "evil"); // U+202E
  EXPECT_EQ(render::displayText("caf\xC3\xA9 \xF0\x9F\x98\x80"), "caf\xC3\xA9 \xF0\x9F\x98\x80");
  EXPECT_EQ(render::displayText("\xC2\x9B"), "\xEF\xBF\xBD"); // C1 control CSI
}

TEST(DescribeFix, SaysTheEditInWords) {
  const SourceText source("a.rcl", "graps \"cup\"\n");
  EXPECT_EQ(render::describeFix(source, {"", {11, 11}, ";"}), "insert ';'");
  EXPECT_EQ(render::describeFix(source, {"", {0, 5}, "grasp"}), "replace 'graps' with 'grasp'");
  EXPECT_EQ(render::describeFix(source, {"", {5, 6}, ""}), "remove ' '");
  EXPECT_EQ(render::describeFix(source, {"", {11, 11}, ";\n"}), "insert ';\\n'");
  // A statement inserted before the first one of a line goes on a line of its own.
  EXPECT_EQ(render::describeFix(source, {"", {0, 0}, "slam;\n"}), "insert 'slam;' on a line of its own");
}

} // namespace
} // namespace rcl
