// Finding the program in an LLM's reply: ```rcl fences first, then any fence, then bare text.
#include "repair/chat_client.h"
#include "repair/program_extraction.h"

#include <gtest/gtest.h>

namespace rcl::verifier {
namespace {

TEST(ProgramExtraction, TakesTheLastRclFence) {
  const auto p = extractProgram(
      "Wrong:\n```rcl\nforward 9;\n```\nRight:\n```rcl\nslam;\nforward 1;\n```\nDone.");
  EXPECT_EQ(p.from, ExtractedProgram::From::RclFence);
  EXPECT_EQ(p.text, "slam;\nforward 1;\n");
}

TEST(ProgramExtraction, PrefersAnRclFenceOverALaterOtherFence) {
  const auto p = extractProgram("```rcl\nslam;\n```\nOutput:\n```\nok\n```\n");
  EXPECT_EQ(p.text, "slam;\n");
}

TEST(ProgramExtraction, ToleratesOtherFencesAndAnUnclosedOne) {
  EXPECT_EQ(extractProgram("```python\nslam;\n```").from, ExtractedProgram::From::OtherFence);
  EXPECT_EQ(extractProgram("```python\nslam;\n```").text, "slam;\n");
  EXPECT_EQ(extractProgram("Here:\n  ```RCL\nslam;\nsay \"hi\";").text, "slam;\nsay \"hi\";\n");
}

TEST(ProgramExtraction, KeepsIndentationAndCrlfInsideTheBlock) {
  EXPECT_EQ(extractProgram("```rcl\r\nif x:\r\n    slam;\r\n```\r\n").text, "if x:\n    slam;\n");
}

TEST(ProgramExtraction, FallsBackToTheBareReply) {
  const auto p = extractProgram("\n  slam;\nforward 1;\n\n");
  EXPECT_EQ(p.from, ExtractedProgram::From::BareText);
  EXPECT_EQ(p.text, "slam;\nforward 1;\n");
  EXPECT_EQ(extractProgram("   ").text, "");
}

TEST(ChatClient, AddsTheChatCompletionsPathToABaseUrl) {
  EXPECT_EQ(chatCompletionsUrl("http://h:1/v1"), "http://h:1/v1/chat/completions");
  EXPECT_EQ(chatCompletionsUrl("http://h:1/v1/"), "http://h:1/v1/chat/completions");
  EXPECT_EQ(chatCompletionsUrl("http://h:1/v1/chat/completions"), "http://h:1/v1/chat/completions");
}

} // namespace
} // namespace rcl::verifier
