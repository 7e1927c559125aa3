#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "grammar/grammar.h"

namespace rcl::grammar {
namespace {

int terminal(const Grammar& g, const std::string& name) {
  for (size_t i = 0; i < g.terminals.size(); ++i) {
    if (g.terminals[i] == name) {
      return static_cast<int>(i);
    }
  }
  ADD_FAILURE() << "no terminal " << name;
  return -1;
}

int nonterminal(const Grammar& g, const std::string& name) {
  for (size_t i = 0; i < g.nonterminals.size(); ++i) {
    if (g.nonterminals[i] == name) {
      return static_cast<int>(i);
    }
  }
  ADD_FAILURE() << "no nonterminal " << name;
  return -1;
}

std::set<std::string> names(const Grammar& g, const std::set<int>& terminals) {
  std::set<std::string> out;
  for (int t : terminals) {
    out.insert(g.terminals[t]);
  }
  return out;
}

// The expression grammar of Aho, Lam, Sethi & Ullman (4.28), whose sets are in the book.
constexpr const char* kDragonBook = R"(
e  : t e2 EOF_MARK ;
e2 : '+' t e2 | ;
t  : f t2 ;
t2 : '*' f t2 | ;
f  : '(' e3 ')' | ID ;
e3 : t e2 ;
)";

TEST(GrammarAnalysis, FirstAndFollowMatchTheTextbook) {
  const Grammar g = parseGrammar(kDragonBook, "dragon.grammar");
  const LL1Analysis a = analyse(g);
  EXPECT_TRUE(a.isLL1());
  using S = std::set<std::string>;
  EXPECT_EQ(names(g, a.first[nonterminal(g, "t")]), (S{"'('", "ID"}));
  EXPECT_EQ(names(g, a.first[nonterminal(g, "e2")]), (S{"'+'"}));
  EXPECT_TRUE(a.nullable[nonterminal(g, "e2")]);
  EXPECT_FALSE(a.nullable[nonterminal(g, "f")]);
  EXPECT_EQ(names(g, a.follow[nonterminal(g, "e3")]), (S{"')'"}));
  EXPECT_EQ(names(g, a.follow[nonterminal(g, "t2")]), (S{"'+'", "')'", "EOF_MARK"}));
  EXPECT_EQ(names(g, a.follow[nonterminal(g, "f")]), (S{"'+'", "'*'", "')'", "EOF_MARK"}));
  // t2 on '+' derives nothing; on '*' takes its first alternative.
  const int t2 = nonterminal(g, "t2");
  EXPECT_TRUE(g.productions[a.table[t2][terminal(g, "'+'")]].rhs.empty());
  EXPECT_FALSE(g.productions[a.table[t2][terminal(g, "'*'")]].rhs.empty());
  EXPECT_EQ(a.table[t2][terminal(g, "ID")], -1);
}

TEST(GrammarAnalysis, ConflictNamesRuleTokenAndBothProductions) {
  const Grammar g = parseGrammar("s : a EOF ;\na : ID '=' NUM\n  | ID '(' ')' ;\n", "x.grammar");
  const LL1Analysis a = analyse(g);
  ASSERT_EQ(a.conflicts.size(), 1U);
  const std::string message = describeConflict(g, a.conflicts[0], "x.grammar");
  EXPECT_NE(message.find("rule 'a'"), std::string::npos) << message;
  EXPECT_NE(message.find("token ID"), std::string::npos) << message;
  EXPECT_NE(message.find("a : ID '=' NUM"), std::string::npos) << message;
  EXPECT_NE(message.find("a : ID '(' ')'"), std::string::npos) << message;
}

TEST(GrammarAnalysis, EpsilonFollowConflictIsFound) {
  // The dangling else: `tail` can be empty or start with 'else', and 'else' follows it.
  const Grammar g = parseGrammar(
      "s : st EOF ;\nst : 'if' ID st tail | ID ;\ntail : 'else' st | ;\n", "else.grammar");
  const LL1Analysis a = analyse(g);
  ASSERT_FALSE(a.conflicts.empty());
  EXPECT_EQ(g.nonterminals[a.conflicts[0].nonterminal], "tail");
  EXPECT_EQ(g.terminals[a.conflicts[0].terminal], "'else'");
}

TEST(GrammarAnalysis, LeftRecursionIsReported) {
  const Grammar g = parseGrammar("s : e EOF ;\ne : e '+' ID | ID ;\n", "left.grammar");
  const LL1Analysis a = analyse(g);
  EXPECT_FALSE(a.isLL1());
  bool found = false;
  for (const auto& p : a.problems) {
    found |= p.find("left-recursive") != std::string::npos && p.find("'e'") != std::string::npos;
  }
  EXPECT_TRUE(found);
}

TEST(GrammarAnalysis, UnreachableRuleIsReported) {
  const Grammar g = parseGrammar("s : ID EOF ;\norphan : NUM ;\n", "orphan.grammar");
  const LL1Analysis a = analyse(g);
  ASSERT_EQ(a.problems.size(), 1U);
  EXPECT_NE(a.problems[0].find("orphan"), std::string::npos);
}

TEST(GrammarReader, MalformedGrammarsNameFileAndLine) {
  auto messageOf = [](const char* text) {
    try {
      parseGrammar(text, "bad.grammar");
    } catch (const GrammarError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(messageOf("s : a EOF ;\n"), "bad.grammar:1: nonterminal 'a' is used but never defined");
  EXPECT_EQ(messageOf("s : ID ;\ns : NUM ;\n"),
            "bad.grammar:2: rule 's' is defined twice (first on line 1)");
  EXPECT_NE(messageOf("s ID ;").find("bad.grammar:1: expected ':'"), std::string::npos);
  EXPECT_NE(messageOf("s : ID").find("expected '|' or ';'"), std::string::npos);
  EXPECT_NE(messageOf("s : 'x ;").find("unterminated"), std::string::npos);
  EXPECT_NE(messageOf("s : ID -> ;").find("action name"), std::string::npos);
}

TEST(GrammarReader, ActionsAndEmptyAlternatives) {
  const Grammar g = parseGrammar("s : ID x -> Name | ;\nx : /* nothing */ ;\n", "a.grammar");
  ASSERT_EQ(g.productions.size(), 3U);
  EXPECT_EQ(g.productions[0].action, "Name");
  EXPECT_TRUE(g.productions[1].rhs.empty());
  EXPECT_EQ(g.productionText(0), "s : ID x -> Name");
  EXPECT_EQ(g.productionText(2), "x : /* empty */");
}

TEST(RclGrammar, IsLL1) {
  std::ifstream in(RCL_GRAMMAR_FILE);
  std::stringstream text;
  text << in.rdbuf();
  const Grammar g = parseGrammar(text.str(), "rcl.grammar");
  const LL1Analysis a = analyse(g);
  for (const auto& c : a.conflicts) {
    ADD_FAILURE() << describeConflict(g, c, "rcl.grammar");
  }
  EXPECT_TRUE(a.problems.empty());
  EXPECT_EQ(g.nonterminals[0], "program");
}

} // namespace
} // namespace rcl::grammar
