// The incremental parse (parse with a PreviousParse, Compilation's incremental constructor) is
// exactly the full parse: after every one of thousands of random edits to generated and
// hand-written programs — characters, lines, brackets, indentation, quotes, statements — the
// tokens, the tree, every diagnostic of the compilation and the statements recorded for the
// next reuse equal those of compiling the new text from scratch. Each edit's incremental
// compilation is the base of the next, as in the language server.
#include "diagnostics/render.h"
#include "pipeline/compilation.h"
#include "programs/program_generator.h"
#include "programs/random_edit.h"

#include <gtest/gtest.h>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace rcl::testing {
namespace {

/// Every field of every node, in walk order: dumpTree leaves out flags and numbers. number and
/// text share their bytes (ast.h), so each is read only on the kinds that hold it.
std::string describeTree(const Node* root) {
  std::ostringstream out;
  walkTree(root, 0, [&](const Node* n, int& depth) {
    const bool holdsNumber = n->kind == NodeKind::Number || n->kind == NodeKind::Bool;
    const bool holdsText = n->kind == NodeKind::Name || n->kind == NodeKind::String;
    out << depth << ' ' << toString(n->kind) << ' ' << toString(n->op) << ' '
        << static_cast<int>(n->flags) << ' ' << n->command << ' ' << n->range.begin << '-'
        << n->range.end << ' ' << (holdsNumber ? n->number : 0) << " ["
        << (holdsText ? n->text : std::string_view()) << "] " << n->children.size();
    for (const Node* child : n->children) {
      out << (child == nullptr ? " null" : "");
    }
    out << '\n';
    ++depth;
  });
  return out.str();
}

std::string describeTokens(const std::vector<Token>& tokens) {
  std::ostringstream out;
  for (const Token& t : tokens) {
    out << static_cast<int>(t.kind) << ' ' << static_cast<int>(t.flags) << ' ' << t.command << ' '
        << t.range.begin << '-' << t.range.end << '\n';
  }
  return out.str();
}

std::string describeReusable(const ParseResult& p) {
  std::ostringstream out;
  for (const ReusableStatement& r : p.reusable) {
    out << r.tokenBegin << '-' << r.tokenEnd << ' ' << r.statementStart << ' ' << r.lastHeader
        << ' ' << (r.valuesEnd - r.valuesBegin) << '\n';
  }
  return out.str();
}

std::string describeVariables(const SemanticModel& model) {
  std::ostringstream out;
  for (const VariableInfo& v : model.variables) {
    out << v.name << ':';
    for (const TextRange& r : v.definitions) {
      out << ' ' << r.begin << '-' << r.end;
    }
    out << " /";
    for (const TextRange& r : v.uses) {
      out << ' ' << r.begin << '-' << r.end;
    }
    out << '\n';
  }
  return out.str();
}

/// The incremental and the full compilation of one text agree in everything they say.
void expectSame(const Compilation& incremental, const Compilation& full, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(describeTokens(incremental.parse().tokens), describeTokens(full.parse().tokens));
  ASSERT_EQ(describeTree(incremental.program()), describeTree(full.program()));
  ASSERT_EQ(renderJson(incremental.source(), incremental.parse().diagnostics),
            renderJson(full.source(), full.parse().diagnostics));
  ASSERT_EQ(incremental.parse().omittedErrors, full.parse().omittedErrors);
  ASSERT_EQ(renderJson(incremental.source(), incremental.diagnostics()),
            renderJson(full.source(), full.diagnostics()));
  ASSERT_EQ(incremental.omitted(), full.omitted());
  ASSERT_EQ(describeVariables(incremental.semantics()), describeVariables(full.semantics()));
  // The statements recorded for the next edit: the same as a fresh parse records, so the
  // equality holds edit after edit and not only for the first.
  ASSERT_EQ(describeReusable(incremental.parse()), describeReusable(full.parse()));
}

const char* const kHandWritten = R"(SLAM;
objs = get_objects;
if "cup" in objs:
    p = get_position("cup");
    goto p[0], p[1], 0;
    grasp "cup";
elif len(objs) > 2:
    say "many";
else:
    say "none";
graps "cup";
x = 1; y = x + 2; say y;
for o in objs:
    if o == "plate":
        break;
    say o;
while x < 10:
    x = x + 1;
say "done";
lst = [1,
       2,
       3];
z = (x +
     y);
if __name__ == "__main__":
    main();
s = "a\"b";
count = 0;
)";

void typeEdits(const std::string& start, uint32_t seed, int edits, CompileOptions options = {}) {
  Editor editor(seed);
  std::string text = start;
  auto previous = std::make_unique<Compilation>(SourceText("t.rcl", text), options);
  for (int i = 0; i < edits; ++i) {
    std::string description;
    std::string next = editor.edit(text, description);
    if (next.size() > 3 * start.size() + 200) {
      next = start; // keep the program from growing without bound
      description = "back to the start";
    }
    auto incremental =
        std::make_unique<Compilation>(SourceText("t.rcl", next), options, previous.get());
    const Compilation full(SourceText("t.rcl", next), options);
    expectSame(*incremental, full,
               "seed " + std::to_string(seed) + ", edit " + std::to_string(i) + ": " + description +
                   "\n--- text ---\n" + next);
    if (::testing::Test::HasFatalFailure()) {
      return;
    }
    text = std::move(next);
    previous = std::move(incremental);
  }
}

TEST(IncrementalParse, RandomEditsOfGeneratedPrograms) {
  for (uint32_t seed = 1; seed <= 4; ++seed) {
    typeEdits(generateProgram(80, seed), seed, 400);
    if (HasFatalFailure()) {
      return;
    }
  }
}

TEST(IncrementalParse, RandomEditsOfAProgramWithMistakes) {
  for (uint32_t seed = 100; seed < 104; ++seed) {
    typeEdits(kHandWritten, seed, 500);
    if (HasFatalFailure()) {
      return;
    }
  }
}

TEST(IncrementalParse, RandomEditsWithoutWarnings) {
  CompileOptions options;
  options.warnings = false;
  typeEdits(kHandWritten, 7, 300, options);
}

TEST(IncrementalParse, AnEditReusesTheStatementsItDidNotTouch) {
  // Reuse is the point: typing on one line of a 2000-line program re-parses only the top-level
  // statement around it (the generated programs nest deep, so there are a few dozen).
  const std::string text = generateProgram(2000);
  const Compilation before(SourceText("t.rcl", text));
  const size_t middle = text.find('\n', text.size() / 2);
  std::string edited = text;
  edited.insert(middle, " ");
  const Compilation after(SourceText("t.rcl", edited), {}, &before);
  const Compilation full(SourceText("t.rcl", edited));
  expectSame(after, full, "a space in the middle");
  EXPECT_GE(before.parse().reusable.size(), 20U);
  EXPECT_GE(after.parse().reusedStatements + 2, before.parse().reusable.size());
  EXPECT_EQ(full.parse().reusedStatements, 0U);
}

TEST(IncrementalParse, AnotherCommandTableIsNoBase) {
  const std::string text = "say 1;\nsay 2;\nsay 3;\n";
  const Compilation before(SourceText("t.rcl", text));
  CommandTable other = CommandTable::builtin();
  CompileOptions options;
  options.commands = &other;
  const Compilation after(SourceText("t.rcl", text + "say 4;\n"), options, &before);
  EXPECT_EQ(after.parse().reusedStatements, 0U);
  EXPECT_TRUE(after.diagnostics().empty());
}

} // namespace
} // namespace rcl::testing
