#include "analysis/completion.h"
#include "annotated.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rcl::lsp {
namespace {

using testing::Annotated;
using testing::compile;

const CompletionCandidate* find(const CompletionResult& result, std::string_view label) {
  for (const CompletionCandidate& c : result.candidates) {
    if (c.label == label) {
      return &c;
    }
  }
  return nullptr;
}

TEST(Completion, AtAStatementStartOffersCommandsAsSnippetsAndStatementKeywords) {
  const Annotated a("slam;\ngo^\n");
  const auto unit = compile(a.code);
  const CompletionResult result = complete(*unit, a.point(), {});
  const CompletionCandidate* go = find(result, "goto");
  ASSERT_TRUE(go);
  EXPECT_EQ(go->kind, CompletionKind::Command);
  EXPECT_EQ(go->snippet, "goto ${1:x}, ${2:y}, ${3:yaw};$0");
  EXPECT_EQ(find(result, "grasp")->snippet, "grasp \"${1:object}\";$0");
  EXPECT_EQ(find(result, "slam")->plainText, "slam;");
  EXPECT_TRUE(find(result, "while"));
  EXPECT_FALSE(find(result, "get_objects")); // a query is not a statement
  EXPECT_EQ(result.replace, (TextRange{a.point() - 2, a.point()}));
}

TEST(Completion, InAnExpressionOffersVariablesAndQueriesButNotCommands) {
  const Annotated a("speed = 2;\nobjs = get_objects;\nforward ^\nsay objs;\n");
  const auto unit = compile(a.code);
  const CompletionResult result = complete(*unit, a.point(), {});
  ASSERT_TRUE(find(result, "speed"));
  EXPECT_EQ(find(result, "speed")->detail, "a number");
  EXPECT_TRUE(find(result, "objs"));
  EXPECT_EQ(find(result, "get_position")->snippet, "get_position(\"${1:object}\")");
  EXPECT_TRUE(find(result, "True"));
  EXPECT_FALSE(find(result, "goto"));
  EXPECT_FALSE(find(result, "while"));
}

TEST(Completion, ObjectNamesInsideTheStringOfAnObjectCommand) {
  const std::vector<std::string> objects = {"bottle", "table"};
  for (const char* code : {"grasp \"b^\";\n", "slam;\napproach \"^", "p = get_position(\"^\");\n",
                           "place(\"t^\");\n"}) {
    const Annotated a(code);
    const auto unit = compile(a.code);
    const CompletionResult result = complete(*unit, a.point(), objects);
    ASSERT_EQ(result.candidates.size(), 2u) << code;
    EXPECT_EQ(result.candidates[0].label, "bottle");
    EXPECT_EQ(result.candidates[0].kind, CompletionKind::Object);
    const uint32_t quote = static_cast<uint32_t>(a.code.find('"'));
    EXPECT_EQ(result.replace, (TextRange{quote + 1, a.point()})) << code;
  }
}

TEST(Completion, NoObjectNamesInOtherStringsNorInComments) {
  const std::vector<std::string> objects = {"bottle"};
  for (const char* code : {"say \"b^\";\n", "# grasp \"^\n", "forward 1; # go^\n"}) {
    const Annotated a(code);
    const auto unit = compile(a.code);
    EXPECT_TRUE(complete(*unit, a.point(), objects).candidates.empty()) << code;
  }
}

} // namespace
} // namespace rcl::lsp
