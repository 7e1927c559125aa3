// The parser on correct programs: the tree it builds, for every construct of the grammar.
#include <gtest/gtest.h>

#include "parse_helpers.h"

namespace rcl::testing {
namespace {

TEST(Parser, EveryConstructParsesClean) {
  Parsed p(R"(# every statement form of RCL
slam;
slam();
goto 1.0, 4.0, 90;
goto (1, 2, 3);
home = (0.5, 0.5, 0);
goto home;
approach "table";
forward 0.5; backward 0.25;
turnleft 90; turnright 45;
objs = get_objects;
objs2 = get_objects();
answer = query_user;
p = get_position("bottle");
set_end p[0], p[1] + 0.1, 0.3;
set_grip 0.05;
if "bottle" in objs and not ("cup" in objs):
    grasp "bottle";
    place "table";
elif answer == "stop" or answer != 'go':
    say "stopping";
else:
    pass;
while x < 10:
    x = x + 1;
    if x % 2 == 0: continue;
    if x > 8: break;
for item in ["a", "b", 'c']:
    say "item " + item;
for n in []: say n;
if 3 not in [1, 2]: say -x * (2 + +3) / 4 - 5 % 2;
flag = True; other = False;
wait 1;
empty = [];
nested = [[1, 2], [3]][0][1];
)");
  EXPECT_EQ(p.codes(), Codes{});
  const Node* root = p.result.tree.root();
  ASSERT_NE(root, nullptr);
  EXPECT_EQ(root->kind, NodeKind::Program);
  EXPECT_EQ(root->children.size(), 27U) << p.dump();
}

TEST(Parser, TreeShapeOfAnIf) {
  Parsed p("if a:\n    say 1;\nelif b:\n    say 2;\nelse:\n    say 3;\n");
  EXPECT_EQ(p.dump(), R"(Program @1:1
  If +else @1:1
    Name a @1:4
    Block @1:6
      Command #11 @2:5
        Number 1 @2:9
    Name b @3:6
    Block @3:8
      Command #11 @4:5
        Number 2 @4:9
    Block @5:6
      Command #11 @6:5
        Number 3 @6:9
)");
}

TEST(Parser, OperatorsBindAsInPython) {
  Parsed p("x = -a + b * c % d - e / f;\ny = not a == b or c and d;\nz = a not in b;\n");
  EXPECT_EQ(p.dump(), R"(Program @1:1
  Assign @1:1
    Name x @1:1
    Binary - @1:5
      Binary + @1:5
        Unary - @1:5
          Name a @1:6
        Binary % @1:10
          Binary * @1:10
            Name b @1:10
            Name c @1:14
          Name d @1:18
      Binary / @1:22
        Name e @1:22
        Name f @1:26
  Assign @2:1
    Name y @2:1
    Binary or @2:5
      Unary not @2:5
        Binary == @2:9
          Name a @2:9
          Name b @2:14
      Binary and @2:19
        Name c @2:19
        Name d @2:25
  Assign @3:1
    Name z @3:1
    Binary not in @3:5
      Name a @3:5
      Name b @3:14
)");
}

TEST(Parser, TuplesListsAndIndexing) {
  Parsed p("t = (1, 2, 3);\nu = (1);\nforward(3);\nl = [t, \"s\"][0][1];\n");
  EXPECT_EQ(p.dump(), R"(Program @1:1
  Assign @1:1
    Name t @1:1
    Tuple @1:5
      Number 1 @1:6
      Number 2 @1:9
      Number 3 @1:12
  Assign @2:1
    Name u @2:1
    Number 1 @2:6
  Command #3 @3:1
    Number 3 @3:9
  Assign @4:1
    Name l @4:1
    Index @4:5
      Index @4:5
        List @4:5
          Name t @4:6
          String "s" @4:9
        Number 0 @4:14
      Number 1 @4:17
)");
}

TEST(Parser, SameLineBlocksAndSeveralStatementsPerLine) {
  Parsed p("if x: say 1; say 2;\nwhile y: y = y - 1;\na = 1; b = 2; c = 3;\n");
  EXPECT_EQ(p.codes(), Codes{});
  ASSERT_EQ(p.result.tree.root()->children.size(), 5U);
  EXPECT_EQ(p.result.tree.root()->children[0]->children[1]->children.size(), 2U);
}

TEST(Parser, NodeRangesCoverTheirText) {
  Parsed p("goto 1.5, 2, 90;\nsay \"a\\\"b\";\n");
  const Node* go = p.result.tree.root()->children[0];
  EXPECT_EQ(p.source.slice(go->range), "goto 1.5, 2, 90");
  const Node* say = p.result.tree.root()->children[1];
  EXPECT_EQ(say->children[0]->text, "a\"b");
  EXPECT_EQ(p.source.slice(say->children[0]->range), "\"a\\\"b\"");
}

TEST(Parser, CommandsComeFromTheTable) {
  const CommandTable profile = CommandTable::fromYaml(
      "commands:\n  - {name: dock, shape: bare}\n  - name: lift\n    shape: one\n"
      "    args: [{name: h, type: number}]\n",
      "profile.yaml");
  SourceText source("t.rcl", "dock;\nlift 0.5;\n");
  ParseResult r = parse(source, profile);
  EXPECT_TRUE(r.diagnostics.empty());
  ASSERT_EQ(r.tree.root()->children.size(), 2U);
  EXPECT_EQ(profile.at(r.tree.root()->children[1]->command).name, "lift");
  // With this profile `slam` is an ordinary name, and so a statement that is not a command.
  SourceText other("t.rcl", "slam;\n");
  EXPECT_FALSE(parse(other, profile).diagnostics.empty());
}

} // namespace
} // namespace rcl::testing
