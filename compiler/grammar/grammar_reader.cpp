// Reads the ANTLR-like grammar notation described at the top of grammar/rcl.grammar.
#include <cctype>
#include <map>

#include "grammar/grammar.h"

namespace rcl::grammar {

namespace {

struct Lexeme {
  enum Kind { Name, Quoted, Colon, Bar, Semi, Arrow, End } kind;
  std::string text;
  int line;
};

std::vector<Lexeme> tokenize(std::string_view text, std::string_view fileName) {
  std::vector<Lexeme> out;
  int line = 1;
  size_t i = 0;
  auto error = [&](const std::string& what) {
    throw GrammarError(std::string(fileName) + ":" + std::to_string(line) + ": " + what);
  };
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (text.substr(i, 2) == "//") {
      while (i < text.size() && text[i] != '\n') {
        ++i;
      }
    } else if (text.substr(i, 2) == "/*") {
      const size_t end = text.find("*/", i + 2);
      if (end == std::string_view::npos) {
        error("unterminated comment");
      }
      for (size_t k = i; k < end; ++k) {
        line += text[k] == '\n';
      }
      i = end + 2;
    } else if (c == '\'') {
      const size_t end = text.find('\'', i + 1);
      if (end == std::string_view::npos || end == i + 1) {
        error("unterminated or empty quoted terminal");
      }
      out.push_back({Lexeme::Quoted, std::string(text.substr(i, end - i + 1)), line});
      i = end + 1;
    } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      size_t j = i;
      while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) {
        ++j;
      }
      out.push_back({Lexeme::Name, std::string(text.substr(i, j - i)), line});
      i = j;
    } else if (text.substr(i, 2) == "->") {
      out.push_back({Lexeme::Arrow, "->", line});
      i += 2;
    } else if (c == ':') {
      out.push_back({Lexeme::Colon, ":", line});
      ++i;
    } else if (c == '|') {
      out.push_back({Lexeme::Bar, "|", line});
      ++i;
    } else if (c == ';') {
      out.push_back({Lexeme::Semi, ";", line});
      ++i;
    } else {
      error(std::string("unexpected character '") + c + "'");
    }
  }
  out.push_back({Lexeme::End, "", line});
  return out;
}

bool isTerminalName(const std::string& name) {
  for (char c : name) {
    if (std::islower(static_cast<unsigned char>(c))) {
      return false;
    }
  }
  return true;
}

} // namespace

std::string Grammar::symbolText(Symbol symbol) const {
  return symbol.terminal ? terminals[symbol.index] : nonterminals[symbol.index];
}

std::string Grammar::productionText(int production) const {
  const Production& p = productions[production];
  std::string out = nonterminals[p.lhs] + " :";
  if (p.rhs.empty()) {
    out += " /* empty */";
  }
  for (const Symbol& s : p.rhs) {
    out += " " + symbolText(s);
  }
  if (!p.action.empty()) {
    out += " -> " + p.action;
  }
  return out;
}

Grammar parseGrammar(std::string_view text, std::string_view fileName) {
  const std::vector<Lexeme> lexemes = tokenize(text, fileName);
  Grammar g;
  std::map<std::string, int> terminalIndex;
  std::map<std::string, int> nonterminalIndex;
  std::map<std::string, int> firstUse; // nonterminal → line of first use, for messages
  std::vector<bool> defined;

  auto nonterminal = [&](const std::string& name, int line) {
    auto [it, inserted] = nonterminalIndex.emplace(name, static_cast<int>(g.nonterminals.size()));
    if (inserted) {
      g.nonterminals.push_back(name);
      g.nonterminalLine.push_back(0);
      defined.push_back(false);
      firstUse[name] = line;
    }
    return it->second;
  };
  auto terminal = [&](const std::string& name) {
    auto [it, inserted] = terminalIndex.emplace(name, static_cast<int>(g.terminals.size()));
    if (inserted) {
      g.terminals.push_back(name);
    }
    return it->second;
  };
  auto error = [&](int line, const std::string& what) {
    throw GrammarError(std::string(fileName) + ":" + std::to_string(line) + ": " + what);
  };

  size_t i = 0;
  while (lexemes[i].kind != Lexeme::End) {
    const Lexeme& head = lexemes[i];
    if (head.kind != Lexeme::Name || isTerminalName(head.text)) {
      error(head.line, "expected a rule name (lower case), found '" + head.text + "'");
    }
    const int lhs = nonterminal(head.text, head.line);
    if (defined[lhs]) {
      error(head.line, "rule '" + head.text + "' is defined twice (first on line " +
                           std::to_string(g.nonterminalLine[lhs]) + ")");
    }
    defined[lhs] = true;
    g.nonterminalLine[lhs] = head.line;
    if (lexemes[++i].kind != Lexeme::Colon) {
      error(lexemes[i].line, "expected ':' after rule name '" + head.text + "'");
    }
    ++i;
    while (true) {
      Production p;
      p.lhs = lhs;
      p.line = lexemes[i].line;
      while (lexemes[i].kind == Lexeme::Name || lexemes[i].kind == Lexeme::Quoted) {
        const Lexeme& s = lexemes[i++];
        if (s.kind == Lexeme::Quoted || isTerminalName(s.text)) {
          p.rhs.push_back({true, terminal(s.text)});
        } else {
          p.rhs.push_back({false, nonterminal(s.text, s.line)});
        }
      }
      if (lexemes[i].kind == Lexeme::Arrow) {
        if (lexemes[++i].kind != Lexeme::Name) {
          error(lexemes[i].line, "expected an action name after '->'");
        }
        p.action = lexemes[i++].text;
      }
      g.productions.push_back(std::move(p));
      if (lexemes[i].kind == Lexeme::Bar) {
        ++i;
        continue;
      }
      if (lexemes[i].kind == Lexeme::Semi) {
        ++i;
        break;
      }
      error(lexemes[i].line, "expected '|' or ';' in rule '" + head.text + "', found '" +
                                 lexemes[i].text + "'");
    }
  }
  if (g.nonterminals.empty()) {
    throw GrammarError(std::string(fileName) + ": the grammar has no rules");
  }
  for (size_t n = 0; n < g.nonterminals.size(); ++n) {
    if (!defined[n]) {
      error(firstUse[g.nonterminals[n]], "nonterminal '" + g.nonterminals[n] + "' is used but never defined");
    }
  }
  return g;
}

} // namespace rcl::grammar
