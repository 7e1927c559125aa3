// Hostile program texts through every phase (lex, parse, CFG, semantic analysis, Python code
// generation) and through `rclc check`, each in a child process (isolated.h), asserting the
// exact outcome, that the process stays alive, a bound on its peak memory, and that the work it
// costs grows linearly: the heap allocations of the case at n against n / 2 (allocation_count.h),
// which are the same on every run, fast machine or loaded one. No test here states a time: what
// each case costs in CPU is a row of the benchmark table (tests/bench/hostile), and a case that
// hangs is stopped by ctest's timeout. The lexer's and parser's own hostile tests
// (tests/unit/lexer, tests/unit/parser) cover those phases alone; these are the whole-pipeline
// ones issue 8 asks for.
//
// Memory bounds are for a plain RelWithDebInfo build; under a sanitizer they are multiplied by
// sanitizerFactor(). Each bound is about twice what was measured, stated beside it.
#include "codegen/python_emitter.h"
#include "hostile_texts.h"
#include "isolated.h"
#include "parser/parser.h"
#include "pipeline/compilation.h"
#include "sema/abstract_value.h"

#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <sstream>
#include <string>

namespace rcl::hostile {
namespace {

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

/// The whole pipeline on `text` without CPython, in a child: its work and outcome.
Outcome pipelineWork(const std::string& text) {
  return runIsolated([&] { return pipelineSummary(text, false); });
}

void expectAlive(const Outcome& o, double maxMiB) {
  EXPECT_TRUE(o.exited && o.exitCode == 0) << o.status();
  EXPECT_LT(o.peakMiB(), maxMiB * sanitizerFactor()) << "peak RSS";
  std::printf("  peak %.1f MiB; %" PRIu64 " allocations, %.1f MiB allocated (%.2f s CPU)\n",
              o.peakMiB(), o.work.allocations, static_cast<double>(o.work.bytes) / kMiB,
              o.cpuSeconds);
}

/// Linear growth: the input `growth` times as large (2: n against n / 2) costs at most
/// kWorkSlack times `growth` as many allocations and bytes allocated. The slack admits the
/// logarithmic factors of growing vectors and hash tables (n log n doubles to about 2.1) and
/// not a quadratic step (4). Both outcomes must be of the same case, the same phases.
constexpr double kWorkSlack = 1.25;
void expectLinearWork(const Outcome& half, const Outcome& full, double growth = 2.0) {
  EXPECT_TRUE(half.exited && half.exitCode == 0) << half.status();
  ASSERT_GT(half.work.allocations, 0U) << "the allocation counter is not linked in";
  const auto ratio = [](uint64_t a, uint64_t b) {
    return static_cast<double>(a) / static_cast<double>(b);
  };
  const double allocations = ratio(full.work.allocations, half.work.allocations);
  const double bytes = ratio(full.work.bytes, half.work.bytes);
  EXPECT_LE(allocations, kWorkSlack * growth) << "allocations grow faster than the input";
  EXPECT_LE(bytes, kWorkSlack * growth) << "bytes allocated grow faster than the input";
  std::printf("  work against an input %.0fx smaller: x%.2f allocations, x%.2f bytes\n", growth,
              allocations, bytes);
}

/// Builds the command table in the parent, so that no child's count includes it.
class HostileEnvironment : public ::testing::Environment {
public:
  void SetUp() override { (void)CommandTable::builtin(); }
};
const auto* const kEnvironment = ::testing::AddGlobalTestEnvironment(new HostileEnvironment);

TEST(HostilePipeline, OneMegabyteLine) {
  // 262 144 additions on one line: a left-deep tree a quarter of a million levels deep, which
  // codegen splits into temporaries (python_emitter.h, "Deep expressions").
  constexpr size_t kAdditions = kMiB / 4;
  const std::string text = additionsLine(kAdditions);
  const Outcome o = runIsolated([&] { return pipelineSummary(text, true, true); });
  EXPECT_EQ(o.output, "codes: \nomitted errors: 0\ncfg nodes > 1: yes\ncodegen: ok\npython: ok\n"
                      "say " +
                          std::to_string(kAdditions + 1) + ".0\n");
  expectAlive(o, 256); // measured: 122 MiB
  expectLinearWork(pipelineWork(additionsLine(kAdditions / 2)), pipelineWork(text));
}

TEST(HostilePipeline, HundredThousandNestedParentheses) {
  const Outcome o =
      runIsolated([&] { return pipelineSummary(nestedParentheses(100000), true, true); });
  EXPECT_EQ(o.output,
            "codes: \nomitted errors: 0\ncfg nodes > 1: yes\ncodegen: ok\npython: ok\nsay 1.0\n");
  expectAlive(o, 128); // measured: 22 MiB
  expectLinearWork(pipelineWork(nestedParentheses(50000)), pipelineWork(nestedParentheses(100000)));
}

TEST(HostilePipeline, HundredThousandNestedListsNotsAndMinuses) {
  const Outcome o =
      runIsolated([&] { return pipelineSummary(nestedListsNotsAndMinuses(100000), true); });
  EXPECT_EQ(o.output, "codes: \nomitted errors: 0\ncfg nodes > 1: yes\ncodegen: ok\npython: ok\n");
  expectAlive(o, 256); // measured: 60 MiB
  expectLinearWork(pipelineWork(nestedListsNotsAndMinuses(50000)),
                   pipelineWork(nestedListsNotsAndMinuses(100000)));
}

TEST(HostilePipeline, HundredThousandElifArms) {
  // Regression: the chain was emitted as 100 000 `elif`s, which CPython refuses
  // ("maximum recursion depth exceeded during compilation" from about 1500 arms). 5000 arms
  // under a sanitizer, still past that limit (ASan at a load of 30: 330 s for 100 000).
  const size_t arms = sanitizerFactor() > 1 ? 5000 : 100000;
  const Outcome o = runIsolated([&] { return pipelineSummary(elifArms(arms), true, true); });
  EXPECT_EQ(o.output, "codes: \nomitted errors: 0\ncfg nodes > 1: yes\ncodegen: ok\npython: "
                      "ok\nsay " +
                          std::to_string(arms - 3456) + ".0\n");
  expectAlive(o, 512); // measured: 137 MiB
  expectLinearWork(pipelineWork(elifArms(arms / 2)), pipelineWork(elifArms(arms)));
}

TEST(HostilePipeline, TenThousandNestedBlocks) {
  // 10 000 levels of one-space indentation is 50 MB of spaces: 100 000 would be 5 GB, so
  // blocks are tested as deep as a file can reasonably hold. The analysis stops at 100 levels
  // with one error; nothing recurses. The text grows with the square of the depth, its lines
  // (tokens, nodes) with the depth: half as deep is a quarter of the bytes to read and copy and
  // half the allocations.
  const Outcome o = pipelineWork(nestedBlocks(10000, "if"));
  EXPECT_EQ(o.output, "codes: M009\nomitted errors: 0\ncfg nodes > 1: yes\ncodegen: blocks "
                      "nested deeper than 96 levels cannot be compiled to Python\n");
  expectAlive(o, 512); // measured: 63 MiB
  const Outcome half = pipelineWork(nestedBlocks(5000, "if"));
  EXPECT_LE(o.work.allocations, kWorkSlack * 2 * half.work.allocations);
  expectLinearWork(half, o, 4);
}

TEST(HostilePipeline, TenThousandNestedLoops) {
  // As deep as TenThousandNestedBlocks, in loops: one M010 at the 21st loop (Python's limit of
  // nested loops) and one M009 at the 97th block, not one per level; nothing recurses.
  const Outcome o = pipelineWork(nestedBlocks(10000, "while"));
  EXPECT_EQ(o.output, "codes: M010 M009\nomitted errors: 0\ncfg nodes > 1: yes\ncodegen: loops "
                      "nested deeper than 20 levels cannot be compiled to Python\n");
  expectAlive(o, 256); // measured: 111 MiB (50 of them the text)
  const Outcome half = pipelineWork(nestedBlocks(5000, "while"));
  EXPECT_LE(o.work.allocations, kWorkSlack * 2 * half.work.allocations);
  expectLinearWork(half, o, 4);
}

/// The check alone (what `rclc check` and the editor run), in a child: "N kept, M errors
/// omitted, first CODE at OFFSET".
Outcome checkSummary(const std::string& text) {
  return runIsolated([&] {
    const Compilation c(SourceText("hostile.rcl", text));
    return std::to_string(c.diagnostics().size()) + " kept, " + std::to_string(c.omitted().errors) +
           " errors omitted, first " + c.diagnostics().front().code + " at " +
           std::to_string(c.diagnostics().front().range.begin);
  });
}

TEST(HostilePipeline, AMillionSyntaxErrors) {
  // One syntax error per line. The parser keeps kMaxSyntaxDiagnostics and counts the rest,
  // Compilation keeps DiagnosticCap::kDefaultLimit and counts the rest: the million is reported
  // exactly, memory stays bounded (before the parser's cap: 850 MB).
  const Outcome o = checkSummary(repeatedLines("x = = 1;\n", 1000000));
  EXPECT_EQ(o.output, "1000 kept, 999000 errors omitted, first S004 at 4");
  // measured under ASan (load 30): 1057 MiB; before the cap, a plain rclc check took 850 MB,
  // some 700 of them the million kept diagnostics. What is left grows with the file (tokens,
  // tree, CFG), not with the number of errors. A plain build measured 405 MiB (528 MiB while
  // the analysis kept an undo entry per top-level assignment).
  expectAlive(o, 640);
  const Outcome half = checkSummary(repeatedLines("x = = 1;\n", 500000));
  EXPECT_EQ(half.output, "1000 kept, 499000 errors omitted, first S004 at 4");
  expectLinearWork(half, o);
}

TEST(HostilePipeline, AMillionSemanticErrors) {
  // One type error per line. The analyser keeps kMaxSemanticDiagnostics and counts the rest,
  // Compilation keeps DiagnosticCap::kDefaultLimit of those and counts the rest: the million is
  // reported exactly. Before the analyser's cap, rclc check on this file peaked at 511 MiB.
  const std::string text = repeatedLines("forward \"a\";\n", 1000000);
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
  expectAlive(o, 512); // measured: 287 MiB (rclc check: 274 MiB)
  // What is left grows with the file (tokens, tree, CFG), not with the errors: the same lines
  // with a valid distance cost nearly as much, in memory and in work.
  const std::string clean = repeatedLines("forward 1.5;\n", 1000000);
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
  // Half the lines, half the errors omitted: the same 10 000 kept, half the work.
  const Outcome half = runIsolated([&] {
    const Compilation c(SourceText("hostile.rcl", repeatedLines("forward \"a\";\n", 500000)));
    return std::to_string(c.semantics().omitted.errors);
  });
  EXPECT_EQ(half.output, "490000");
  expectLinearWork(half, o);
}

TEST(HostilePipeline, AHundredThousandNamesAndAsManyMisspellings) {
  // Every use is undeclared and one edit away from an assigned name. The did-you-mean search
  // copied and sorted every name per use (20 000 of each took 139 s), and comparing every name
  // per use would be 10^10 comparisons here: it stops suggesting after kMaxSpellingComparisons.
  // A name a suggestion pointed to counts as read, so the others get an unused-variable warning.
  const auto check = [](size_t names) {
    return runIsolated([names] {
      const Compilation c(SourceText("hostile.rcl", namesAndMisspellings(names)));
      return std::to_string(c.diagnostics().size()) + " kept, " +
             std::to_string(c.omitted().errors) + " errors and " +
             std::to_string(c.omitted().warnings) + " warnings omitted; " +
             c.diagnostics().front().message;
    });
  };
  const auto expected = [](size_t names) {
    const size_t suggested = kMaxSpellingComparisons / names;
    return "1000 kept, " + std::to_string(names - 1000) + " errors and " +
           std::to_string(names - suggested) +
           " warnings omitted; undeclared variable 'b_000000'; did you mean 'a_000000'?";
  };
  const Outcome o = check(100000);
  EXPECT_EQ(o.output, expected(100000));
  expectAlive(o, 320); // measured: 156 MiB
  // Half the names get twice the suggestions each (the comparisons are capped in all, not per
  // use): the work of the texts, not of the search, doubles.
  const Outcome half = check(50000);
  EXPECT_EQ(half.output, expected(50000));
  expectLinearWork(half, o);
}

TEST(HostilePipeline, InvalidUtf8AndNulBytes) {
  static constexpr char kText[] = "say \"\xff\xfe\";\nx\xc3 = 1;\n\xed\xa0\x80\nslam;\0\0;\n";
  const std::string text(kText, sizeof kText - 1);
  const Outcome o = pipelineWork(text);
  // Three invalid sequences (L007, one each), the name they broke (M101), the NUL run (L006).
  EXPECT_EQ(o.output, "codes: L007 M101 L007 L007 L006\nomitted errors: 0\ncfg nodes > 1: yes\n"
                      "codegen: the program has errors here; fix them before generating Python\n");
  expectAlive(o, 64);
}

TEST(HostilePipeline, OneFollowedByTenThousandDigits) {
  // The literal overflows to +inf (lexer/literals.h): no diagnostic, and the module spells it
  // 1e999, which CPython reads as inf too.
  const auto text = [](size_t digits) {
    const std::string number = "1" + std::string(digits, '0');
    return "wait " + number + ";\nx = " + number + ";\nsay x;\n";
  };
  const Outcome o = runIsolated([&] { return pipelineSummary(text(10000), true, true); });
  EXPECT_EQ(o.output, "codes: \nomitted errors: 0\ncfg nodes > 1: yes\ncodegen: ok\npython: "
                      "ok\nwait inf\nsay inf\n");
  expectAlive(o, 64);
  // Reading a number is linear in its digits (no big-number arithmetic per digit).
  expectLinearWork(pipelineWork(text(5000)), pipelineWork(text(10000)));
}

TEST(HostilePipeline, AStringThatDoublesSixtyTimes) {
  // Constant propagation keeps a string only up to kMaxConstantStringBytes; past it the value is
  // a string of unknown content, so 2^61 bytes are never built. `==` on it is no longer folded.
  const Outcome o = runIsolated([&] { return pipelineSummary(doublingString(60), true); });
  EXPECT_EQ(o.output, "codes: \nomitted errors: 0\ncfg nodes > 1: yes\ncodegen: ok\npython: ok\n");
  expectAlive(o, 64); // measured: 20 MiB; before the cap it never finished
  // Every doubling past the cap costs what a line costs: thirty more of them cost at most twice
  // what the first thirty did (each of which may build a string of up to the cap).
  const Outcome thirty = pipelineWork(doublingString(30));
  const Outcome sixty = pipelineWork(doublingString(60));
  expectLinearWork(thirty, sixty);
}

TEST(HostilePipeline, ThreeHundredThousandConcatenationsOfTwoKilobytes) {
  // Every concatenated constant stays in the analysis's ValueStore until it ends; its budget
  // (kMaxConstantStoreBytes, 16 MiB) keeps this at megabytes, not the 1.2 GB it would be.
  // The check alone (what the editor runs on each keystroke): tokens and tree are the floor.
  const auto check = [](size_t count) {
    return runIsolated([count] {
      const Compilation c(SourceText("hostile.rcl", concatenations(count)));
      return "codes: " + codesOf(c) + "\n";
    });
  };
  const Outcome o = check(300000);
  EXPECT_EQ(o.output, "codes: \n");
  expectAlive(o, 320); // measured: 189 MiB; with no budget it took 1327 MiB
  // Each line builds its 4000-byte constant (2.4 GB allocated in all, linear) and the store
  // keeps none of them past its budget: the peak above is what says so.
  expectLinearWork(check(150000), o);
}

TEST(HostileCli, HundredMegabyteFileThroughRclcCheck) {
  // examples/programs/fetch_bottle.rcl (an LLM-style program: comments, commands, one if)
  // repeated to 100 MB (20 MB under a sanitizer, whose point is memory errors, not this bound).
  // rclc check reads it, checks it and reports nothing. What the check costs in CPU is the
  // benchmark table's (tests/bench/hostile, and the front end's MB/s).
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
  // measured: 775 MiB (7.5 bytes of memory per byte of this source). Branchier code costs more:
  // an if and a while every 140 bytes took 33 bytes per byte.
  EXPECT_TRUE(o.exited && o.exitCode == 0) << o.status();
  EXPECT_LT(o.peakMiB(), 1200 * static_cast<double>(size) / (100 * kMiB) * sanitizerFactor())
      << "peak RSS";
  std::printf("  peak %.1f MiB, %.2f s CPU\n", o.peakMiB(), o.cpuSeconds);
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
  // measured: 776 MiB; before the analyser's cap 1266 MiB. Most of it is the analysis's state
  // per name (a million names), which the clean file below has too: the comparison with it, not
  // this bound, is what says the errors themselves cost little.
  EXPECT_LT(o.peakMiB(), 1536 * sanitizerFactor()) << "peak RSS";
  std::printf("  peak %.1f MiB, %.2f s CPU\n", o.peakMiB(), o.cpuSeconds);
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
