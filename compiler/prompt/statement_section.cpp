// Values, operators and statement forms (spec sections 3 and 4), each with an example program.
#include "prompt/sections.h"
#include "prompt/text.h"

namespace rcl::prompt {

std::string valuesSection(const ExampleCommands& with, const StatementExamples& examples) {
  const std::string tuple =
      with.pose ? "(" + joinWords(exampleArguments(with.table, *with.pose), ", ") + ")"
                : "(1.0, 2.0, 3.0)";
  std::string out = "## Values and operators\n";
  out += "- Values are numbers (3, 0.5), strings (\"cup\"), True and False, lists ([\"cup\", "
         "\"plate\"]";
  if (with.listQuery != nullptr) {
    out += "; " + with.listQuery->name + " gives one";
  }
  out += "), tuples of numbers (" + tuple + ")";
  if (with.positionQuery != nullptr) {
    out += " and positions (x, y, z) from " + with.positionQuery->name;
  }
  out += ".\n";
  out += "- A variable needs no declaration: assigning to it creates it.\n";
  out += "- + adds numbers or joins strings. - * / % work on numbers; -x negates.\n";
  out += "- < <= > >= compare numbers; == and != compare any two values.\n";
  out += "- a in b and a not in b test whether the string a is in the list or string b.\n";
  out += "- and, or and not combine conditions.\n";
  out += "- items[0] is the first element of a list, string, tuple or position.\n";
  out += "- Parentheses group: (a + b) * 2.\n";
  out += "- One comparison per expression: write a < b and b < c, not a < b < c.\n";
  return out + exampleBlock(examples.operators) + "\n";
}

std::string statementSection(const ExampleCommands& with, const StatementExamples& examples) {
  std::string out = "## Statements\n";
  out += "Assignment: name = value;\n" + exampleBlock(examples.assignment);
  out += "\nif, elif, else: each line ends with :, and its block is indented below it. elif and "
         "else are optional; there may be several elif.\n" +
         exampleBlock(examples.ifElse);
  out += "\nwhile condition: runs its block again and again while the condition is true.\n" +
         exampleBlock(examples.whileLoop);
  out += "\nfor name in list: runs its block once for each element of the list.\n" +
         exampleBlock(examples.forLoop);
  out += "\nbreak leaves the loop, continue goes on with the next round of the loop, and pass "
         "does nothing (use it for a block with nothing to do).\n" +
         exampleBlock(examples.breakContinuePass);
  out += "\nSeveral simple statements may share one line, and a block of simple statements may "
         "follow the : on the same line.\n" +
         exampleBlock(examples.oneLine);
  out += "\nRules:\n";
  out += "- Assign a variable before using it, on every path through the program: a variable "
         "assigned only inside an if may be undefined after it.\n";
  out += "- break and continue only inside while or for.\n";
  out += "- Never divide by 0.\n";
  out += "- A block is never empty; write pass; if it has nothing to do.\n";
  out += "- RCL has no functions (no def, return or lambda), no import, no classes, no print(), "
         "len() or range(), no f-strings, no ++ or +=, no ** and no exponents like 1e3, no None, "
         "no dictionaries and no try.\n";
  if (examples.complete) {
    out += "\nA complete program:\n" + exampleBlock(*examples.complete);
  }
  return out + "\n";
}

} // namespace rcl::prompt
