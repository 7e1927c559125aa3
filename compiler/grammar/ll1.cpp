// FIRST/FOLLOW sets and the LL(1) predictive table (Aho, Lam, Sethi, Ullman, section 4.4).
#include <functional>

#include "grammar/grammar.h"

namespace rcl::grammar {

namespace {

/// FIRST of a symbol sequence; `nullable` says whether the whole sequence can derive nothing.
std::set<int> firstOfSequence(const std::vector<Symbol>& rhs, size_t from,
                              const LL1Analysis& analysis, bool& nullable) {
  std::set<int> out;
  for (size_t i = from; i < rhs.size(); ++i) {
    const Symbol& s = rhs[i];
    if (s.terminal) {
      out.insert(s.index);
      nullable = false;
      return out;
    }
    out.insert(analysis.first[s.index].begin(), analysis.first[s.index].end());
    if (!analysis.nullable[s.index]) {
      nullable = false;
      return out;
    }
  }
  nullable = true;
  return out;
}

void findLeftRecursion(const Grammar& g, LL1Analysis& analysis) {
  // leads[A] = nonterminals that can start a derivation of A.
  const size_t n = g.nonterminals.size();
  std::vector<std::set<int>> leads(n);
  for (const Production& p : g.productions) {
    for (const Symbol& s : p.rhs) {
      if (s.terminal) {
        break;
      }
      leads[p.lhs].insert(s.index);
      if (!analysis.nullable[s.index]) {
        break;
      }
    }
  }
  for (size_t a = 0; a < n; ++a) {
    std::vector<bool> seen(n, false);
    std::vector<int> work(leads[a].begin(), leads[a].end());
    while (!work.empty()) {
      const int b = work.back();
      work.pop_back();
      if (b == static_cast<int>(a)) {
        analysis.problems.push_back("rule '" + g.nonterminals[a] +
                                    "' is left-recursive: an LL(1) parser cannot use it; "
                                    "rewrite it with a tail rule");
        break;
      }
      if (!seen[b]) {
        seen[b] = true;
        work.insert(work.end(), leads[b].begin(), leads[b].end());
      }
    }
  }
}

void findUnreachable(const Grammar& g, LL1Analysis& analysis) {
  std::vector<bool> reached(g.nonterminals.size(), false);
  std::vector<int> work{0};
  reached[0] = true;
  while (!work.empty()) {
    const int a = work.back();
    work.pop_back();
    for (const Production& p : g.productions) {
      if (p.lhs != a) {
        continue;
      }
      for (const Symbol& s : p.rhs) {
        if (!s.terminal && !reached[s.index]) {
          reached[s.index] = true;
          work.push_back(s.index);
        }
      }
    }
  }
  for (size_t a = 0; a < reached.size(); ++a) {
    if (!reached[a]) {
      analysis.problems.push_back("rule '" + g.nonterminals[a] + "' (line " +
                                  std::to_string(g.nonterminalLine[a]) +
                                  ") cannot be reached from the start rule '" +
                                  g.nonterminals[0] + "'");
    }
  }
}

} // namespace

LL1Analysis analyse(const Grammar& g) {
  const size_t n = g.nonterminals.size();
  LL1Analysis a;
  a.nullable.assign(n, false);
  a.first.assign(n, {});
  a.follow.assign(n, {});

  // Nullable and FIRST: iterate to a fixed point.
  for (bool changed = true; changed;) {
    changed = false;
    for (const Production& p : g.productions) {
      bool nullable = false;
      const std::set<int> first = firstOfSequence(p.rhs, 0, a, nullable);
      for (int t : first) {
        changed |= a.first[p.lhs].insert(t).second;
      }
      if (nullable && !a.nullable[p.lhs]) {
        a.nullable[p.lhs] = true;
        changed = true;
      }
    }
  }
  // FOLLOW: for A → α B β, FIRST(β) ⊆ FOLLOW(B), and FOLLOW(A) ⊆ FOLLOW(B) when β is nullable.
  for (bool changed = true; changed;) {
    changed = false;
    for (const Production& p : g.productions) {
      for (size_t i = 0; i < p.rhs.size(); ++i) {
        if (p.rhs[i].terminal) {
          continue;
        }
        const int b = p.rhs[i].index;
        bool restNullable = false;
        const std::set<int> first = firstOfSequence(p.rhs, i + 1, a, restNullable);
        for (int t : first) {
          changed |= a.follow[b].insert(t).second;
        }
        if (restNullable) {
          for (int t : std::set<int>(a.follow[p.lhs])) {
            changed |= a.follow[b].insert(t).second;
          }
        }
      }
    }
  }
  // The table, recording every cell two productions want.
  a.table.assign(n, std::vector<int>(g.terminals.size(), -1));
  auto place = [&](int production, int terminal) {
    int& cell = a.table[g.productions[production].lhs][terminal];
    if (cell == -1) {
      cell = production;
    } else if (cell != production) {
      a.conflicts.push_back({g.productions[production].lhs, terminal, cell, production});
    }
  };
  for (size_t p = 0; p < g.productions.size(); ++p) {
    bool nullable = false;
    const std::set<int> first = firstOfSequence(g.productions[p].rhs, 0, a, nullable);
    for (int t : first) {
      place(static_cast<int>(p), t);
    }
    if (nullable) {
      for (int t : a.follow[g.productions[p].lhs]) {
        place(static_cast<int>(p), t);
      }
    }
  }
  findLeftRecursion(g, a);
  findUnreachable(g, a);
  return a;
}

std::string describeConflict(const Grammar& g, const Conflict& c, std::string_view fileName) {
  return std::string(fileName) + ":" + std::to_string(g.productions[c.second].line) +
         ": LL(1) conflict in rule '" + g.nonterminals[c.nonterminal] + "' on token " +
         g.terminals[c.terminal] + ": both productions can start with it (or derive nothing "
         "before it)\n  line " + std::to_string(g.productions[c.first].line) + ": " +
         g.productionText(c.first) + "\n  line " + std::to_string(g.productions[c.second].line) +
         ": " + g.productionText(c.second);
}

} // namespace rcl::grammar
