#include "analysis/positions.h"

#include <gtest/gtest.h>

namespace rcl::lsp {
namespace {

// "😀" is U+1F600: four bytes in UTF-8, a surrogate pair (two units) in UTF-16.
const std::string kAstral = "say \"\xF0\x9F\x98\x80x\";\nforward 1;\n";

TEST(Positions, Utf16CountsAnAstralCharacterAsTwoUnits) {
  const SourceText text("t.rcl", kAstral);
  const uint32_t x = static_cast<uint32_t>(kAstral.find('x'));
  EXPECT_EQ(positionAt(text, x, PositionEncoding::Utf16), (Position{0, 7}));
  EXPECT_EQ(offsetAt(text, {0, 7}, PositionEncoding::Utf16), x);
}

TEST(Positions, Utf8CountsBytes) {
  const SourceText text("t.rcl", kAstral);
  const uint32_t x = static_cast<uint32_t>(kAstral.find('x'));
  EXPECT_EQ(positionAt(text, x, PositionEncoding::Utf8), (Position{0, 9}));
  EXPECT_EQ(offsetAt(text, {0, 9}, PositionEncoding::Utf8), x);
}

TEST(Positions, AColumnInsideASurrogatePairSnapsToTheCharacterStart) {
  const SourceText text("t.rcl", kAstral);
  EXPECT_EQ(offsetAt(text, {0, 6}, PositionEncoding::Utf16), 5u);
}

TEST(Positions, AColumnInsideAUtf8SequenceSnapsToTheCharacterStart) {
  const SourceText text("t.rcl", kAstral);
  for (uint32_t column = 5; column < 9; ++column) {
    EXPECT_EQ(offsetAt(text, {0, column}, PositionEncoding::Utf8), 5u) << column;
  }
  // An offset inside the sequence is never reported as a position inside it either.
  EXPECT_EQ(positionAt(text, 7, PositionEncoding::Utf16), (Position{0, 5}));
}

TEST(Positions, PositionsPastTheEndClamp) {
  const SourceText text("t.rcl", kAstral);
  const uint32_t lineEnd = static_cast<uint32_t>(kAstral.find('\n'));
  EXPECT_EQ(offsetAt(text, {0, 1000}, PositionEncoding::Utf16), lineEnd);
  EXPECT_EQ(offsetAt(text, {0, 1000}, PositionEncoding::Utf8), lineEnd);
  EXPECT_EQ(offsetAt(text, {99, 3}, PositionEncoding::Utf16), text.size());
  EXPECT_EQ(positionAt(text, 100000, PositionEncoding::Utf16), (Position{2, 0}));
}

TEST(Positions, TheEndOfATextEndingInANewlineIsTheNextLine) {
  const SourceText text("t.rcl", "slam;\n");
  EXPECT_EQ(positionAt(text, text.size(), PositionEncoding::Utf16), (Position{1, 0}));
  EXPECT_EQ(offsetAt(text, {1, 0}, PositionEncoding::Utf16), text.size());
}

TEST(Positions, CrLfLineEndsAreNotColumns) {
  const SourceText text("t.rcl", "slam;\r\nwait 1;\r\n");
  EXPECT_EQ(offsetAt(text, {0, 50}, PositionEncoding::Utf16), 5u);
  EXPECT_EQ(positionAt(text, 6, PositionEncoding::Utf16), (Position{0, 5})); // on the '\n'
  EXPECT_EQ(offsetAt(text, {1, 0}, PositionEncoding::Utf16), 7u);
}

TEST(Positions, RoundTripEveryCharacterStart) {
  const std::string code = "x = \"\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80\";\nsay x;\n";
  const SourceText text("t.rcl", code);
  for (uint32_t offset = 0; offset <= text.size(); ++offset) {
    if (offset < text.size() && (static_cast<unsigned char>(code[offset]) & 0xC0) == 0x80) {
      continue;
    }
    for (auto encoding : {PositionEncoding::Utf16, PositionEncoding::Utf8}) {
      EXPECT_EQ(offsetAt(text, positionAt(text, offset, encoding), encoding), offset) << offset;
    }
  }
}

} // namespace
} // namespace rcl::lsp
