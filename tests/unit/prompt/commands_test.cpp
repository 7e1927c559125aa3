// Every command and perception call of the table is in the prompt, with its arity, arguments,
// ranges, prerequisites, summary and example; the keyword and symbol lists are the lexer's.
#include "prompt/prompt.h"
#include "prompt/text.h"
#include "prompt_helpers.h"

#include <fstream>
#include <gtest/gtest.h>
#include <regex>
#include <set>
#include <sstream>

namespace rcl {
namespace {

using testing::containsWord;
using testing::entryOf;

std::string arityText(const CommandInfo& c) {
  switch (c.args.size()) {
  case 0:
    return "(no arguments)";
  case 1:
    return c.shape == CommandShape::Call ? "(1 argument, in parentheses)" : "(1 argument)";
  default:
    return "(" + std::to_string(c.args.size()) + " arguments)";
  }
}

std::string typeWords(ValueType type) {
  return type == ValueType::Any ? "any value" : "a " + std::string(toString(type));
}

void expectEveryCommandDocumented(const CommandTable& table) {
  PromptOptions options;
  options.commands = &table;
  const std::string prompt = generationPrompt(options);
  for (const CommandInfo& c : table.all()) {
    SCOPED_TRACE(c.name);
    const std::string entry = entryOf(prompt, c);
    ASSERT_FALSE(entry.empty()) << "no entry for " << c.signature();
    EXPECT_NE(entry.find("### " + c.signature() + " " + arityText(c)), std::string::npos) << entry;
    if (!c.summary.empty()) {
      EXPECT_NE(entry.find(c.summary), std::string::npos) << entry;
    }
    if (!c.example.empty()) {
      EXPECT_NE(entry.find("```rcl\n"), std::string::npos) << entry;
      EXPECT_NE(entry.find("\n" + c.example + "\n"), std::string::npos) << entry;
    }
    for (const CommandArg& arg : c.args) {
      const std::string line = "- " + arg.name + ": ";
      const size_t at = entry.find(line);
      ASSERT_NE(at, std::string::npos) << entry;
      const std::string argLine = entry.substr(at, entry.find('\n', at) - at);
      EXPECT_NE(argLine.find(typeWords(arg.type)), std::string::npos) << argLine;
      if (arg.range.bounded()) {
        EXPECT_NE(argLine.find(arg.range.describe(arg.name)), std::string::npos) << argLine;
      }
      if (!arg.unit.empty()) {
        EXPECT_NE(argLine.find(" in " + prompt::unitWord(arg.unit)), std::string::npos) << argLine;
      }
    }
    for (const std::string& p : c.prerequisites) {
      EXPECT_NE(entry.find("Needs "), std::string::npos) << entry;
      EXPECT_TRUE(containsWord(entry.substr(entry.find("Needs ")), p)) << entry;
    }
    if (c.isQuery) {
      EXPECT_NE(entry.find(": gives "), std::string::npos) << entry;
    }
  }
}

TEST(PromptCommands, BuiltinTableIsDocumentedInFull) {
  expectEveryCommandDocumented(CommandTable::builtin());
}

TEST(PromptCommands, ProfileTableIsDocumentedInFull) {
  expectEveryCommandDocumented(testing::testProfile());
}

TEST(PromptCommands, EntriesFollowTableOrder) {
  const std::string prompt = generationPrompt();
  size_t last = 0;
  for (const CommandInfo& c : CommandTable::builtin().all()) {
    const size_t at = prompt.find("### " + c.signature() + " (");
    ASSERT_NE(at, std::string::npos) << c.name;
    EXPECT_GT(at, last) << c.name << " is out of table order";
    last = at;
  }
}

TEST(PromptCommands, RangesOfTheBuiltinTableAreSpelledOut) {
  // The describe() strings the spec's section 5 gives, so a change in NumberRange::describe or
  // in how the prompt uses it shows here.
  const std::string prompt = generationPrompt();
  for (const char* range : {"-360 <= yaw <= 360", "distance > 0", "0 < angle <= 360",
                            "0 <= width <= 0.8", "seconds >= 0"}) {
    EXPECT_NE(prompt.find(range), std::string::npos) << range;
  }
}

TEST(PromptCommands, PoseCommandsOfferATupleOrAPosition) {
  const std::string entry = entryOf(generationPrompt(), *CommandTable::builtin().find("goto"));
  EXPECT_NE(entry.find("a tuple like (1.0, 4.0, 90) or a position from get_position"),
            std::string::npos)
      << entry;
}

std::string lineStartingWith(const std::string& text, const std::string& start) {
  const size_t at = text.find("\n" + start);
  if (at == std::string::npos) {
    return "";
  }
  const size_t end = text.find('\n', at + 1);
  return text.substr(at + 1 + start.size(), end - at - 1 - start.size());
}

std::set<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::set<std::string> out;
  for (std::string w; in >> w;) {
    out.insert(w);
  }
  return out;
}

TEST(PromptLexicalRules, KeywordListsAreTheTableNames) {
  for (const CommandTable* table : {&CommandTable::builtin(), &testing::testProfile()}) {
    PromptOptions options;
    options.commands = table;
    const std::string prompt = generationPrompt(options);
    const auto commands = table->names(false);
    const auto queries = table->names(true);
    EXPECT_EQ(words(lineStartingWith(prompt, "  - commands: ")),
              std::set<std::string>(commands.begin(), commands.end()));
    EXPECT_EQ(words(lineStartingWith(prompt, "  - perception: ")),
              std::set<std::string>(queries.begin(), queries.end()));
  }
}

TEST(PromptLexicalRules, KeywordsAndSymbolsAreThoseOfTheGrammar) {
  std::ifstream in(RCL_GRAMMAR_FILE);
  ASSERT_TRUE(in) << RCL_GRAMMAR_FILE;
  std::ostringstream grammar;
  grammar << in.rdbuf();
  std::set<std::string> keywords;
  std::set<std::string> symbols;
  // Quoted tokens of the rules, not of the comments that explain the notation.
  const std::string text = std::regex_replace(grammar.str(), std::regex("//[^\n]*"), "");
  const std::regex quoted("'([^' ]+)'");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), quoted);
       it != std::sregex_iterator(); ++it) {
    const std::string token = (*it)[1];
    (std::isalpha(static_cast<unsigned char>(token[0])) ? keywords : symbols).insert(token);
  }
  ASSERT_TRUE(keywords.count("while")) << "the grammar file did not read as expected";
  const std::string prompt = generationPrompt();
  EXPECT_EQ(words(lineStartingWith(prompt, "  - control: ")), keywords);
  EXPECT_EQ(words(lineStartingWith(prompt, "- Symbols: ")), symbols);
}

TEST(PromptRole, AsksForOneFencedRclProgram) {
  const std::string prompt = generationPrompt();
  EXPECT_EQ(prompt.find("You write programs for"), 0u);
  EXPECT_NE(prompt.find("exactly one RCL program, in a code block that starts with ```rcl"),
            std::string::npos);
}

} // namespace
} // namespace rcl
