// The prompt is generated from the command table: a robot profile's extra commands appear, its
// missing ones do not, and its ranges are the ones shown.
#include "prompt/prompt.h"
#include "prompt_helpers.h"

#include <gtest/gtest.h>

namespace rcl {
namespace {

using testing::containsWord;
using testing::entryOf;
using testing::testProfile;

std::string profilePrompt() {
  PromptOptions options;
  options.commands = &testProfile();
  return generationPrompt(options);
}

TEST(PromptProfile, ExtraCommandsAppear) {
  const std::string prompt = profilePrompt();
  const CommandTable& table = testProfile();
  for (const char* name : {"dock", "read_label"}) {
    ASSERT_EQ(CommandTable::builtin().find(name), nullptr) << "the test needs a new command";
    EXPECT_FALSE(entryOf(prompt, *table.find(name)).empty()) << name;
  }
  EXPECT_NE(prompt.find("### dock (no arguments)\nDrive onto the charging dock.\nNeeds slam "
                        "earlier on every path to it.\n```rcl\nslam;\ndock;\n```\n"),
            std::string::npos)
      << entryOf(prompt, *table.find("dock"));
  EXPECT_NE(prompt.find("### read_label(object) (1 argument, in parentheses): gives a string\n"),
            std::string::npos);
  EXPECT_NE(prompt.find("text = read_label(\"box\");\nsay text;\n"), std::string::npos);
  EXPECT_NE(prompt.find("`dock`, not `go_charge`"), std::string::npos);
}

TEST(PromptProfile, RemovedCommandsAreNowhere) {
  const std::string prompt = profilePrompt();
  int removed = 0;
  for (const CommandInfo& c : CommandTable::builtin().all()) {
    if (testProfile().find(c.name) != nullptr) {
      continue;
    }
    ++removed;
    EXPECT_FALSE(containsWord(prompt, c.name)) << c.name << " is not in the profile";
    // Aliases are often plain words ("right", "gripper"): only the code must not name them.
    for (const std::string& alias : c.aliases) {
      EXPECT_EQ(prompt.find("`" + alias + "`"), std::string::npos)
          << alias << " (of " << c.name << ")";
    }
  }
  EXPECT_GE(removed, 5) << "the profile should leave out several built-in commands";
  // And the built-in prompt does have them, so the check above can fail.
  EXPECT_TRUE(containsWord(generationPrompt(), "set_grip"));
  EXPECT_TRUE(containsWord(generationPrompt(), "query_user"));
}

TEST(PromptProfile, RangesAreTheProfilesOwn) {
  const std::string prompt = profilePrompt();
  EXPECT_NE(prompt.find("-180 <= yaw <= 180"), std::string::npos);
  EXPECT_NE(prompt.find("0 < angle <= 90"), std::string::npos);
  EXPECT_EQ(prompt.find("-360 <= yaw <= 360"), std::string::npos);
  EXPECT_EQ(prompt.find("0 < angle <= 360"), std::string::npos);
}

TEST(PromptProfile, ExamplesUseTheProfilesCommands) {
  const std::string prompt = profilePrompt();
  // No driving command without a prerequisite: the while example turns instead.
  EXPECT_NE(prompt.find("while steps < 3:\n    turnleft 30;\n"), std::string::npos);
  // The range mistake is shown on the profile's narrower range.
  EXPECT_NE(prompt.find("`turnleft` needs 0 < angle <= 90"), std::string::npos);
}

} // namespace
} // namespace rcl
