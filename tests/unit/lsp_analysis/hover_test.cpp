#include "analysis/hover.h"
#include "annotated.h"
#include "prompt/command_description.h"
#include "prompt/prompt.h"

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
  EXPECT_THAT(info->text, HasSubstr("```rcl\ngoto x, y, yaw\n```"));
  EXPECT_THAT(info->text, HasSubstr("`-360 <= yaw <= 360`"));
  EXPECT_THAT(info->text, HasSubstr("in degrees"));
  EXPECT_THAT(info->text, HasSubstr("Needs `slam` earlier on every path to it."));
}

TEST(Hover, APerceptionCallShowsWhatItReturns) {
  const Annotated a("objs = get_obj^ects;\nsay objs;\n");
  const auto unit = compile(a.code);
  const auto info = hover(*unit, a.point());
  ASSERT_TRUE(info);
  EXPECT_THAT(info->text, HasSubstr("Gives a list."));
}

TEST(Hover, AVariableShowsItsInferredTypeAndDefinition) {
  const Annotated a("slam;\np = get_position(\"cup\");\ngoto [[^p]];\n");
  const auto unit = compile(a.code);
  const auto info = hover(*unit, a.point());
  ASSERT_TRUE(info);
  EXPECT_EQ(info->range, a.range());
  EXPECT_THAT(info->text, HasSubstr("p: position"));
  EXPECT_THAT(info->text, HasSubstr("Assigned on line 2"));
}

TEST(Hover, TheCursorJustAfterAWordStillHoversIt) {
  const Annotated a("d = 2;\nforward d^;\n");
  const auto unit = compile(a.code);
  const auto info = hover(*unit, a.point());
  ASSERT_TRUE(info);
  EXPECT_THAT(info->text, HasSubstr("d: number"));
}

TEST(Hover, PlainTextHasNoMarkdownForAnyCommandOrKeyword) {
  std::string code = "slam;\n";
  for (const CommandInfo& command : CommandTable::builtin().all()) {
    code += command.isQuery ? "v = " + command.name + ";\n" : command.name + " 1;\n";
  }
  code += "if True and not False or 1 in [1]:\n    pass;\nelif 2:\n    pass;\nelse:\n    pass;\n"
          "while 1:\n    break;\nfor i in [1]:\n    continue;\nx = 1;\nsay x;\n";
  const auto unit = compile(code);
  size_t hovered = 0;
  for (const Token& token : unit->parse().tokens) {
    if (token.synthetic() || token.range.empty()) {
      continue;
    }
    const auto plain = hover(*unit, token.range.begin, DocFormat::PlainText);
    const auto markdown = hover(*unit, token.range.begin, DocFormat::Markdown);
    ASSERT_EQ(plain.has_value(), markdown.has_value());
    if (!plain) {
      continue;
    }
    ++hovered;
    const std::string word(unit->source().slice(token.range));
    EXPECT_EQ(plain->text.find('`'), std::string::npos) << word << ":\n" << plain->text;
    EXPECT_THAT(markdown->text, HasSubstr("```rcl\n")) << word;
  }
  // Every command, query and keyword above, and the variable twice.
  EXPECT_GE(hovered, CommandTable::builtin().all().size() + 15);
}

TEST(Hover, ThePromptAndTheHoverDescribeACommandInTheSameSentences) {
  const std::string prompt = generationPrompt();
  const prompt::ExampleCommands with(CommandTable::builtin());
  for (const CommandInfo& command : CommandTable::builtin().all()) {
    const prompt::CommandDescription d = prompt::describeCommand(with, command);
    const std::string hovered =
        commandDocumentation(CommandTable::builtin(), command, DocFormat::PlainText);
    std::vector<std::string> sentences = {prompt::plainText(d.summary)};
    for (const prompt::Sentence& argument : d.arguments) {
      sentences.push_back(prompt::plainText(argument));
    }
    if (!d.prerequisites.empty()) {
      sentences.push_back(prompt::plainText(d.prerequisites));
    }
    for (const std::string& sentence : sentences) {
      EXPECT_THAT(prompt, HasSubstr(sentence)) << command.name;
      EXPECT_THAT(hovered, HasSubstr(sentence)) << command.name;
    }
  }
}

TEST(Hover, ControlKeywordsExplainThemselves) {
  const Annotated a("^if 1:\n    ^pass;\n^elif 2:\n    pass;\n^else:\n    pass;\n"
                    "^while 1:\n    ^break;\n^for i ^in [1]:\n    ^continue;\n"
                    "b = \"a\" ^in \"ab\" ^and ^not \"c\" ^not in \"d\" ^or ^True;\nsay b;\n");
  const auto unit = compile(a.code);
  const std::vector<std::string> expected = {
      "Runs the block of the first condition that is true",
      "Does nothing",
      "only when every condition before it in the chain was false",
      "when no condition of the chain was true",
      "again and again while the condition is true",
      "Leaves the innermost",
      "once for each element",
      "Separates a for loop's variable",
      "starts its next pass",
      "is an element of the list",
      "True when both are true",
      "True when the value is false",
      "the opposite of in",
      "True when either is true",
      "The boolean value true."};
  ASSERT_EQ(a.points.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    const auto info = hover(*unit, a.point(i), DocFormat::PlainText);
    ASSERT_TRUE(info) << i;
    EXPECT_THAT(info->text, HasSubstr(expected[i])) << i;
    EXPECT_EQ(info->range.begin, a.point(i)) << i;
  }
}

TEST(Hover, AMisspeltCommandIsTheCommandItIsTakenFor) {
  const Annotated a("[[gr^aps]] \"x\";\n");
  const auto unit = compile(a.code);
  const auto info = hover(*unit, a.point(), DocFormat::PlainText);
  ASSERT_TRUE(info);
  EXPECT_EQ(info->range, a.range());
  EXPECT_THAT(info->text, HasSubstr("Unknown command graps: read as grasp"));
  EXPECT_THAT(info->text, HasSubstr("grasp object"));
  EXPECT_THAT(info->text, ::testing::Not(HasSubstr("Variable")));
}

TEST(Hover, NothingOnANumber) {
  const Annotated a("forward 1^2;\n");
  const auto unit = compile(a.code);
  EXPECT_FALSE(hover(*unit, a.point()));
}

} // namespace
} // namespace rcl::lsp
