#pragma once
// The commands the prompt's example programs are written with, and the programs themselves.
//
// The statement examples need "a command that says something", "a command that picks an object
// up" and so on. They are chosen from the command table by shape, argument type and
// prerequisites, never by name, so a robot profile gets examples in its own commands; where a
// profile has no such command, the example uses a plainer statement instead. Every program is
// complete: the prerequisites of the commands it uses run first, and every variable it assigns
// is used, so it compiles with no diagnostic.

#include "grammar/command_table.h"

#include <optional>
#include <string>
#include <vector>

namespace rcl::prompt {

struct ExampleCommands {
  explicit ExampleCommands(const CommandTable& table);

  const CommandTable& table;
  const CommandInfo* speak = nullptr;         // one argument of any type (say)
  const CommandInfo* pick = nullptr;          // one string, no prerequisite (grasp)
  const CommandInfo* putDown = nullptr;       // one string, needs `pick` first (place)
  const CommandInfo* reach = nullptr;         // one string, needs only bare commands (approach)
  const CommandInfo* move = nullptr;          // one number, no prerequisite (forward)
  const CommandInfo* pose = nullptr;          // three numbers (goto)
  const CommandInfo* listQuery = nullptr;     // bare perception giving a list (get_objects)
  const CommandInfo* positionQuery = nullptr; // perception call giving a position (get_position)
  const CommandInfo* textQuery = nullptr;     // bare perception giving a string (query_user)
};

/// The arguments `command`'s own example passes to it, as source text ("1.0", "4.0", "90"), or
/// when the example does not call it, values chosen inside its ranges. One text per argument.
std::vector<std::string> exampleArguments(const CommandTable& table, const CommandInfo& command);

/// The command as a statement: "slam;", "forward 0.5;", "goto 1.0, 4.0, 90;".
std::string callStatement(const CommandInfo& command, const std::vector<std::string>& args);
/// The command with its example arguments.
std::string callStatement(const CommandTable& table, const CommandInfo& command);
/// A perception call as an expression: "get_objects", "get_position(\"cup\")".
std::string queryExpression(const CommandInfo& query, const std::vector<std::string>& args);

/// The statements a program must start with so that `commands` can run: their prerequisites,
/// transitively, in an order that satisfies them. Prerequisites that are among `commands` are
/// left out: the program runs those itself, in an order that satisfies one another.
std::vector<std::string> prerequisiteLines(const CommandTable& table,
                                           const std::vector<const CommandInfo*>& commands);

/// The example shown for one command or perception call: its table example, preceded by what
/// it needs and followed by a statement that uses the variable it assigns.
std::string commandExample(const ExampleCommands& with, const CommandInfo& command);

/// One example program per statement form, in the order the prompt shows them.
struct StatementExamples {
  std::string assignment;
  std::string ifElse;
  std::string whileLoop;
  std::string forLoop;
  std::string breakContinuePass;
  std::string oneLine;
  std::string operators;
  std::optional<std::string> complete; // a whole task; needs reach, pick, putDown and listQuery
};

StatementExamples statementExamples(const ExampleCommands& with);

} // namespace rcl::prompt
