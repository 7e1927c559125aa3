#include "analysis/symbols.h"

#include "analysis/syntax_lookup.h"
#include "format/spacing.h"

#include <algorithm>
#include <string_view>
#include <unordered_map>

namespace rcl::lsp {

namespace {

constexpr int kSymbolKindNamespace = 3;
constexpr int kSymbolKindVariable = 13;

/// "number", "list of strings": the type without its article.
std::string typeName(const Type& type) {
  std::string text = type.describe();
  for (std::string_view article : {"a ", "an "}) {
    if (text.starts_with(article)) {
      return text.substr(article.size());
    }
  }
  return text;
}

class SymbolBuilder {
public:
  explicit SymbolBuilder(const Compilation& compilation)
      : source_(compilation.source()), tokens_(compilation.parse().tokens) {
    const MisspeltCommands misspelt(compilation);
    for (const VariableInfo& variable : compilation.semantics().variables) {
      const std::vector<TextRange> definitions = misspelt.without(variable.definitions);
      if (definitions.empty()) {
        continue;
      }
      const auto first =
          std::ranges::min_element(definitions, {}, [](const TextRange& r) { return r.begin; });
      firstDefinitions_[first->begin] = &variable;
    }
  }

  std::vector<DocumentSymbol> build(const Node* program) {
    std::vector<DocumentSymbol> symbols;
    if (program) {
      statements(program, symbols, 0);
    }
    return symbols;
  }

private:
  /// The symbols of the statements of `block` (a Program or Block node).
  void statements(const Node* block, std::vector<DocumentSymbol>& into, size_t depth) {
    if (depth >= kMaxSymbolDepth) {
      variablesOnly(block, into);
      return;
    }
    for (const Node* statement : block->children) {
      if (!statement) {
        continue;
      }
      switch (statement->kind) {
      case NodeKind::Assign:
        variable(statement->child(0), statement->range, into);
        break;
      case NodeKind::If:
        ifArms(statement, into, depth);
        break;
      case NodeKind::While:
        loop(statement, DocumentSymbol::Kind::While, into, depth);
        break;
      case NodeKind::For:
        loop(statement, DocumentSymbol::Kind::For, into, depth);
        break;
      case NodeKind::Block: // an unexpected indent: its statements still count
        statements(statement, into, depth + 1);
        break;
      default:
        break;
      }
    }
  }

  /// Past kMaxSymbolDepth: the first definitions only, walked with an explicit stack.
  void variablesOnly(const Node* block, std::vector<DocumentSymbol>& into) {
    walkTree(block, [&](const Node* node) {
      if (!node->isStatement()) {
        return Walk::Over;
      }
      if (node->kind == NodeKind::Assign) {
        variable(node->child(0), node->range, into);
      } else if (node->kind == NodeKind::For) {
        if (const Node* name = node->child(0)) {
          variable(name, name->range, into);
        }
      }
      return Walk::Into;
    });
  }

  void variable(const Node* name, TextRange statement, std::vector<DocumentSymbol>& into) {
    if (!name || name->kind != NodeKind::Name) {
      return;
    }
    const auto found = firstDefinitions_.find(name->range.begin);
    if (found == firstDefinitions_.end()) {
      return;
    }
    DocumentSymbol symbol;
    symbol.name = std::string(name->text);
    symbol.kind = DocumentSymbol::Kind::Variable;
    symbol.range = statement;
    symbol.selectionRange = name->range;
    symbol.detail = typeName(found->second->type);
    into.push_back(std::move(symbol));
  }

  void ifArms(const Node* node, std::vector<DocumentSymbol>& into, size_t depth) {
    const size_t arms = node->children.size() / 2;
    for (size_t arm = 0; arm < arms; ++arm) {
      const Node* condition = node->child(2 * arm);
      const Node* body = node->child(2 * arm + 1);
      if (!condition || !body) {
        continue;
      }
      const TokenKind keyword = arm == 0 ? TokenKind::If : TokenKind::Elif;
      const TextRange at = arm == 0 ? keywordAt(node->range.begin, keyword)
                                    : keywordBefore(condition->range.begin, keyword);
      block(arm == 0 ? DocumentSymbol::Kind::If : DocumentSymbol::Kind::Elif,
            std::string(arm == 0 ? "if " : "elif ") + header(condition->range), at, nullptr, body,
            into, depth);
    }
    if (node->hasElse() && !node->children.empty()) {
      const Node* body = node->children.back();
      block(DocumentSymbol::Kind::Else, "else", keywordBefore(body->range.begin, TokenKind::Else),
            nullptr, body, into, depth);
    }
  }

