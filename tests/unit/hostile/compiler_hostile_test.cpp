// Hostile program texts through every phase (lex, parse, CFG, semantic analysis, Python code
// generation) and through `rclc check`, each in a child process (isolated.h), asserting the
// exact outcome, that the process stays alive, and bounds on its peak memory and time. The
// lexer's and parser's own hostile tests (tests/unit/lexer, tests/unit/parser) cover those
// phases alone; these are the whole-pipeline ones issue 8 asks for.
//
// Bounds are for a plain RelWithDebInfo build on the project's machine (2 shared cores); under
// a sanitizer they are multiplied by sanitizerFactor(). Each bound is about twice what was
// measured, stated beside it.
#include "codegen/python_emitter.h"
#include "isolated.h"
#include "parser/parser.h"
#include "pipeline/compilation.h"

#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <sstream>
#include <string>

namespace rcl::hostile {
namespace {

constexpr size_t kMiB = size_t{1} << 20;

std::string codesOf(const Compilation& c) {
  std::string codes;
  for (const Diagnostic& d : c.diagnostics()) {
    codes += (codes.empty() ? "" : " ") + d.code;
  }
  return codes;
}

/// Runs CPython on a module: "python: ok" when it compiles, with `run` (a robot that prints
/// every call) executed when `execute` is set.
std::string pythonVerdict(const std::string& module, bool execute) {
  TempDir dir;
  std::ofstream(dir.file("m.py"), std::ios::binary) << module;
  std::ofstream(dir.file("check.py")) << "import ast, sys\n"
                                         "src = open(sys.argv[1]).read()\n"
                                         "ast.parse(src)\n"
                                         "code = compile(src, 'm.py', 'exec')\n"
                                         "if len(sys.argv) > 2:\n"
                                         "    class Robot:\n"
                                         "        def __getattr__(self, name):\n"
                                         "            return lambda *a: print(name, *a)\n"
                                         "    env = {}\n"
                                         "    exec(code, env)\n"
                                         "    env['run'](Robot())\n";
  const std::string command = "/usr/bin/python3 " + dir.file("check.py") + " " + dir.file("m.py") +
                              (execute ? " run" : "") + " > " + dir.file("out") + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(dir.file("out"));
  std::stringstream out;
  out << in.rdbuf();
  return status == 0 ? "python: ok\n" + out.str() : "python: FAILED\n" + out.str();
}

/// Everything a hostile text leads to, as text to compare: the diagnostic codes, the counts
/// omitted, whether codegen emitted a module, and (when asked) CPython's verdict on it.
std::string pipelineSummary(const std::string& text, bool checkPython, bool execute = false) {
  const Compilation c(SourceText("hostile.rcl", text));
  std::string out = "codes: " + codesOf(c) + "\n";
  out += "omitted errors: " + std::to_string(c.omitted().errors) + "\n";
  out += "cfg nodes > 1: " + std::string(c.cfg().nodes().size() > 1 ? "yes" : "no") + "\n";
  const CodegenResult python = emitPython(c.program(), c.source(), c.commands());
  out += "codegen: " + (python.ok() ? std::string("ok") : python.error->message) + "\n";
  if (checkPython && python.ok()) {
    out += pythonVerdict(python.python, execute);
  }
  return out;
}

void expectBounded(const Outcome& o, double maxMiB, double maxSeconds) {
  EXPECT_TRUE(o.exited && o.exitCode == 0) << o.status();
  EXPECT_LT(o.peakMiB(), maxMiB * sanitizerFactor()) << "peak RSS";
  EXPECT_LT(o.seconds, maxSeconds * sanitizerFactor()) << "wall time";
  std::printf("  peak %.1f MiB, %.2f s\n", o.peakMiB(), o.seconds);
}

TEST(HostilePipeline, OneMegabyteLine) {
  // 262 144 additions on one line: a left-deep tree a quarter of a million levels deep, which
  // codegen splits into temporaries (python_emitter.h, "Deep expressions").
  std::string line = "x = 1";
  while (line.size() < kMiB) {
    line += " + 1";
  }
  const Outcome o = runIsolated([&] { return pipelineSummary(line + ";\nsay x;\n", true, true); });
  EXPECT_EQ(o.output, "codes: \nomitted errors: 0\ncfg nodes > 1: yes\ncodegen: ok\npython: ok\n"
                      "say " +
                          std::to_string((line.size() - 5) / 4 + 1) + ".0\n");
  expectBounded(o, 256, 60); // measured: 122 MiB, 12 s with a load of 15 on 2 cores
}

TEST(HostilePipeline, HundredThousandNestedParentheses) {
  const std::string text =
      "x = " + std::string(100000, '(') + "1" + std::string(100000, ')') + ";\nsay x;\n";
  const Outcome o = runIsolated([&] { return pipelineSummary(text, true, true); });
  EXPECT_EQ(o.output,
            "codes: \nomitted errors: 0\ncfg nodes > 1: yes\ncodegen: ok\npython: ok\nsay 1.0\n");
  expectBounded(o, 128, 30); // measured: 22 MiB, 1.6 s
}

TEST(HostilePipeline, HundredThousandNestedListsNotsAndMinuses) {
  const Outcome o = runIsolated([&] {
    return pipelineSummary(
        "x = " + std::string(100000, '[') + "1" + std::string(100000, ']') +
            ";\ny = " + std::string(100000, '-') + "1;\nz = " +
            [] {
              std::string s;
              for (int i = 0; i < 100001; ++i) {
                s += "not ";
              }
              return s;
            }() +
            "True;\nsay x;\nsay y;\nsay z;\n",
        true);
  });
  EXPECT_EQ(o.output, "codes: \nomitted errors: 0\ncfg nodes > 1: yes\ncodegen: ok\npython: ok\n");
  expectBounded(o, 256, 60); // measured: 60 MiB, 9 s
}

TEST(HostilePipeline, HundredThousandElifArms) {
  // Regression: the chain was emitted as 100 000 `elif`s, which CPython refuses
  // ("maximum recursion depth exceeded during compilation" from about 1500 arms). 5000 arms
  // under a sanitizer, still past that limit (ASan at a load of 30: 330 s for 100 000).
  const int arms = sanitizerFactor() > 1 ? 5000 : 100000;
  std::string text = "x = " + std::to_string(arms - 3456) + ";\nif x == 0:\n    say 0;\n";
  for (int i = 1; i < arms; ++i) {
    text += "elif x == " + std::to_string(i) + ":\n    say " + std::to_string(i) + ";\n";
  }
  text += "else:\n    say x;\n";
  const Outcome o = runIsolated([&] { return pipelineSummary(text, true, true); });
  EXPECT_EQ(o.output, "codes: \nomitted errors: 0\ncfg nodes > 1: yes\ncodegen: ok\npython: "
                      "ok\nsay " +
                          std::to_string(arms - 3456) + ".0\n");
  expectBounded(o, 512, 120); // measured: 137 MiB, 11 s (rclc compile, plain build, load 15)
}

TEST(HostilePipeline, TenThousandNestedBlocks) {
  // 10 000 levels of one-space indentation is 50 MB of spaces: 100 000 would be 5 GB, so
  // blocks are tested as deep as a file can reasonably hold. The analysis stops at 100 levels
  // with one error; nothing recurses.
  std::string text = "x = True;\n";
  for (int depth = 0; depth < 10000; ++depth) {
    text += std::string(static_cast<size_t>(depth), ' ') + "if x:\n";
  }
  text += std::string(10000, ' ') + "say 1;\n";
  const Outcome o = runIsolated([&] { return pipelineSummary(text, false); });
  EXPECT_EQ(o.output, "codes: M009\nomitted errors: 0\ncfg nodes > 1: yes\ncodegen: blocks "
                      "nested deeper than 96 levels cannot be compiled to Python\n");
  expectBounded(o, 512, 60); // measured: 63 MiB, 5 s
}

TEST(HostilePipeline, TenThousandNestedLoops) {
  // As deep as TenThousandNestedBlocks, in loops: one M010 at the 21st loop (Python's limit of
  // nested loops) and one M009 at the 97th block, not one per level; nothing recurses.
  std::string text = "x = True;\n";
  for (int depth = 0; depth < 10000; ++depth) {
    text += std::string(static_cast<size_t>(depth), ' ') + "while x:\n";
  }
  text += std::string(10000, ' ') + "say 1;\n";
  const Outcome o = runIsolated([&] { return pipelineSummary(text, false); });
  EXPECT_EQ(o.output, "codes: M010 M009\nomitted errors: 0\ncfg nodes > 1: yes\ncodegen: loops "
                      "nested deeper than 20 levels cannot be compiled to Python\n");
  expectBounded(o, 256, 60); // measured: 111 MiB (50 of them the text), 0.5 s
}

TEST(HostilePipeline, AMillionSyntaxErrors) {
  // One syntax error per line. The parser keeps kMaxSyntaxDiagnostics and counts the rest,
  // Compilation keeps DiagnosticCap::kDefaultLimit and counts the rest: the million is reported
  // exactly, memory stays bounded (before the parser's cap: 850 MB).
  std::string text;
  text.reserve(9 * 1000000);
  for (int i = 0; i < 1000000; ++i) {
    text += "x = = 1;\n";
  }
  const Outcome o = runIsolated([&] {
    const Compilation c(SourceText("hostile.rcl", text));
    return std::to_string(c.diagnostics().size()) + " kept, " + std::to_string(c.omitted().errors) +
           " errors omitted, first " + c.diagnostics().front().code + " at " +
           std::to_string(c.diagnostics().front().range.begin);
  });
  EXPECT_EQ(o.output, "1000 kept, 999000 errors omitted, first S004 at 4");
  // measured under ASan (load 30): 1057 MiB, 120 s; before the cap, a plain rclc check took
  // 850 MB, some 700 of them the million kept diagnostics. What is left grows with the file
  // (tokens, tree, CFG), not with the number of errors. A plain build measured 405 MiB (528 MiB
  // while the analysis kept an undo entry per top-level assignment).
  expectBounded(o, 640, 120);
}

TEST(HostilePipeline, AMillionSemanticErrors) {
  // One type error per line. The analyser keeps kMaxSemanticDiagnostics and counts the rest,
  // Compilation keeps DiagnosticCap::kDefaultLimit of those and counts the rest: the million is
  // reported exactly. Before the analyser's cap, rclc check on this file peaked at 511 MiB.
  const auto lines = [](const std::string& line) {
    std::string text;
    text.reserve(line.size() * 1000000);
    for (int i = 0; i < 1000000; ++i) {
      text += line;
    }
    return text;
  };
  const std::string text = lines("forward \"a\";\n");
  const Outcome o = runIsolated([&] {
    const Compilation c(SourceText("hostile.rcl", text));
    const SemanticModel& s = c.semantics();
    return "analysis: " + std::to_string(s.diagnostics.size()) + " kept, " +
           std::to_string(s.omitted.errors) +
           " errors omitted; shown: " + std::to_string(c.diagnostics().size()) + " kept, " +
           std::to_string(c.omitted().errors) + " errors omitted, first " +
           c.diagnostics().front().code + " at " +
           std::to_string(c.diagnostics().front().range.begin);
  });
  EXPECT_EQ(o.output, "analysis: 10000 kept, 990000 errors omitted; shown: 1000 kept, 999000 "
                      "errors omitted, first M003 at 8");
  expectBounded(o, 512, 60); // measured: 287 MiB, 2.5 s (rclc check: 274 MiB)
  // What is left grows with the file (tokens, tree, CFG), not with the errors: the same lines
  // with a valid distance cost nearly as much.
  const std::string clean = lines("forward 1.5;\n");
  const Outcome floor = runIsolated([&] {
    const Compilation c(SourceText("clean.rcl", clean));
    return std::to_string(c.diagnostics().size());
  });
  EXPECT_EQ(floor.output, "0");
  // Under ASan the quarantine keeps freed blocks, so the ratio measured 1.254 there.
  const double ratio = sanitizerFactor() > 1 ? 1.5 : 1.25;
  EXPECT_LT(o.peakMiB(), ratio * floor.peakMiB()) << "the errors cost more than a quarter of the "
                                                     "program's own memory";
  std::printf("  without the errors: peak %.1f MiB\n", floor.peakMiB());
}

TEST(HostilePipeline, AHundredThousandNamesAndAsManyMisspellings) {
  // Every use is undeclared and one edit away from an assigned name. The did-you-mean search
  // copied and sorted every name per use (20 000 of each took 139 s), and comparing every name
  // per use would be 10^10 comparisons here: it stops suggesting after kMaxSpellingComparisons.
  // A name a suggestion pointed to counts as read, so the others get an unused-variable warning.
  constexpr size_t kNames = 100000;
  std::string text;
  char line[32];
  for (size_t i = 0; i < kNames; ++i) {
    std::snprintf(line, sizeof line, "a_%06zu = 1;\n", i);
    text += line;
  }
  for (size_t i = 0; i < kNames; ++i) {
    std::snprintf(line, sizeof line, "say b_%06zu;\n", i);
    text += line;
  }
  const Outcome o = runIsolated([&] {
    const Compilation c(SourceText("hostile.rcl", text));
    return std::to_string(c.diagnostics().size()) + " kept, " + std::to_string(c.omitted().errors) +
           " errors and " + std::to_string(c.omitted().warnings) + " warnings omitted; " +
           c.diagnostics().front().message;
  });
  const size_t suggested = kMaxSpellingComparisons / kNames;
  EXPECT_EQ(o.output, "1000 kept, 99000 errors and " + std::to_string(kNames - suggested) +
                          " warnings omitted; undeclared variable 'b_000000'; did you mean "
                          "'a_000000'?");
  expectBounded(o, 320, 60); // measured: 156 MiB, 3.2 s
}

TEST(HostilePipeline, InvalidUtf8AndNulBytes) {
  static constexpr char kText[] = "say \"\xff\xfe\";\nx\xc3 = 1;\n\xed\xa0\x80\nslam;\0\0;\n";
  const std::string text(kText, sizeof kText - 1);
  const Outcome o = runIsolated([&] { return pipelineSummary(text, false); });
  // Three invalid sequences (L007, one each), the name they broke (M101), the NUL run (L006).
  EXPECT_EQ(o.output, "codes: L007 M101 L007 L007 L006\nomitted errors: 0\ncfg nodes > 1: yes\n"
                      "codegen: the program has errors here; fix them before generating Python\n");
  expectBounded(o, 64, 10);
}

TEST(HostilePipeline, OneFollowedByTenThousandDigits) {
  // The literal overflows to +inf (lexer/literals.h): no diagnostic, and the module spells it
  // 1e999, which CPython reads as inf too.
  const std::string digits = "1" + std::string(10000, '0');
  const Outcome o = runIsolated([&] {
    return pipelineSummary("wait " + digits + ";\nx = " + digits + ";\nsay x;\n", true, true);
  });
  EXPECT_EQ(o.output, "codes: \nomitted errors: 0\ncfg nodes > 1: yes\ncodegen: ok\npython: "
                      "ok\nwait inf\nsay inf\n");
  expectBounded(o, 64, 10);
}

TEST(HostilePipeline, AStringThatDoublesSixtyTimes) {
  // Constant propagation keeps a string only up to kMaxConstantStringBytes; past it the value is
  // a string of unknown content, so 2^61 bytes are never built. `==` on it is no longer folded.
  std::string text = "s = \"ab\";\n";
  for (int i = 0; i < 60; ++i) {
    text += "s = s + s;\n";
  }
  text += "if s == \"ab\":\n    say s;\n";
  const Outcome o = runIsolated([&] { return pipelineSummary(text, true); });
  EXPECT_EQ(o.output, "codes: \nomitted errors: 0\ncfg nodes > 1: yes\ncodegen: ok\npython: ok\n");
  expectBounded(o, 64, 10); // measured: 20 MiB, 0.05 s; before the cap it never finished
}

TEST(HostilePipeline, ThreeHundredThousandConcatenationsOfTwoKilobytes) {
  // Every concatenated constant stays in the analysis's ValueStore until it ends; its budget
  // (kMaxConstantStoreBytes, 16 MiB) keeps this at megabytes, not the 1.2 GB it would be.
  std::string text = "s = \"" + std::string(2000, 'a') + "\";\n";
  for (int i = 0; i < 300000; ++i) {
    text += "t = s + s;\n";
  }
  text += "say t;\n";
  // The check alone (what the editor runs on each keystroke): tokens and tree are the floor.
  const Outcome o = runIsolated([&] {
    const Compilation c(SourceText("hostile.rcl", text));
    return "codes: " + codesOf(c) + "\n";
  });
  EXPECT_EQ(o.output, "codes: \n");
  expectBounded(o, 320, 20); // measured: 189 MiB, 0.9 s; with no budget it took 1327 MiB
}

TEST(HostileCli, HundredMegabyteFileThroughRclcCheck) {
  // examples/programs/fetch_bottle.rcl (an LLM-style program: comments, commands, one if)
  // repeated to 100 MB (20 MB under a sanitizer, whose point is memory errors, not this bound).
  // rclc check reads it, checks it and reports nothing.
  const size_t size = sanitizerFactor() > 1 ? 20 * kMiB : 100 * kMiB;
  std::ifstream in(RCL_EXAMPLE_PROGRAM, std::ios::binary);
  const std::string chunk{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  ASSERT_GT(chunk.size(), 100U);
  TempDir dir;
  {
    std::ofstream out(dir.file("big.rcl"), std::ios::binary);
    for (size_t written = 0; written < size; written += chunk.size()) {
      out << chunk;
    }
  }
  const Outcome o = runCommand({RCL_RCLC, "check", dir.file("big.rcl")});
  EXPECT_EQ(o.output, "");
  // measured: 775 MiB (7.5 bytes of memory per byte of this source), 61 s at a load of 15 on
  // 2 cores; about 4 s unloaded (the full-check floor is 20 MB/s, docs/performance.md).
  // Branchier code costs more: an if and a while every 140 bytes took 33 bytes per byte.
  expectBounded(o, 1200 * static_cast<double>(size) / (100 * kMiB), 150);
}

TEST(HostileCli, AMillionUndeclaredVariablesThroughRclcCheck) {
  // Issue 8's case: `x = undefined_name_N;` a million times, each an M001 on a new name. The
  // LLM feedback lists 20 and counts every one of the rest.
  TempDir dir;
  {
    std::ofstream bad(dir.file("undeclared.rcl"), std::ios::binary);
    std::ofstream clean(dir.file("clean.rcl"), std::ios::binary);
    clean << "x = 1;\n";
    for (int i = 0; i < 1000000; ++i) {
      bad << "x = undefined_name_" << i << ";\n";
      clean << "_undefined_name_" << i << " = x;\n"; // the same names, assigned: no error
    }
  }
  const Outcome o = runCommand({RCL_RCLC, "check", "--format", "llm", dir.file("undeclared.rcl")});
  EXPECT_TRUE(o.exited && o.exitCode == 1) << o.status();
  EXPECT_EQ(o.output.rfind("Your RCL program has 1000000 errors.\n\nError 1 (semantic error) at "
                           "line 1: undeclared variable 'undefined_name_0'.",
                           0),
            0U)
      << o.output.substr(0, 200);
  EXPECT_NE(o.output.find("\n...and 999980 more errors.\n"), std::string::npos);
  // measured: 776 MiB, 11 s; before the analyser's cap 1266 MiB. Most of it is the analysis's
  // state per name (a million names), which the clean file below has too: the comparison with
  // it, not this bound, is what says the errors themselves cost little.
  EXPECT_LT(o.peakMiB(), 1536 * sanitizerFactor()) << "peak RSS";
  EXPECT_LT(o.seconds, 150 * sanitizerFactor()) << "wall time";
  std::printf("  peak %.1f MiB, %.2f s\n", o.peakMiB(), o.seconds);
  const Outcome floor = runCommand({RCL_RCLC, "check", dir.file("clean.rcl")});
  EXPECT_TRUE(floor.exited && floor.exitCode == 0 && floor.output.empty()) << floor.output;
  // Under ASan the quarantine keeps freed blocks, so the ratio measured 1.254 there.
  const double ratio = sanitizerFactor() > 1 ? 1.5 : 1.25;
  EXPECT_LT(o.peakMiB(), ratio * floor.peakMiB()) << "the errors cost more than a quarter of the "
                                                     "program's own memory";
  std::printf("  without the errors: peak %.1f MiB\n", floor.peakMiB());
}

} // namespace
} // namespace rcl::hostile
