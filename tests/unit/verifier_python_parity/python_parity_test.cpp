// RCL's Python semantics (values/python_ops.h) held to CPython. Ten thousand seeded random
// expressions over numbers (small, decimal, 10**20 and past the double range), strings
// (non-ASCII too), bools, lists and tuples, each the program `x = <expr>;\nsay x;\n`:
// - where RCL's static types reject the expression (spec section 4), sema must report an error;
// - otherwise the generated Python runs under python3 (one process for all of them), and
//   * the verifier's evaluator gives the same value, or an error exactly where Python raises;
//   * sema's constant, where it folds one, is the same value, and a semantic error (a constant
//     division by zero, a constant index out of range) only where Python raises.
// Values are compared in one canonical form (run_modules.py prints Python's): numbers as
// "%.17g" (so 0.1 + 0.2, -0.0 and 1e20 % 3 must match to the last bit), strings as UTF-8 hex.
//
// The generator follows RCL's typing: it knows the static type of what it builds, and builds an
// expression of type unknown (`(0 or "a")`, whose reaching value RCL cannot type) to reach the
// dynamic paths: "a" + 1 at run time, True + 1, a string index.
#include "codegen/python_emitter.h"
#include "pipeline/compilation.h"
#include "runtime/command_checks.h"
#include "runtime/evaluator.h"
#include "sema/analysis.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <sstream>
#include <unistd.h>

namespace rcl::verifier::test {
namespace {

constexpr uint64_t kSeed = 20261219;
constexpr size_t kExpressions = 10000;

// --- the generator ----------------------------------------------------------------------------

enum class Static { Number, String, Bool, List, Tuple, Unknown };

struct Expr {
  std::string text;
  Static type;
};

class Generator {
public:
  explicit Generator(uint64_t seed) : rng_(seed) {}

  /// One top-level expression; `illTyped` is set when RCL's static rules reject it.
  Expr next(bool& illTyped) {
    illTyped = pick(100) < 8;
    if (illTyped) {
      return illTypedExpr();
    }
    return any(static_cast<int>(1 + pick(4)));
  }

private:
  std::mt19937_64 rng_;

  // The generator's own arithmetic on rng_(): std::uniform_int_distribution differs between
  // standard libraries, this does not.
  size_t pick(size_t n) { return static_cast<size_t>(rng_() % n); }
  bool chance(size_t percent) { return pick(100) < percent; }
  template <class T> const T& from(const std::vector<T>& options) {
    return options[pick(options.size())];
  }
  static std::string paren(const std::string& s) { return "(" + s + ")"; }

  Expr any(int depth) {
    switch (pick(depth <= 0 ? 8 : 10)) {
    case 0:
    case 1:
    case 2:
    case 3:
      return number(depth);
    case 4:
    case 5:
      return string(depth);
    case 6:
    case 7:
      return boolean(depth);
    case 8:
      return chance(50) ? list(depth) : tuple(depth);
    default:
      return chance(50) ? unknown(depth) : dynamic(depth);
    }
  }

  std::string numberLiteral() {
    switch (pick(9)) {
    case 0:
    case 1:
      return std::to_string(pick(10));
    case 2:
      return std::to_string(pick(100000));
    case 3:
      return from<std::string>({"100000000000000000000", "9007199254740993", "12345678901234567890",
                                "1" + std::string(22, '0'), "1" + std::string(308, '0'),
                                "1" + std::string(400, '0'), "18446744073709551616"});
    case 4:
      return from<std::string>({"0.1", "0.2", "0.3", "2.5", ".5", "3.", "0.0", "1.0", "0.25"});
    case 5:
      return std::to_string(pick(1000)) + "." + std::to_string(pick(1000));
    case 6:
      return "0." + std::string(pick(8), '0') + std::to_string(1 + pick(99));
    case 7:
      return std::to_string(pick(360));
    default:
      return std::to_string(1 + pick(7));
    }
  }

