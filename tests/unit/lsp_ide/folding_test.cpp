// Folding ranges: one per block with a header, from the header to the block's last line,
// comment runs, and nothing a client could not use (one-line ranges, unsorted ones).
#include "analysis/folding.h"
#include "corpus.h"

#include <gtest/gtest.h>

namespace rcl::lsp {
namespace {

std::vector<FoldingRange> folds(std::string text) {
  const Compilation compilation(SourceText("t.rcl", std::move(text)));
  return foldingRanges(compilation);
}

using F = FoldingRange;
constexpr FoldingKind R = FoldingKind::Region;
constexpr FoldingKind C = FoldingKind::Comment;

TEST(Folding, EachArmOfAnIfFoldsUpToItsLastLine) {
  EXPECT_EQ(folds("if True:\n    say 1;\n    say 2;\nelif False:\n    say 3;\nelse:\n"
                  "    say 4;\n    say 5;\nsay 6;\n"),
            (std::vector<F>{{0, 2, R}, {3, 4, R}, {5, 7, R}}));
}

TEST(Folding, NestedLoopsAndBlocksEndingAtEndOfFile) {
  EXPECT_EQ(folds("for o in get_objects:\n    while True:\n        say o;\n        break;"),
            (std::vector<F>{{0, 3, R}, {1, 3, R}}));
}

TEST(Folding, AHeaderSpanningLinesFoldsFromItsFirstLine) {
  EXPECT_EQ(folds("if (True and\n    False):\n    say 1;\n"), (std::vector<F>{{0, 2, R}}));
}

TEST(Folding, SameLineBodiesAndUnexpectedIndentsGiveNone) {
  EXPECT_TRUE(folds("if True: say 1;\nwhile False: pass;\n").empty());
  EXPECT_TRUE(folds("say 1;\n    say 2;\n    say 3;\n").empty());
}

TEST(Folding, ABrokenHeaderStillFoldsItsBody) {
  EXPECT_EQ(folds("if True\n    say 1;\n    say 2;\n"), (std::vector<F>{{0, 2, R}}));
}

TEST(Folding, RunsOfCommentLines) {
  EXPECT_EQ(folds("# a\n# b\n  # c\nsay 1;  # trailing\n# lone\nsay 2;\n# d\n# e\n"),
            (std::vector<F>{{0, 2, C}, {6, 7, C}}));
  // A trailing comment is code's line: it breaks a run.
  EXPECT_EQ(folds("# a\nsay 1; # b\n# c\n"), (std::vector<F>{}));
}

TEST(Folding, CommentsInsideABlockFoldOnTheirOwnToo) {
  EXPECT_EQ(folds("while True:\n    # why\n    # and how\n    break;\n"),
            (std::vector<F>{{0, 3, R}, {1, 2, C}}));
}

TEST(Folding, UsableRangesOnTheWholeCorpus) {
  for (const auto& file : testing::corpus()) {
    const Compilation compilation(SourceText(file.name, file.text));
    const std::vector<F> ranges = foldingRanges(compilation);
    for (size_t i = 0; i < ranges.size(); ++i) {
      EXPECT_LT(ranges[i].startLine, ranges[i].endLine) << file.name;
      EXPECT_LT(ranges[i].endLine, compilation.source().lineCount()) << file.name;
      if (i > 0) {
        EXPECT_LE(ranges[i - 1].startLine, ranges[i].startLine) << file.name;
      }
    }
  }
}

} // namespace
} // namespace rcl::lsp
