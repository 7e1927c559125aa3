// The incremental analysis (analyse() given a PreviousAnalysis, through Compilation's incremental
// constructor) is exactly the analysis from scratch: after every one of thousands of random
// edits — characters, lines, statements, edits that change a variable's definition, its type or
// where it is assigned, prerequisites, unreachable code, broken and mended syntax — every
// diagnostic (code, severity, range, message, hint, fixes, related places) and every fact the
// language server reads (the variables with their definitions, uses and types, the type at each
// name) equal those of compiling the new text from scratch. Each edit's incremental compilation
// is the base of the next, as in the language server, so the checkpoints it keeps are held to
// the same standard edit after edit.
#include "diagnostics/render.h"
#include "pipeline/compilation.h"
#include "programs/program_generator.h"
#include "programs/random_edit.h"

#include <gtest/gtest.h>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace rcl::testing {
namespace {

std::string describeDiagnostics(const std::vector<Diagnostic>& diagnostics) {
  std::ostringstream out;
  for (const Diagnostic& d : diagnostics) {
    out << static_cast<int>(d.phase) << ' ' << static_cast<int>(d.severity) << ' ' << d.code << ' '
        << d.range.begin << '-' << d.range.end << ' ' << d.unnecessary << " [" << d.message << "] ["
        << d.hint << "]\n";
    for (const FixIt& f : d.fixes) {
      out << "  fix " << f.range.begin << '-' << f.range.end << " [" << f.title << "] ["
          << f.newText << "]\n";
    }
    for (const RelatedLocation& r : d.related) {
      out << "  related " << r.range.begin << '-' << r.range.end << " [" << r.message << "]\n";
    }
  }
  return out.str();
}

std::string describeModel(const Compilation& c) {
  const SemanticModel& model = c.semantics();
  std::ostringstream out;
  for (const VariableInfo& v : model.variables) {
    out << v.name << ' ' << v.type.describe() << ':';
    for (const TextRange& r : v.definitions) {
      out << ' ' << r.begin << '-' << r.end;
    }
    out << " /";
    for (const TextRange& r : v.uses) {
      out << ' ' << r.begin << '-' << r.end;
    }
    out << '\n';
  }
  // The type hover and inlay hints read at each name.
  walkTree(c.program(), 0, [&](const Node* n, int&) {
    if (n->kind == NodeKind::Name) {
      const Type* t = model.nameTypes.find(n);
      out << n->range.begin << (t != nullptr ? " " + t->describe() : std::string(" -")) << '\n';
    }
  });
  out << "omitted " << model.omitted.errors << ' ' << model.omitted.warnings << ' '
      << model.omitted.infos << '\n';
  return out.str();
}

void expectSame(const Compilation& incremental, const Compilation& full, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(describeDiagnostics(incremental.semantics().diagnostics),
            describeDiagnostics(full.semantics().diagnostics));
  ASSERT_EQ(describeModel(incremental), describeModel(full));
  ASSERT_EQ(renderJson(incremental.source(), incremental.diagnostics()),
            renderJson(full.source(), full.diagnostics()));
  ASSERT_EQ(incremental.omitted(), full.omitted());
}

/// Edits that change what the analysis knows: definitions, their types and places, the commands
/// that have run, reachability, names used before or never assigned.
const std::vector<std::string> kSemanticSnippets = {
    "count = \"many\";\n",
    "count = 7;\n",
    "x = 1;\n",
    "y = x + 1;\n",
    "say y;\n",
    "say undefined_name;\n",
    "say cuont;\n",
    "objs = 5;\n",
    "p = (1, 2);\n",
    "goto p;\n",
    "grasp \"cup\";\n",
    "place \"table\";\n",
    "slam;\n",
    "if count < 3:\n    slam;\n",
    "if count < 3:\n    x = 2;\nelse:\n    pass;\n",
    "while True:\n    pass;\n",
    "for o in objs:\n    grasp o;\n    break;\n",
    "forward -1;\n",
    "turnleft 400;\n",
    "forward 0;\n",
    "Goto = 1;\n",
    "_unused = 3;\n",
    "s = \"a\" + \"b\";\nsay s + 1;\n",
    "break;\n",
    "1 / 0;\n",
    "say 1 / 0;\n",
    "count",
    "x",
    "    ",
    "\n",
};

const char* const kHandWritten = R"(x = 0;
if x > 1:
    slam;
goto 1, 2, 0;
for o in get_objects:
    approach o;
    slam;
grasp "cup";
y = 1;
say y;
while x < 3:
    x = x + 1;
    if x == 2:
        break;
place "table";
z = "a";
say z + 1;
unused = 5;
while True:
    say x;
say "never";
)";