  Expr number(int depth) {
    if (depth <= 0 || chance(25)) {
      const std::string literal = numberLiteral();
      return {chance(20) ? "-" + literal : literal, Static::Number};
    }
    switch (pick(12)) {
    case 0:
    case 1:
    case 2:
    case 3:
    case 4: {
      // unknown + unknown is unknown; - * / % of anything are numbers.
      const std::string op = from<std::string>({"+", "-", "*", "/", "%", "%", "/"});
      return {paren(operand(depth - 1, Static::Number) + " " + op + " " +
                    (op == "+" ? number(depth - 1).text : operand(depth - 1, Static::Number))),
              Static::Number};
    }
    case 5:
      return {from<std::string>({"-", "+", "-"}) + paren(number(depth - 1).text), Static::Number};
    case 6: {
      // A tuple element: sema knows a literal tuple's elements and its length.
      const size_t n = 2 + pick(3);
      std::string t;
      for (size_t i = 0; i < n; ++i) {
        t += (i ? ", " : "") + number(depth - 1).text;
      }
      return {"(" + t + ")[" + index(depth - 1, n) + "]", Static::Number};
    }
    case 7: {
      const size_t n = 1 + pick(4);
      std::string l;
      for (size_t i = 0; i < n; ++i) {
        l += (i ? ", " : "") + number(depth - 1).text;
      }
      return {"[" + l + "][" + index(depth - 1, n) + "]", Static::Number};
    }
    case 8:
      return {paren(number(depth - 1).text + from<std::string>({" and ", " or "}) +
                    number(depth - 1).text),
              Static::Number};
    default:
      return number(depth - 1);
    }
  }

  /// An operand of static type `type`, now and then one of unknown type instead.
  std::string operand(int depth, Static type) {
    if (chance(7)) {
      return unknown(depth).text;
    }
    switch (type) {
    case Static::String:
      return string(depth).text;
    case Static::Bool:
      return boolean(depth).text;
    default:
      return number(depth).text;
    }
  }

  /// An index for a sequence of n elements: mostly in range, sometimes past either end,
  /// fractional (int() truncates) or computed.
  std::string index(int depth, size_t n) {
    switch (pick(10)) {
    case 0:
      return std::to_string(n + pick(3)); // out of range
    case 1:
      return "-" + std::to_string(1 + pick(n + 1));
    case 2:
      return from<std::string>({"0.5", "1.9", "-0.5", "-1.5", "0.99"});
    case 3:
      return number(depth).text; // anything: huge, negative, NaN
    case 4:
      return paren(std::to_string(pick(n)) + " + 0.25");
    default:
      return std::to_string(pick(n));
    }
  }

  std::string stringLiteral() {
    return from<std::string>({"\"\"", "\"a\"", "\"cup\"", "\"bottle\"", "'ot'", "\"h\xC3\xA9llo\"",
                              "\"\xE6\x97\xA5\xE6\x9C\xAC\"", "\"a\\\"b\"", "\"\\n\\t\"", "\"ab\"",
                              "\"b\"", "\"\xF0\x9F\xA4\x96!\"", "\"2\"", "\" -1_0 \"", "\"x1\""});
  }

  Expr string(int depth) {
    if (depth <= 0 || chance(30)) {
      return {stringLiteral(), Static::String};
    }
    switch (pick(6)) {
    case 0:
    case 1:
      // unknown + unknown is unknown: one side stays a string.
      return {chance(50)
                  ? paren(operand(depth - 1, Static::String) + " + " + string(depth - 1).text)
                  : paren(string(depth - 1).text + " + " + operand(depth - 1, Static::String)),
              Static::String};
    case 2:
      return {paren(string(depth - 1).text) + "[" + index(depth - 1, 3) + "]", Static::String};
    case 3: {
      const size_t n = 1 + pick(3);
      std::string l;
      for (size_t i = 0; i < n; ++i) {
        l += (i ? ", " : "") + string(depth - 1).text;
      }
      return {"[" + l + "][" + index(depth - 1, n) + "]", Static::String};
    }
    case 4:
      return {paren(string(depth - 1).text + from<std::string>({" and ", " or "}) +
                    string(depth - 1).text),
              Static::String};
    default:
      return string(depth - 1);
    }
  }

  Expr boolean(int depth) {
    if (depth <= 0 || chance(20)) {
      return {chance(50) ? "True" : "False", Static::Bool};
    }
    switch (pick(8)) {
    case 0:
    case 1:
      return {paren(operand(depth - 1, Static::Number) + " " +
                    from<std::string>({"<", "<=", ">", ">=", "==", "!="}) + " " +
                    operand(depth - 1, Static::Number)),
              Static::Bool};
    case 2:
      return {
          paren(any(depth - 1).text + from<std::string>({" == ", " != "}) + any(depth - 1).text),
          Static::Bool};
    case 3:
      return {paren(string(depth - 1).text + from<std::string>({" in ", " not in "}) +
                    (chance(50) ? string(depth - 1).text : list(depth - 1, Static::String).text)),
              Static::Bool};
    case 4:
      return {paren("not " + paren(any(depth - 1).text)), Static::Bool};
    case 5:
      return {paren(boolean(depth - 1).text + from<std::string>({" and ", " or "}) +
                    boolean(depth - 1).text),
              Static::Bool};
    default:
      return boolean(depth - 1);
    }
  }

