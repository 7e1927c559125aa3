#pragma once
// A context-free grammar read from an ANTLR-like text file (grammar/rcl.grammar), and its
// LL(1) analysis: FIRST and FOLLOW sets, the predictive table, and conflicts.
//
// This is build-time machinery: rcl-grammar runs it to generate the parser's tables, and the
// unit tests run it on small grammars. The parser itself only sees the generated tables.

#include <cstdint>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rcl::grammar {

struct Symbol {
  bool terminal = false;
  int index = 0; // into Grammar::terminals or Grammar::nonterminals
  friend bool operator==(const Symbol&, const Symbol&) = default;
};

struct Production {
  int lhs = 0;              // nonterminal index
  std::vector<Symbol> rhs;  // empty for an epsilon production
  std::string action;       // "-> Action" name, or empty
  int line = 0;             // where it is written, for messages
};

struct Grammar {
  std::vector<std::string> terminals;    // as written: IDENT, 'if', ';'
  std::vector<std::string> nonterminals; // nonterminals[0] is the start symbol
  std::vector<Production> productions;
  std::vector<int> nonterminalLine;      // where each rule is defined

  std::string productionText(int production) const;
  std::string symbolText(Symbol symbol) const;
};

class GrammarError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Parses grammar text. Throws GrammarError "file:line: problem" on a malformed file, an
/// undefined nonterminal or a rule defined twice.
Grammar parseGrammar(std::string_view text, std::string_view fileName);

struct Conflict {
  int nonterminal;
  int terminal;
  int first;  // the production already in the table cell
  int second; // the production that also wants it
};

struct LL1Analysis {
  std::vector<bool> nullable;                // per nonterminal
  std::vector<std::set<int>> first;          // per nonterminal: terminal indices
  std::vector<std::set<int>> follow;         // per nonterminal: terminal indices
  std::vector<std::vector<int>> table;       // [nonterminal][terminal] → production or -1
  std::vector<Conflict> conflicts;
  std::vector<std::string> problems;         // left recursion, unreachable rules, ...

  bool isLL1() const { return conflicts.empty() && problems.empty(); }
};

LL1Analysis analyse(const Grammar& grammar);

/// "grammar/rcl.grammar: LL(1) conflict in 'stmt' on IDENT between\n  stmt : ...\n  stmt : ..."
std::string describeConflict(const Grammar& grammar, const Conflict& conflict,
                             std::string_view fileName);

} // namespace rcl::grammar
