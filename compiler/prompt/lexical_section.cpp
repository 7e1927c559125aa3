// The role and the lexical rules. Keywords and symbols come from the token kinds the lexer uses
// and from the command table, so the list is the lexer's own.
#include "lexer/token.h"
#include "prompt/sections.h"

#include <cctype>

namespace rcl::prompt {

namespace {

/// The words and symbols the grammar quotes: 'if' is a keyword, '+' a symbol.
std::string quotedTokens(bool words) {
  std::string out;
  for (int k = 0; k < kTokenKindCount; ++k) {
    const std::string_view name = grammarName(static_cast<TokenKind>(k));
    if (name.size() < 3 || name.front() != '\'') {
      continue;
    }
    const bool word = std::isalpha(static_cast<unsigned char>(name[1])) != 0;
    if (word == words) {
      out += (out.empty() ? "" : " ") + std::string(name.substr(1, name.size() - 2));
    }
  }
  return out;
}

std::string names(const CommandTable& table, bool queries) {
  std::string out;
  for (const std::string& name : table.names(queries)) {
    out += (out.empty() ? "" : " ") + name;
  }
  return out;
}

} // namespace

std::string roleSection() {
  return "You write programs for a household mobile manipulator: a wheeled robot with a 2D "
         "LiDAR, an RGB-D camera and an arm with a gripper. The programs are in RCL, the Robot "
         "Control Language. RCL looks like Python, but it has only the commands, keywords and "
         "statements described below.\n"
         "\n"
         "Answer with exactly one RCL program, in a code block that starts with ```rcl and ends "
         "with ```. Write nothing after the block.\n"
         "\n";
}

std::string lexicalSection(const CommandTable& table) {
  std::string out = "## Words and symbols\n";
  out += "- Comments start with # and run to the end of the line.\n";
  out += "- Variable names use letters, digits and _, and do not start with a digit: cup, "
         "cup_2, target_pose.\n";
  out += "- Numbers are integers like 3 or decimals like 0.5. Write them without units (90, "
         "not 90deg) and without exponents (1000, not 1e3).\n";
  out += "- Strings are in double or single quotes: \"bottle\", 'kitchen table'. Inside a "
         "string you may write \\\" \\' \\\\ \\n \\t \\r.\n";
  out += "- Keywords are reserved; never use one as a variable name:\n";
  out += "  - control: " + quotedTokens(true) + "\n";
  if (const std::string commands = names(table, false); !commands.empty()) {
    out += "  - commands: " + commands + "\n";
  }
  if (const std::string queries = names(table, true); !queries.empty()) {
    out += "  - perception: " + queries + "\n";
  }
  out += "- Symbols: " + quotedTokens(false) + "\n";
  out += "- Every simple statement ends with ; (a command, an assignment, break, continue, "
         "pass).\n";
  out += "- A line that starts a block (if, elif, else, while, for) ends with :, and the lines "
         "of the block are indented below it by 4 spaces, as in Python. Do not mix tabs and "
         "spaces.\n";
  return out + "\n";
}

} // namespace rcl::prompt
