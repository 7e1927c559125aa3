// emitPythonSteps: a verified segment whose steps interleave statements with the values the
// verifier bound (a for variable's element, a variable carried over from an earlier segment).
#include "codegen/python_emitter.h"
#include "pipeline/compilation.h"

#include <gtest/gtest.h>

namespace rcl {
namespace {

TEST(SegmentSteps, BindingsBecomeAssignmentsBetweenStatements) {
  const Compilation c(SourceText("s.rcl", "forward d;\nsay \"ok\";\n"));
  const Node* forward = c.program()->child(0);
  const Node* say = c.program()->child(1);
  const std::vector<SegmentStep> steps = {
      {nullptr, "d", "1.0"}, {forward, {}, {}}, {nullptr, "d", "0.5"}, {forward, {}, {}},
      {say, {}, {}}};
  const CodegenResult r = emitPythonSteps(steps, c.source(), c.commands());
  ASSERT_TRUE(r.ok()) << r.error->message;
  EXPECT_EQ(r.python, "def run(robot):\n    v_d = 1.0\n    robot.forward(v_d)\n    v_d = 0.5\n"
                      "    robot.forward(v_d)\n    robot.say(\"ok\")\n");
}

TEST(SegmentSteps, ListsStringsAndNegativeNumbersAreLiterals) {
  const Compilation c(SourceText("s.rcl", "say x;\n"));
  const std::vector<SegmentStep> steps = {{nullptr, "x", "[\"a\\\"b\", (-1.5), True]"},
                                          {c.program()->child(0), {}, {}}};
  const CodegenResult r = emitPythonSteps(steps, c.source(), c.commands());
  ASSERT_TRUE(r.ok());
  EXPECT_NE(r.python.find("v_x = [\"a\\\"b\", (-1.5), True]"), std::string::npos) << r.python;
}

TEST(SegmentSteps, ABindingThatIsNotALiteralIsRefused) {
  const Compilation c(SourceText("s.rcl", "say x;\n"));
  for (const char* value : {"__import__(\"os\")", "x", "\"open", "1; import os", "None"}) {
    const std::vector<SegmentStep> steps = {{nullptr, "x", value}};
    EXPECT_FALSE(emitPythonSteps(steps, c.source(), c.commands()).ok()) << value;
  }
  const std::vector<SegmentStep> badName = {{nullptr, "x = 1\nimport os\ny", "1.0"}};
  EXPECT_FALSE(emitPythonSteps(badName, c.source(), c.commands()).ok());
}

} // namespace
} // namespace rcl