  Expr list(int depth, Static element = Static::Unknown) {
    const size_t n = pick(4);
    std::string l;
    for (size_t i = 0; i < n; ++i) {
      const Expr e = element == Static::String   ? string(depth - 1)
                     : element == Static::Number ? number(depth - 1)
                                                 : any(depth - 1);
      l += (i ? ", " : "") + e.text;
    }
    return {"[" + l + "]", Static::List};
  }

  Expr tuple(int depth) {
    const size_t n = 2 + pick(2);
    std::string t;
    for (size_t i = 0; i < n; ++i) {
      t += (i ? ", " : "") + number(depth - 1).text;
    }
    return {"(" + t + ")", Static::Tuple};
  }

  /// An expression of static type unknown: `or` / `and` of two values of different types, or
  /// an element of one. Python decides its type when it runs.
  Expr unknown(int depth) {
    const Expr a = any(depth - 1);
    Expr b = any(depth - 1);
    if (b.type == a.type) {
      b = a.type == Static::String ? number(depth - 1) : string(depth - 1);
    }
    const std::string mixed = paren(a.text + from<std::string>({" or ", " and "}) + b.text);
    if (chance(25)) {
      return {mixed + "[" + index(depth - 1, 2) + "]", Static::Unknown};
    }
    return {mixed, Static::Unknown};
  }

  /// A string or list, or an unknown: what `in` takes on its right.
  std::string container(int depth) {
    switch (pick(3)) {
    case 0:
      return string(depth).text;
    case 1:
      return list(depth).text;
    default:
      return unknown(depth).text;
    }
  }

  /// An expression whose static type is known but whose operands' types only Python knows:
  /// RCL accepts it, and Python may raise TypeError at run time ("a" - 1, 1 in 5).
  Expr dynamic(int depth) {
    const std::string u = unknown(depth - 1).text;
    switch (pick(7)) {
    case 0:
      return {paren(u + " " + from<std::string>({"-", "*", "/", "%"}) + " " + any(depth - 1).text),
              Static::Number};
    case 1:
      return {paren(any(depth - 1).text + " " + from<std::string>({"-", "*", "/", "%"}) + " " + u),
              Static::Number};
    case 2:
      return {"-" + u, Static::Number};
    case 3:
      return {"[1, 2, 3][" + u + "]", Static::Number};
    case 4:
      return {
          paren(u + " " + from<std::string>({"<", "<=", ">", ">="}) + " " + any(depth - 1).text),
          Static::Bool};
    case 5:
      return {paren(u + from<std::string>({" in ", " not in "}) + container(depth - 1)),
              Static::Bool};
    default:
      return {paren(u + " + " + string(depth - 1).text), Static::String};
    }
  }

