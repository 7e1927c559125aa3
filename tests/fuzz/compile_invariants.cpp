#include "compile_invariants.h"

#include "cfg/cfg.h"
#include "codegen/python_emitter.h"
#include "diagnostics/render.h"
#include "pipeline/compilation.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace rcl::fuzz {
namespace {

[[noreturn]] void fail(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "invariant broken: %s %s\n", what, detail.c_str());
  std::abort();
}

void require(bool condition, const char* what, const std::string& detail = {}) {
  if (!condition) {
    fail(what, detail);
  }
}

std::string describe(const Diagnostic& d) {
  return d.code + " [" + std::to_string(d.range.begin) + ", " + std::to_string(d.range.end) +
         ") " + d.message;
}

void requireInside(TextRange range, uint32_t size, const char* what, const Diagnostic& d) {
  require(range.begin <= range.end && range.end <= size, what, describe(d));
}

void checkDiagnostics(const Compilation& c) {
  const uint32_t size = c.source().size();
  const std::vector<Diagnostic>& list = c.diagnostics();
  for (size_t i = 0; i < list.size(); ++i) {
    const Diagnostic& d = list[i];
    requireInside(d.range, size, "diagnostic range outside the document:", d);
    for (const FixIt& fix : d.fixes) {
      requireInside(fix.range, size, "fix-it range outside the document:", d);
    }
    for (const RelatedLocation& related : d.related) {
      requireInside(related.range, size, "related range outside the document:", d);
    }
    require(!d.code.empty() && !d.message.empty(), "diagnostic without code or message:",
            describe(d));
    if (i > 0) {
      require(!comesBefore(d, list[i - 1]), "diagnostics not sorted:",
              describe(list[i - 1]) + " then " + describe(d));
    }
  }
  require(list.size() <= CompileOptions{}.maxDiagnostics, "diagnostics not capped");
}

void checkCfg(const Compilation& c) {
  const ControlFlowGraph& cfg = c.cfg();
  const auto& nodes = cfg.nodes();
  require(nodes.size() >= 2, "CFG without entry and exit");
  const uint32_t size = c.source().size();
  for (const CfgNode& node : nodes) {
    require(node.id < nodes.size() && &cfg.node(node.id) == &node, "CFG node id mismatch");
    require(node.range.begin <= node.range.end && node.range.end <= size,
            "CFG node range outside the document");
    for (const CfgEdge& edge : node.successors) {
      require(edge.target < nodes.size(), "CFG edge to a missing node");
      const auto& preds = nodes[edge.target].predecessors;
      require(std::find(preds.begin(), preds.end(), node.id) != preds.end(),
              "CFG edge missing from its target's predecessors");
    }
    for (size_t i = 0; cfg.instructionAt(node.id, i) != nullptr; ++i) {
      const TextRange r = cfg.instructionAt(node.id, i)->range();
      require(r.begin <= r.end && r.end <= size, "CFG instruction range outside the document");
    }
    (void)cfg.dependsOn(node.id);
  }
  require(cfg.reachable().size() == nodes.size(), "reachable() has the wrong size");
  require(cfg.reachable()[cfg.entry()], "entry unreachable");
  const nlohmann::json json = nlohmann::json::parse(cfgToJson(cfg, c.source()), nullptr, false);
  require(!json.is_discarded(), "cfgToJson is not valid JSON");
  require(json.at("nodes").size() == nodes.size(), "cfgToJson lost nodes");
  (void)cfgToDot(cfg, c.source());
}

void checkRenderers(const Compilation& c) {
  const FileDiagnostics file{c.source(), c.diagnostics(), c.omitted()};
  const nlohmann::json json = nlohmann::json::parse(renderJson(file), nullptr, false);
  require(!json.is_discarded(), "renderJson is not valid JSON");
  const nlohmann::json sarif =
      nlohmann::json::parse(renderSarif({file}, SarifOptions{"0.0", "", ""}), nullptr, false);
  require(!sarif.is_discarded(), "renderSarif is not valid JSON");
  (void)renderHuman(file);
  (void)renderLlmFeedback(file);
}

} // namespace

namespace {

void checkPython(const Compilation& c) {
  const CodegenResult result = emitPython(c.program(), c.source(), c.commands());
  if (result.ok()) {
    require(result.python.rfind("def run(robot):\n", 0) == 0, "module does not start with run");
    for (const char ch : result.python) {
      const auto byte = static_cast<unsigned char>(ch);
      require(byte == '\n' || (byte >= 0x20 && byte < 0x7f), "module byte outside printable ASCII",
              std::to_string(byte));
    }
  } else {
    require(result.python.empty(), "a refused module has text");
    require(result.error->range.end <= c.source().size(), "codegen error outside the document");
  }
  if (!c.hasErrors() && !result.ok()) {
    // Nesting past what CPython compiles is a semantic error (M009, M010), so check and
    // compile agree: codegen never refuses a program that checks clean.
    fail("a program without errors was refused by codegen:", result.error->message);
  }
}

} // namespace

void checkCompilation(std::string_view text) {
  const Compilation c(SourceText("fuzz.rcl", std::string(text)));
  std::string all;
  for (const Diagnostic& d : c.diagnostics()) {
    all += "\n  " + describe(d);
  }
  // ARCHITECTURE.md: "Parsing never fails"; the parser's step guard (a recovery loop) is a bug.
  require(c.program() != nullptr, "no syntax tree; diagnostics:", all);
  for (const Diagnostic& d : c.diagnostics()) {
    require(d.message.find("internal error") == std::string::npos, "internal error:", all);
  }
  checkDiagnostics(c);
  checkCfg(c);
  checkRenderers(c);
  checkPython(c);
}

} // namespace rcl::fuzz
