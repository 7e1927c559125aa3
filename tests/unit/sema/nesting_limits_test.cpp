// `rclc check` and `rclc compile` agree on nesting (sema/nesting.h): a program at Python's limit
// passes the analysis and the emitter, one level deeper fails both, with one error however
// deep it goes.
#include "codegen/python_emitter.h"
#include "pipeline/compilation.h"

#include <gtest/gtest.h>
#include <stdexcept>
#include <string>
#include <vector>

namespace rcl {
namespace {

std::string indent(int depth) {
  return std::string(static_cast<size_t>(depth) * 2, ' ');
}

/// `depth` nested loops (for and while in turn) around `say 1;`.
std::string nestedLoops(int depth) {
  std::string text = "k = True;\n";
  for (int i = 0; i < depth; ++i) {
    text += indent(i) + (i % 2 ? "while k:\n" : "for x" + std::to_string(i) + " in [1]:\n");
  }
  return text + indent(depth) + "say 1;\n";
}

std::string nestedIfs(int depth) {
  std::string text = "k = True;\n";
  for (int i = 0; i < depth; ++i) {
    text += indent(i) + "if k:\n";
  }
  return text + indent(depth) + "say 1;\n";
}

struct Both {
  Compilation c;
  CodegenResult python;
  explicit Both(std::string text)
      : c(SourceText("t.rcl", std::move(text))),
        python(emitPython(c.program(), c.source(), c.commands())) {}
  /// "line:code" of every error.
  std::vector<std::string> errors() const {
    std::vector<std::string> out;
    for (const Diagnostic& d : c.diagnostics()) {
      if (d.severity == Severity::Error) {
        out.push_back(std::to_string(c.source().lineColumn(d.range.begin).line) + ":" + d.code);
      }
    }
    return out;
  }
  const Diagnostic& firstError() const {
    for (const Diagnostic& d : c.diagnostics()) {
      if (d.severity == Severity::Error) {
        return d;
      }
    }
    throw std::logic_error("no error");
  }
  std::string text(const Diagnostic& d) const { return std::string(c.source().slice(d.range)); }
};
using Codes = std::vector<std::string>;

TEST(NestingLimits, LoopsAtTheLimitPassCheckAndCompile) {
  const Both b(nestedLoops(kMaxLoopDepth));
  EXPECT_EQ(b.errors(), Codes{});
  EXPECT_TRUE(b.python.ok()) << b.python.error->message;
}

TEST(NestingLimits, OneLoopDeeperFailsCheckAndCompile) {
  const Both b(nestedLoops(kMaxLoopDepth + 1));
  ASSERT_EQ(b.errors(), Codes{"22:M010"}); // line 1 is `k = True;`
  const Diagnostic& d = b.firstError();
  EXPECT_EQ(d.phase, Phase::Semantic);
  EXPECT_EQ(b.text(d), "for x20 in [1]");
  EXPECT_EQ(d.message, "this loop is nested inside 20 other loops, but Python allows at most 20 "
                       "levels of loops, so the program cannot be compiled");
  EXPECT_EQ(d.hint, "flatten it: move the inner part into a separate loop after this one, or use "
                    "fewer levels of loops");
  ASSERT_FALSE(b.python.ok());
  EXPECT_EQ(b.python.error->message, "loops nested deeper than 20 levels cannot be compiled to "
                                     "Python");
}

TEST(NestingLimits, ADeepNestOfLoopsIsOneError) {
  // Short of kMaxBlockDepth, so the loops are the only limit crossed.
  EXPECT_EQ(Both(nestedLoops(kMaxBlockDepth)).errors(), Codes{"22:M010"});
}

TEST(NestingLimits, EveryLoopPastTheLimitIsItsOwnMistake) {
  // Two loops side by side inside the twentieth: each is reported.
  std::string text = nestedLoops(kMaxLoopDepth);
  text += indent(kMaxLoopDepth) + "while k:\n" + indent(kMaxLoopDepth + 1) + "break;\n";
  text += indent(kMaxLoopDepth) + "for y in [2]:\n" + indent(kMaxLoopDepth + 1) + "say y;\n";
  const Both b(text);
  EXPECT_EQ(b.errors(), (Codes{"23:M010", "25:M010"}));
  EXPECT_FALSE(b.python.ok());
}

TEST(NestingLimits, UnreachableLoopsCountAsTheEmitterCountsThem) {
  // The analysis does not follow code after a break, but the emitter still writes it.
  std::string text = nestedLoops(kMaxLoopDepth);
  text += indent(kMaxLoopDepth) + "break;\n";
  text += indent(kMaxLoopDepth) + "for y in [2]:\n" + indent(kMaxLoopDepth + 1) + "say y;\n";
  const Both b(text);
  EXPECT_EQ(b.errors(), Codes{"24:M010"});
  EXPECT_FALSE(b.python.ok());
}

TEST(NestingLimits, IfBlocksDoNotCountAsLoops) {
  // 20 loops, each inside an if: 40 blocks deep, and Python compiles it.
  std::string text = "k = True;\n";
  for (int i = 0; i < 2 * kMaxLoopDepth; ++i) {
    text += indent(i) + (i % 2 ? "while k:\n" : "if k:\n");
  }
  text += indent(2 * kMaxLoopDepth) + "break;\n";
  const Both b(text);
  EXPECT_EQ(b.errors(), Codes{});
  EXPECT_TRUE(b.python.ok()) << b.python.error->message;
}

TEST(NestingLimits, BlocksAtTheLimitPassCheckAndCompile) {
  const Both b(nestedIfs(kMaxBlockDepth));
  EXPECT_EQ(b.errors(), Codes{});
  EXPECT_TRUE(b.python.ok()) << b.python.error->message;
}

TEST(NestingLimits, OneBlockDeeperFailsCheckAndCompile) {
  const Both b(nestedIfs(kMaxBlockDepth + 1));
  // Where the block past the limit begins: right after the header `if k:` on line 98.
  ASSERT_EQ(b.errors(), Codes{"98:M009"});
  EXPECT_EQ(b.firstError().message,
            "blocks are nested more than 96 levels deep, more than Python can compile; rcl does "
            "not check deeper");
  ASSERT_FALSE(b.python.ok());
  EXPECT_EQ(b.python.error->message, "blocks nested deeper than 96 levels cannot be compiled to "
                                     "Python");
}

TEST(NestingLimits, ThousandsOfLevelsGiveOneErrorPerLimit) {
  EXPECT_EQ(Both(nestedIfs(3000)).errors(), Codes{"98:M009"});
  EXPECT_EQ(Both(nestedLoops(3000)).errors(), (Codes{"22:M010", "98:M009"}));
}

} // namespace
} // namespace rcl
