#include "sema/analyzer.h"

#include "diagnostics/codes.h"
#include "sema/analysis.h"
#include "sema/nesting.h"

#include <algorithm>
#include <cctype>

namespace rcl {

namespace sema {

Diagnostic Analyzer::diagnostic(std::string_view code, TextRange range, std::string message,
                                std::string hint, Severity severity) const {
  return makeDiagnostic(Phase::Semantic, severity, code, range, std::move(message),
                        std::move(hint));
}

void Analyzer::keep(Diagnostic d) {
  if (reporting_) {
    recordDiagnostic(d);
    kept_.add(std::move(d));
  }
}

void Analyzer::report(std::string_view code, TextRange range, std::string message, std::string hint,
                      Severity severity) {
  if (reporting_) {
    keep(diagnostic(code, range, std::move(message), std::move(hint), severity));
  }
}

const std::vector<std::string>& Analyzer::assignedNames() {
  // Copying and sorting the set per undeclared use made a million of them quadratic.
  if (!assignedNamesBuilt_) {
    assignedNamesBuilt_ = true;
    assignedNames_.assign(assignedAnywhere_.begin(), assignedAnywhere_.end());
    std::sort(assignedNames_.begin(), assignedNames_.end());
  }
  return assignedNames_;
}

void Analyzer::readNamesOnErrorLines(const ParseResult& parsed) {
  const std::vector<Token>& tokens = parsed.tokens;
  const auto tokenAt = [&](uint32_t offset) {
    return std::lower_bound(tokens.begin(), tokens.end(), offset,
                            [](const Token& t, uint32_t o) { return t.range.begin < o; });
  };
  uint32_t done = 0; // lines already scanned end before this offset
  for (const Diagnostic& d : parsed.diagnostics) {
    if (d.severity != Severity::Error) {
      continue;
    }
    const uint32_t from = std::max(done, source_.lineStart(source_.lineOf(d.range.begin)));
    const uint32_t to = source_.lineEnd(source_.lineOf(d.range.end));
    for (auto t = tokenAt(from); t != tokens.end() && t->range.begin < to; ++t) {
      if (t->kind == TokenKind::Identifier) {
        // `y = {1};` defines y: only a name not followed by '=' is a read.
        const auto next = std::next(t);
        if (next == tokens.end() || next->kind != TokenKind::Assign) {
          readAnywhere_.insert(source_.slice(t->range));
        }
      } else if (t->kind == TokenKind::String && t != tokens.begin() &&
                 std::prev(t)->kind == TokenKind::Identifier &&
                 std::prev(t)->range.end == t->range.begin) {
        // f"x is {x}": Python's braces name variables.
        const std::string_view text = source_.slice(t->range);
        for (size_t open = text.find('{'); open != std::string_view::npos;
             open = text.find('{', open + 1)) {
          size_t end = open + 1;
          while (end < text.size() &&
                 (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_')) {
            ++end;
          }
          if (end > open + 1) {
            readAnywhere_.insert(text.substr(open + 1, end - open - 1));
          }
        }
      }
    }
    done = std::max(done, to);
  }
}

SemanticModel Analyzer::run(const Node* program, const ParseResult* parsed,
                            const PreviousAnalysis* previous) {
  if (!program) {
    return std::move(model_);
  }
  if (parsed != nullptr) {
    readNamesOnErrorLines(*parsed);
  }
  // Names assigned anywhere (a use of anything else is "undeclared") and names read anywhere,
  // even in statements with errors or that never run (so no "unused" warning echoes an error).
  // The state is the parent: an assignment's or a for's target is its first child.
  walkTree(program, static_cast<const Node*>(nullptr), [&](const Node* n, const Node*& parent) {
    const bool isTarget = parent != nullptr &&
                          (parent->kind == NodeKind::Assign || parent->kind == NodeKind::For) &&
                          parent->child(0) == n;
    if (isTarget) {
      if (n->kind == NodeKind::Name) {
        assignedAnywhere_.insert(n->text);
      }
      return Walk::Over; // a definition, not a read
    }
    if (n->kind == NodeKind::Name) {
      readAnywhere_.insert(n->text);
    }
    parent = n;
    return Walk::Into;
  });
  checkNesting(program, kept_);
  topLevel(program, parsed, previous);
  if (warnings_) {
    for (size_t v = 0; v < model_.variables.size(); ++v) {
      const VariableInfo& info = model_.variables[v];
      if (!readAnywhere_.count(info.name) && cleanlyDefined_[v] && !info.name.starts_with("_")) {
        Diagnostic d = diagnostic(codes::UnusedVariable, info.definitions.front(),
                                  "'" + std::string(info.name) + "' is assigned but never used",
                                  "remove the assignment, or use the variable", Severity::Warning);
        d.unnecessary = true;
        keep(std::move(d));
      }
      if (cleanlyDefined_[v]) {
        std::string lower(info.name);
        std::transform(lower.begin(), lower.end(), lower.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        const CommandInfo* like = commands_.find(lower);
        if (!like) {
          for (const CommandInfo& c : commands_.all()) {
            if (std::find(c.aliases.begin(), c.aliases.end(), lower) != c.aliases.end()) {
              like = &c;
            }
          }
        }
        // objects = get_objects; position = get_position("cup"): a variable named after what
        // a perception call gives, holding it, is the natural name, not a command mistaken.
        if (like && like->isQuery && info.type.kind == like->result) {
          like = nullptr;
        }
        if (like) {
          Diagnostic d = diagnostic(
              codes::LooksLikeCommand, info.definitions.front(),
              "the variable '" + std::string(info.name) + "' looks like the command '" +
                  like->name + "', but assigning it does not run the command",
              "to run the command write '" + like->example + "'; otherwise rename the variable",
              Severity::Warning);
          keep(std::move(d));
        }
      }
    }
  }
  model_.nameTypes.seal();
  settleNames();
  model_.diagnostics = kept_.take();
  model_.omitted = kept_.omitted();
  return std::move(model_);
}

const Value* Analyzer::finalValue(std::string_view name) const {
  const auto it = ids_.find(name);
  return it != ids_.end() && vars_[it->second].must ? &vars_[it->second].value : nullptr;
}

} // namespace sema

const Type* NameTypes::find(const Node* name) const {
  if (name == nullptr) {
    return nullptr;
  }
  const uint32_t offset = name->range.begin;
  // The last entry at this offset, as a map's last write would be (there is only one).
  const auto it = std::upper_bound(entries_.begin(), entries_.end(), offset,
                                   [](uint32_t o, const Entry& e) { return o < e.offset; });
  return it != entries_.begin() && std::prev(it)->offset == offset ? &std::prev(it)->type : nullptr;
}

void NameTypes::seal() {
  // The analysis visits names almost in source order (an if's conditions come before its arms,
  // a for's target after its list), so the sort usually finds little to do. Each name node is
  // recorded once: only the reporting pass records, and it visits each node once.
  const auto byOffset = [](const Entry& a, const Entry& b) { return a.offset < b.offset; };
  if (!std::is_sorted(entries_.begin(), entries_.end(), byOffset)) {
    std::stable_sort(entries_.begin(), entries_.end(), byOffset);
  }
  entries_.shrink_to_fit();
}

SemanticModel analyse(const SourceText& source, const Node* program, const CommandTable& commands,
                      bool warnings) {
  return sema::Analyzer(source, commands, warnings).run(program);
}

SemanticModel analyse(const SourceText& source, const ParseResult& parsed,
                      const CommandTable& commands, bool warnings) {
  return sema::Analyzer(source, commands, warnings).run(parsed.tree.root(), &parsed);
}

SemanticModel analyse(const SourceText& source, const ParseResult& parsed,
                      const CommandTable& commands, bool warnings,
                      const PreviousAnalysis* previous) {
  if (previous != nullptr) {
    sema::Analyzer incremental(source, commands, warnings);
    SemanticModel model = incremental.run(parsed.tree.root(), &parsed, previous);
    if (!incremental.abandoned()) {
      return model;
    }
  }
  return sema::Analyzer(source, commands, warnings).run(parsed.tree.root(), &parsed);
}

} // namespace rcl