void typeEdits(const std::string& start, uint32_t seed, int edits, CompileOptions options = {},
               size_t* reused = nullptr) {
  Editor editor(seed, kSemanticSnippets);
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
                   "\n--- before ---\n" + text + "\n--- after ---\n" + next);
    if (::testing::Test::HasFatalFailure()) {
      return;
    }
    if (reused != nullptr) {
      *reused += incremental->semantics().reusedStatements;
    }
    text = std::move(next);
    previous = std::move(incremental);
  }
}

TEST(IncrementalAnalysis, RandomEditsOfGeneratedPrograms) {
  size_t reused = 0;
  for (uint32_t seed = 1; seed <= 4; ++seed) {
    typeEdits(generateProgram(60, seed), seed, 400, {}, &reused);
    if (HasFatalFailure()) {
      return;
    }
  }
  // The equality is not vacuous: many statements were taken over, not analysed.
  EXPECT_GT(reused, 1000U);
}

TEST(IncrementalAnalysis, RandomEditsOfAProgramWithMistakes) {
  size_t reused = 0;
  for (uint32_t seed = 200; seed < 206; ++seed) {
    typeEdits(kHandWritten, seed, 500, {}, &reused);
    if (HasFatalFailure()) {
      return;
    }
  }
  EXPECT_GT(reused, 2000U);
}

TEST(IncrementalAnalysis, RandomEditsWithoutWarnings) {
  CompileOptions options;
  options.warnings = false;
  typeEdits(kHandWritten, 7, 400, options);
}

TEST(IncrementalAnalysis, AKeystrokeAnalysesOnlyTheStatementItIsIn) {
  // The language server's keystroke: a space at the end of a line in the middle of the program.
  const std::string text = generateProgram(2000);
  const Compilation before(SourceText("t.rcl", text));
  const size_t middle = text.find('\n', text.size() / 2);
  std::string edited = text;
  edited.insert(middle, " ");
  const Compilation after(SourceText("t.rcl", edited), {}, &before);
  const Compilation full(SourceText("t.rcl", edited));
  expectSame(after, full, "a space in the middle");
  const size_t statements = after.program()->children.size();
  EXPECT_GE(statements, 20U);
  // The parser parses again the statement the edit is in and may parse its neighbour (see
  // IncrementalParse.AnEditReusesTheStatementsItDidNotTouch): those are analysed, the rest not.
  EXPECT_GE(after.semantics().reusedStatements + 2, statements);
  EXPECT_EQ(full.semantics().reusedStatements, 0U);
}

TEST(IncrementalAnalysis, ANewDefinitionChangesEarlierUses) {
  // "undeclared" (M001) becomes "used before it is assigned" (M002) when a later line assigns
  // the name: the names assigned anywhere are a whole-program fact.
  const std::string text = "say a;\nsay 1;\nsay 2;\n";
  const Compilation before(SourceText("t.rcl", text));
  const std::string edited = text + "a = 1;\n";
  const Compilation after(SourceText("t.rcl", edited), {}, &before);
  const Compilation full(SourceText("t.rcl", edited));
  expectSame(after, full, "a = 1 at the end");
  ASSERT_FALSE(after.semantics().diagnostics.empty());
  EXPECT_EQ(after.semantics().diagnostics.front().code, "M002");
}

TEST(IncrementalAnalysis, AChangedValueReachesTheStatementsAfterIt) {
  // The state after the edited statement differs (x is a string now): the statements after it
  // are analysed again, not taken over.
  const std::string text = "x = 1;\nforward x;\nforward x;\n";
  const Compilation before(SourceText("t.rcl", text));
  const std::string edited = "x = \"a\";\nforward x;\nforward x;\n";
  const Compilation after(SourceText("t.rcl", edited), {}, &before);
  const Compilation full(SourceText("t.rcl", edited));
  expectSame(after, full, "x becomes a string");
  EXPECT_EQ(after.semantics().diagnostics.size(), 2U);
  EXPECT_EQ(after.semantics().reusedStatements, 0U);
}

} // namespace
} // namespace rcl::testing