  void loop(const Node* node, DocumentSymbol::Kind kind, std::vector<DocumentSymbol>& into,
            size_t depth) {
    const Node* body = node->children.empty() ? nullptr : node->children.back();
    if (!body) {
      return;
    }
    std::string name;
    const Node* variableName = nullptr;
    if (kind == DocumentSymbol::Kind::While) {
      name = "while " + (node->child(0) ? header(node->child(0)->range) : std::string());
    } else {
      variableName = node->child(0);
      const Node* iterable = node->child(1);
      name = "for " + (variableName ? header(variableName->range) : std::string()) + " in " +
             (iterable ? header(iterable->range) : std::string());
    }
    block(kind, name,
          keywordAt(node->range.begin,
                    kind == DocumentSymbol::Kind::While ? TokenKind::While : TokenKind::For),
          variableName, body, into, depth);
  }

  void block(DocumentSymbol::Kind kind, std::string name, TextRange keyword,
             const Node* forVariable, const Node* body, std::vector<DocumentSymbol>& into,
             size_t depth) {
    DocumentSymbol symbol;
    symbol.kind = kind;
    symbol.name = shorten(std::move(name));
    symbol.selectionRange = keyword;
    symbol.range = {keyword.begin, std::max(keyword.end, lastTokenEnd(body->range))};
    if (forVariable) {
      variable(forVariable, forVariable->range, symbol.children);
    }
    statements(body, symbol.children, depth + 1);
    into.push_back(std::move(symbol));
  }

  /// A header part as the formatter would write it, on one line (`x>0` is `x > 0`).
  std::string header(TextRange range) const {
    std::string text;
    TokenKind previous = TokenKind::Semicolon;
    bool previousUnary = false;
    for (size_t i = tokenAt(range.begin); i < tokens_.size() && tokens_[i].range.end <= range.end;
         ++i) {
      const Token& t = tokens_[i];
      if (isLayout(t.kind) || t.synthetic()) {
        continue;
      }
      if (!text.empty() && spaceBetween(previous, previousUnary, t.kind)) {
        text += ' ';
      }
      text += source_.slice(t.range);
      previousUnary =
          (t.kind == TokenKind::Minus || t.kind == TokenKind::Plus) && !endsOperand(previous);
      previous = t.kind;
    }
    return text;
  }

  static std::string shorten(std::string name) {
    if (name.size() <= kMaxHeaderName) {
      return name;
    }
    size_t cut = kMaxHeaderName;
    while (cut > 0 && (static_cast<unsigned char>(name[cut]) & 0xC0) == 0x80) {
      --cut; // never split a UTF-8 sequence (strings in a condition may hold any text)
    }
    name.resize(cut);
    return name + "...";
  }

  /// Index of the first token starting at or after `offset`.
  size_t tokenAt(uint32_t offset) const {
    return static_cast<size_t>(
        std::ranges::lower_bound(tokens_, offset, {},
                                 [](const Token& t) { return t.range.begin; }) -
        tokens_.begin());
  }

  TextRange keywordAt(uint32_t offset, TokenKind kind) const {
    // DEDENTs before a statement are empty and start where it does.
    for (size_t i = tokenAt(offset); i < tokens_.size() && tokens_[i].range.begin == offset; ++i) {
      if (tokens_[i].kind == kind) {
        return tokens_[i].range;
      }
    }
    return {offset, offset};
  }

  /// The `kind` keyword among the few tokens before `offset` (`elif` before its condition,
  /// `else` before its block's ':' and line end); an empty range at `offset` if there is none.
  TextRange keywordBefore(uint32_t offset, TokenKind kind) const {
    size_t i = tokenAt(offset);
    for (int steps = 0; i > 0 && steps < 4; ++steps) {
      --i;
      if (tokens_[i].kind == kind) {
        return tokens_[i].range;
      }
    }
    return {offset, offset};
  }

  /// The end of the last token written in `range` (a block's range runs to the next
  /// statement's dedent).
  uint32_t lastTokenEnd(TextRange range) const {
    size_t i = tokenAt(range.end);
    while (i > 0) {
      --i;
      const Token& t = tokens_[i];
      if (t.range.begin < range.begin) {
        break;
      }
      if (!isLayout(t.kind) && !t.synthetic()) {
        return t.range.end;
      }
    }
    return range.begin;
  }

  const SourceText& source_;
  const std::vector<Token>& tokens_;
  std::unordered_map<uint32_t, const VariableInfo*> firstDefinitions_;
};

} // namespace

int lspSymbolKind(DocumentSymbol::Kind kind) {
  return kind == DocumentSymbol::Kind::Variable ? kSymbolKindVariable : kSymbolKindNamespace;
}

std::vector<DocumentSymbol> documentSymbols(const Compilation& compilation) {
  return SymbolBuilder(compilation).build(compilation.program());
}

} // namespace rcl::lsp
