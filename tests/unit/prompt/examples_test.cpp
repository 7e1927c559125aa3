// Every example in the prompt is a complete RCL program that compiles with no diagnostic at all
// (lexical, syntactic, semantic, warnings), against the table the prompt was made from; every
// "wrong" snippet of the common-mistakes section is reported in the phase it claims.
#include "pipeline/compilation.h"
#include "prompt/examples.h"
#include "prompt/mistakes.h"
#include "prompt/prompt.h"
#include "prompt_helpers.h"

#include <gtest/gtest.h>

namespace rcl {
namespace {

using testing::diagnosticsOf;

/// Only bare commands: no role of the example programs can be filled, so every example takes
/// its plainest form.
const CommandTable& bareTable() {
  static const CommandTable table = CommandTable::fromYaml(R"(
commands:
  - name: beep
    shape: bare
    summary: Beep once.
    example: "beep;"
  - name: arm_home
    shape: bare
    requires: [beep]
    summary: Move the arm to its home pose.
)",
                                                           "bare.yaml");
  return table;
}

struct TableCase {
  const char* name;
  const CommandTable& (*table)();
};

const CommandTable& builtinTable() {
  return CommandTable::builtin();
}

class PromptExamples : public ::testing::TestWithParam<TableCase> {};

TEST_P(PromptExamples, EveryExampleCompilesClean) {
  const CommandTable& table = GetParam().table();
  PromptOptions options;
  options.commands = &table;
  const std::vector<std::string> examples = promptExamples(generationPrompt(options));
  // One per command and perception call, and one per statement form.
  EXPECT_GE(examples.size(), table.all().size() + 7);
  for (const std::string& program : examples) {
    EXPECT_EQ(diagnosticsOf(program, table), std::vector<std::string>{}) << program;
  }
}

TEST_P(PromptExamples, EveryRightSnippetCompilesCleanAndEveryWrongOneFails) {
  const CommandTable& table = GetParam().table();
  const prompt::ExampleCommands with(table);
  const auto mistakes = prompt::commonMistakes(with);
  EXPECT_GE(mistakes.size(), 6u);
  PromptOptions options;
  options.commands = &table;
  const std::string prompt = generationPrompt(options);
  for (const prompt::Mistake& m : mistakes) {
    SCOPED_TRACE(m.wrong);
    EXPECT_NE(prompt.find("Wrong: `" + m.wrong + "`"), std::string::npos);
    CompileOptions compile;
    compile.commands = &table;
    Compilation wrong(SourceText("wrong.rcl", m.wrong + "\n"), compile);
    bool reported = false;
    for (const Diagnostic& d : wrong.diagnostics()) {
      reported |= d.severity == Severity::Error && d.phase == m.phase;
      // A semantic mistake must really be semantic: it lexes and parses.
      if (m.phase == Phase::Semantic) {
        EXPECT_TRUE(d.phase == Phase::Semantic) << d.code << " " << d.message;
      }
    }
    EXPECT_TRUE(reported) << "no " << toString(m.phase) << " error for the wrong snippet";
    if (m.right) {
      EXPECT_NE(prompt.find("Right: `" + *m.right + "`"), std::string::npos);
      EXPECT_EQ(diagnosticsOf(*m.right + "\n", table), std::vector<std::string>{}) << *m.right;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Tables, PromptExamples,
                         ::testing::Values(TableCase{"builtin", builtinTable},
                                           TableCase{"profile", testing::testProfile},
                                           TableCase{"bare", bareTable}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(PromptExamples, CommandExamplesRunTheirPrerequisitesFirst) {
  const CommandTable& table = CommandTable::builtin();
  const prompt::ExampleCommands with(table);
  EXPECT_EQ(prompt::commandExample(with, *table.find("goto")), "slam;\ngoto 1.0, 4.0, 90;\n");
  EXPECT_EQ(prompt::commandExample(with, *table.find("place")),
            "grasp \"bottle\";\nplace \"table\";\n");
  // A perception example assigns a variable; the example then uses it.
  EXPECT_EQ(prompt::commandExample(with, *table.find("get_objects")),
            "objs = get_objects;\nsay objs;\n");
}

TEST(PromptExamples, CommandWithoutExampleGetsValuesInsideItsRanges) {
  const CommandTable table = CommandTable::fromYaml(R"(
commands:
  - name: tilt
    shape: one
    args: [{name: angle, type: number, min: 10, max: 20}]
  - name: lift
    shape: pose
    args:
      - {name: a, type: number, min: 0, minExclusive: true}
      - {name: b, type: number, max: -5}
      - {name: c, type: number}
queries:
  - name: weigh
    shape: call
    args: [{name: object, type: string}]
    result: string
)",
                                                    "no_examples.yaml");
  const prompt::ExampleCommands with(table);
  EXPECT_EQ(prompt::commandExample(with, *table.find("tilt")), "tilt 15;\n");
  EXPECT_EQ(prompt::commandExample(with, *table.find("lift")), "lift 1, -6, 1;\n");
  EXPECT_EQ(prompt::commandExample(with, *table.find("weigh")),
            "value = weigh(\"cup\");\nif value: pass;\n");
  for (const std::string& program : promptExamples(generationPrompt({&table, {}, {}}))) {
    EXPECT_EQ(diagnosticsOf(program, table), std::vector<std::string>{}) << program;
  }
}

TEST(PromptExamples, ABrokenTableExampleIsReplaced) {
  const CommandTable table = CommandTable::fromYaml(R"(
commands:
  - name: hop
    shape: one
    args: [{name: height, type: number, min: 0, max: 1}]
    example: "hop 0.5"
)",
                                                    "broken_example.yaml");
  EXPECT_EQ(prompt::commandExample(prompt::ExampleCommands(table), *table.find("hop")),
            "hop 0.5;\n");
}

TEST(PromptExamples, FencesAreFoundExactly) {
  const std::string text = "Intro with ```rcl inline.\n"
                           "```rcl\nslam;\n```\n"
                           "```python\nprint(1)\n```\n"
                           "```rcl\nx = 1;\nsay x;\n```\n"
                           "```rcl\nunclosed;\n";
  EXPECT_EQ(promptExamples(text), (std::vector<std::string>{"slam;\n", "x = 1;\nsay x;\n"}));
}

} // namespace
} // namespace rcl
