// The CFG's shape for each statement form, and the walk API the verifier uses.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "pipeline/compilation.h"

namespace rcl {
namespace {

struct Graph {
  Compilation c;
  explicit Graph(std::string text) : c(SourceText("t.rcl", std::move(text))) {}
  const ControlFlowGraph& g() const { return c.cfg(); }
  /// "kind:line" per node reachable along `label` edges from `from`.
  std::string describe(uint32_t id) const {
    const CfgNode& n = g().node(id);
    std::string out(toString(n.kind));
    if (!n.range.empty()) {
      out += ":" + std::to_string(c.source().lineColumn(n.range.begin).line);
    }
    return out;
  }
  uint32_t next(uint32_t id, EdgeLabel label) const { return g().successor(id, label); }
};

TEST(Cfg, StraightLineIsOneBlock) {
  Graph k("slam;\nforward 1;\nx = 2;\n");
  const uint32_t first = k.next(k.g().entry(), EdgeLabel::Next);
  EXPECT_EQ(k.describe(first), "block:1");
  EXPECT_EQ(k.g().node(first).instructions.size(), 3U);
  ASSERT_NE(k.g().instructionAt(first, 2), nullptr);
  EXPECT_EQ(k.g().instructionAt(first, 3), nullptr);
  EXPECT_EQ(k.next(first, EdgeLabel::Next), k.g().exit());
}

TEST(Cfg, IfElifElse) {
  Graph k("a = query_user;\nif a == \"x\":\n    say 1;\nelif a == \"y\":\n    say 2;\nelse:\n    say 3;\nsay 4;\n");
  const uint32_t start = k.next(k.g().entry(), EdgeLabel::Next);
  const uint32_t branch1 = k.next(start, EdgeLabel::Next);
  EXPECT_EQ(k.describe(branch1), "branch:2");
  EXPECT_EQ(k.g().dependsOn(branch1), std::vector<std::string_view>{"a"});
  EXPECT_EQ(k.describe(k.next(branch1, EdgeLabel::True)), "block:3");
  const uint32_t branch2 = k.next(branch1, EdgeLabel::False);
  EXPECT_EQ(k.describe(branch2), "branch:4");
  EXPECT_EQ(k.describe(k.next(branch2, EdgeLabel::True)), "block:5");
  const uint32_t elseBlock = k.next(branch2, EdgeLabel::False);
  EXPECT_EQ(k.describe(elseBlock), "block:7");
  // All three arms meet in the block that holds line 8.
  const uint32_t join = k.next(elseBlock, EdgeLabel::Next);
  EXPECT_EQ(k.next(k.next(branch1, EdgeLabel::True), EdgeLabel::Next), join);
  EXPECT_EQ(k.describe(join), "block:8");
}

TEST(Cfg, WhileHasABackEdge) {
  Graph k("n = 0;\nwhile n < 3:\n    n = n + 1;\nsay n;\n");
  const uint32_t head = k.next(k.next(k.g().entry(), EdgeLabel::Next), EdgeLabel::Next);
  EXPECT_EQ(k.describe(head), "branch:2");
  const uint32_t body = k.next(head, EdgeLabel::True);
  ASSERT_EQ(k.g().node(body).successors.size(), 1U);
  EXPECT_EQ(k.g().node(body).successors[0].label, EdgeLabel::Back);
  EXPECT_EQ(k.g().node(body).successors[0].target, head);
  EXPECT_EQ(k.describe(k.next(head, EdgeLabel::False)), "block:4");
}

TEST(Cfg, ForEvaluatesItsListOnceAndDependsOnIt) {
  Graph k("objs = get_objects;\nfor o in objs:\n    say o;\n");
  const uint32_t start = k.next(k.g().entry(), EdgeLabel::Next);
  ASSERT_EQ(k.g().node(start).instructions.size(), 2U);
  EXPECT_EQ(k.g().node(start).instructions[1].kind, Instruction::ForInit);
  const uint32_t head = k.next(start, EdgeLabel::Next);
  EXPECT_EQ(k.g().node(head).kind, CfgNodeKind::ForHead);
  EXPECT_EQ(k.g().dependsOn(head), std::vector<std::string_view>{"objs"});
}

TEST(Cfg, BreakContinueAndUnreachableCode) {
  Graph k("for i in [1, 2]:\n    if i > 1:\n        break;\n    continue;\n    say 9;\nsay 0;\n");
  const std::vector<bool> reachable = k.g().reachable();
  bool sawUnreachableSay = false;
  for (const CfgNode& n : k.g().nodes()) {
    if (!n.instructions.empty() && k.c.source().lineColumn(n.range.begin).line == 5) {
      EXPECT_FALSE(reachable[n.id]);
      sawUnreachableSay = true;
    }
  }
  EXPECT_TRUE(sawUnreachableSay);
  EXPECT_TRUE(reachable[k.g().exit()]);
}

TEST(Cfg, WhileTrueWithoutBreakNeverReachesTheExit) {
  Graph k("while True:\n    say 1;\n");
  EXPECT_FALSE(k.g().reachable()[k.g().exit()]);
}

TEST(Cfg, JsonAndDotDescribeEveryNode) {
  Graph k("slam;\nif True:\n    say 1;\n");
  const auto json = nlohmann::json::parse(cfgToJson(k.g(), k.c.source()));
  EXPECT_EQ(json["nodes"].size(), k.g().nodes().size());
  EXPECT_EQ(json["entry"], 0);
  const std::string dot = cfgToDot(k.g(), k.c.source());
  EXPECT_NE(dot.find("digraph cfg"), std::string::npos);
  EXPECT_NE(dot.find("label=\"true\""), std::string::npos);
}

TEST(Cfg, DeepNestingBuildsWithoutRecursion) {
  std::string text = "x = True;\n";
  for (int depth = 0; depth < 5000; ++depth) {
    text += std::string(static_cast<size_t>(depth), ' ') + "if x:\n";
  }
  text += std::string(5000, ' ') + "say 1;\n";
  Graph k(text);
  EXPECT_GT(k.g().nodes().size(), 5000U);
}

} // namespace
} // namespace rcl