  /// An operation RCL's static rules refuse (spec section 4).
  Expr illTypedExpr() {
    const std::string n = number(1).text;
    const std::string s = string(1).text;
    const std::string b = chance(50) ? "True" : "False";
    const std::string l = "[" + n + "]";
    const std::string t = tuple(1).text;
    switch (pick(12)) {
    case 0:
      return {paren(n + " + " + s), Static::Unknown};
    case 1:
      return {paren(s + " " + from<std::string>({"-", "*", "/", "%"}) + " " + n), Static::Unknown};
    case 2:
      return {"-" + s, Static::Unknown};
    case 3:
      return {paren(s + " " + from<std::string>({"<", "<=", ">", ">="}) + " " + s),
              Static::Unknown};
    case 4:
      return {n + "[0]", Static::Unknown};
    case 5:
      return {paren(l + " + " + l), Static::Unknown};
    case 6:
      return {paren(b + " " + from<std::string>({"+", "*", "-"}) + " " + n), Static::Unknown};
    case 7:
      return {paren(s + " in " + n), Static::Unknown};
    case 8:
      return {paren(n + " in " + l), Static::Unknown};
    case 9:
      return {"(" + n + ", " + s + ")", Static::Unknown};
    case 10:
      return {t + "[" + s + "]", Static::Unknown};
    default:
      return {paren(t + " + " + t), Static::Unknown};
    }
  }
};

// --- canonical values -------------------------------------------------------------------------

std::string canonicalNumber(double value) {
  if (std::isnan(value)) {
    return "nan"; // Python prints no sign for a NaN
  }
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::string hex(std::string_view bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  for (const char c : bytes) {
    out += kDigits[static_cast<unsigned char>(c) >> 4];
    out += kDigits[static_cast<unsigned char>(c) & 15];
  }
  return out;
}

std::string canonical(const RuntimeValue& v) {
  switch (v.kind()) {
  case RuntimeValue::Kind::Number:
    return canonicalNumber(v.asNumber());
  case RuntimeValue::Kind::Bool:
    return v.truthy() ? "True" : "False";
  case RuntimeValue::Kind::String:
    return "s" + hex(v.asString());
  case RuntimeValue::Kind::Tuple:
  case RuntimeValue::Kind::List: {
    std::string out = v.kind() == RuntimeValue::Kind::Tuple ? "(" : "[";
    for (size_t i = 0; i < v.elements().size(); ++i) {
      out += (i ? "," : "") + canonical(v.elements()[i]);
    }
    return out + (v.kind() == RuntimeValue::Kind::Tuple ? ")" : "]");
  }
  case RuntimeValue::Kind::Unknown:
    break;
  }
  return "unknown";
}

/// Sema's constant, canonical; empty when it folds none.
std::string canonical(const Value& v) {
  if (v.poisoned) {
    return "";
  }
  if (v.number && v.type.kind == ValueType::Number) {
    return canonicalNumber(*v.number);
  }
  if (v.string && v.type.kind == ValueType::String) {
    return "s" + hex(*v.string);
  }
  if (v.boolean && v.type.kind == ValueType::Bool) {
    return *v.boolean ? "True" : "False";
  }
  if (v.type.kind == ValueType::Tuple && v.elements.size() == v.type.length) {
    std::string out = "(";
    for (size_t i = 0; i < v.elements.size(); ++i) {
      if (!v.elements[i]) {
        return "";
      }
      out += (i ? "," : "") + canonicalNumber(*v.elements[i]);
    }
    return out + ")";
  }
  return "";
}

// --- one case ---------------------------------------------------------------------------------

struct Case {
  Expr expr;
  bool illTyped = false;
  std::unique_ptr<Compilation> compilation;
  std::vector<std::string> semanticErrors;     // "M008: message"
  std::string sema;                            // sema's folded constant, canonical, or empty
  std::string verifier;                        // canonical, or "error: message"
  std::optional<python::Error> verifierRaises; // when the verifier reports an error
  std::string python;                          // from run_modules.py
};

void analyse(Case& c) {
  const std::string text = "x = " + c.expr.text + ";\nsay x;\n";
  c.compilation = std::make_unique<Compilation>(SourceText("parity.rcl", text));
  const Compilation& unit = *c.compilation;
  for (const Diagnostic& d : unit.diagnostics()) {
    if (d.severity == Severity::Error) {
      ASSERT_EQ(d.phase, Phase::Semantic)
          << "the generator wrote an expression RCL cannot parse: " << text << d.message;
      c.semanticErrors.push_back(d.code + ": " + d.message);
    }
  }
  // Sema's constant for x where the program ends, from the analysis itself.
  sema::Analyzer analyzer(unit.source(), unit.commands(), false);
  analyzer.run(unit.program());
  if (const Value* x = analyzer.finalValue("x")) {
    c.sema = canonical(*x);
  }
  const Evaluation e =
      evaluate(unit.program()->child(0)->child(1), evaluationContext(unit, RuntimeData{}));
  ASSERT_FALSE(!e.error && !e.value.isKnown()) << "unknown value for " << text;
  c.verifier = e.error ? "error: " + e.error->message : canonical(e.value);
  if (e.error) {
    c.verifierRaises = e.error->raises;
  }
}

/// Whether CPython's exception (run_modules.py's "error:<type>") is the one the shared model
/// says the generated Python raises for this cause.
bool sameException(const std::string& raised, std::optional<python::Error> cause) {
  if (!cause) {
    return false; // the verifier's own limit: the generator stays inside them
  }
  const std::string type = raised.substr(raised.find(':') + 1);
  switch (*cause) {
  case python::Error::DivisionByZero:
    return type == "ZeroDivisionError";
  case python::Error::IndexOutOfRange:
    return type == "IndexError";
  case python::Error::IndexType: // int() of a list (TypeError) or of "abc" (ValueError)
    return type == "TypeError" || type == "ValueError";
  case python::Error::IndexNotFinite: // int() of NaN (ValueError) or of inf (OverflowError)
    return type == "ValueError" || type == "OverflowError";
  case python::Error::OperandTypes:
  case python::Error::NotSubscriptable:
  case python::Error::ContainerType:
  case python::Error::SubstringType:
    return type == "TypeError";
  }
  return false;
}

std::string describe(const Case& c) {
  std::string errors;
  for (const std::string& e : c.semanticErrors) {
    errors += "\n    " + e;
  }
  return "x = " + c.expr.text + ";\n  python:   " + c.python + "\n  verifier: " + c.verifier +
         "\n  sema:     " + (c.sema.empty() ? "(no constant)" : c.sema) +
         (errors.empty() ? "" : "\n  sema errors:" + errors);
}

TEST(PythonParity, TenThousandGeneratedExpressionsAgreeWithCPython) {
  const auto started = std::chrono::steady_clock::now();
  Generator generator(kSeed);
  std::vector<Case> cases(kExpressions);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("rcl-python-parity-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream modules(dir / "modules.py", std::ios::binary);
  std::vector<size_t> runs; // the cases Python runs: the well-typed ones
  for (Case& c : cases) {
    c.expr = generator.next(c.illTyped);
    analyse(c);
    if (::testing::Test::HasFatalFailure()) {
      return;
    }
    if (c.illTyped) {
      continue;
    }
    const CodegenResult python =
        emitPython(c.compilation->program(), c.compilation->source(), c.compilation->commands());
    ASSERT_TRUE(python.ok()) << c.expr.text << ": " << python.error->message;
    modules << python.python << "#### end\n";
    runs.push_back(static_cast<size_t>(&c - cases.data()));
  }
  modules.close();
  const std::string command = std::string(RCL_PYTHON) + " " + RCL_RUN_MODULES + " " +
                              (dir / "modules.py").string() + " " + (dir / "results").string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream results(dir / "results");
  for (const size_t i : runs) {
    ASSERT_TRUE(std::getline(results, cases[i].python)) << "python printed too few results";
  }
  std::filesystem::remove_all(dir);

  size_t semaFolded = 0;
  size_t semaErrorsChecked = 0;
  size_t pythonErrors = 0;
  size_t failures = 0;
  const auto fail = [&](const std::string& what, const Case& c) {
    if (++failures <= 20) {
      ADD_FAILURE() << what << "\n" << describe(c);
    }
  };
  for (const Case& c : cases) {
    if (c.illTyped) {
      if (c.semanticErrors.empty()) {
        fail("RCL's types reject this, but sema reports no error", c);
      }
      continue;
    }
    const bool raises = c.python.starts_with("error:");
    pythonErrors += raises ? 1 : 0;
    if (raises != c.verifier.starts_with("error:") || (!raises && c.python != c.verifier)) {
      fail("the verifier's evaluator and CPython disagree", c);
    } else if (raises && !sameException(c.python, c.verifierRaises)) {
      fail("the verifier and CPython raise different exceptions", c);
    }
    // Sema reports a constant division by zero or index out of range wherever it is written,
    // also in an operand `and` / `or` never evaluates: hold it to Python only without them.
    const bool shortCircuits = c.expr.text.find(" and ") != std::string::npos ||
                               c.expr.text.find(" or ") != std::string::npos;
    if (!c.semanticErrors.empty() && !raises && !shortCircuits) {
      fail("sema reports an error where Python computes a value", c);
    }
    semaErrorsChecked += !c.semanticErrors.empty() && !shortCircuits ? 1 : 0;
    // Where Python raises, the assignment never completes and sema's constant is moot: sema
    // folds what it can see, and a list's elements (an index out of range there) it cannot.
    if (!c.sema.empty() && c.semanticErrors.empty() && !raises) {
      ++semaFolded;
      if (c.sema != c.python) {
        fail("sema's constant and CPython disagree", c);
      }
    }
  }
  EXPECT_EQ(failures, 0u) << failures << " of " << kExpressions << " expressions disagree";
  // The test means something only if it reaches every side: most well-typed expressions fold
  // to a constant in sema, and Python raises for some.
  EXPECT_GT(semaFolded, runs.size() / 3) << "sema folded only " << semaFolded;
  EXPECT_GT(pythonErrors, runs.size() / 50) << "Python raised only " << pythonErrors << " times";
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf("%zu expressions (%zu run by python3, %zu raising), %zu folded by sema, %zu sema "
              "errors checked, %.1f s\n",
              kExpressions, runs.size(), pythonErrors, semaFolded, semaErrorsChecked, seconds);
}

} // namespace
} // namespace rcl::verifier::test
