#include "diagnostics/codes.h"
#include "sema/analysis.h"
#include "support/spelling.h"

#include <algorithm>
#include <cctype>

namespace rcl::sema {

Value Analyzer::evaluate(const Node* e) {
  // Recursion for the usual shallow expression; past kRecursiveEvaluationDepth the rest of the
  // subtree goes to evaluateDeep, whose stack is a vector: expressions nest as deep as the
  // input likes. Operands are the top of valueStack_ either way.
  if (evaluationDepth_ >= kRecursiveEvaluationDepth) {
    return evaluateDeep(e);
  }
  const size_t count = e->children.size();
  if (count == 0) {
    return evaluateNode(e, {});
  }
  ++evaluationDepth_;
  const size_t base = valueStack_.size();
  for (const Node* child : e->children) {
    const Value operand = evaluate(child);
    valueStack_.push_back(operand);
  }
  const Value result = evaluateNode(e, std::span<const Value>(valueStack_.data() + base, count));
  valueStack_.resize(base);
  --evaluationDepth_;
  return result;
}

Value Analyzer::evaluateDeep(const Node* root) {
  // Post-order with an explicit stack; a node's operands are the top of valueStack_.
  const size_t workBase = workStack_.size();
  const size_t valueBase = valueStack_.size();
  workStack_.push_back({root, false});
  while (workStack_.size() > workBase) {
    const WorkItem item = workStack_.back();
    workStack_.pop_back();
    const Node* n = item.node;
    if (!item.expanded && !n->children.empty()) {
      workStack_.push_back({n, true});
      for (size_t i = n->children.size(); i-- > 0;) {
        workStack_.push_back({n->children[i], false});
      }
      continue;
    }
    const size_t count = item.expanded ? n->children.size() : 0;
    const Value value = evaluateNode(
        n, std::span<const Value>(valueStack_.data() + valueStack_.size() - count, count));
    valueStack_.resize(valueStack_.size() - count);
    valueStack_.push_back(value);
  }
  const Value result = valueStack_.size() > valueBase ? valueStack_.back() : Value::unknown();
  valueStack_.resize(valueBase);
  return result;
}

Value Analyzer::name(const Node* e) {
  const uint32_t var = varId(e->text);
  const VarState& state = vars_[var];
  if (reporting_) {
    model_.variables[var].uses.push_back(e->range);
    model_.nameTypes.add(e, state.must ? state.value.type : Type::unknown());
    recordFact(var, e->range, state.must ? state.value.type : Type::unknown(), false);
  }
  if (state.must) {
    return state.value;
  }
  if (reporting_) {
    const std::string n(e->text);
    if (!assignedAnywhere_.count(e->text)) {
      keep(undeclared(e));
    } else if (state.may) {
      // An example of the right type: '0', '""', '[]', 'False'.
      const ValueType kind = state.value.type.kind;
      const std::string value = kind == ValueType::String ? "\"\""
                                : kind == ValueType::List ? "[]"
                                : kind == ValueType::Bool ? "False"
                                : kind == ValueType::Position || kind == ValueType::Tuple
                                    ? "(0, 0, 0)"
                                    : "0";
      Diagnostic d = diagnostic(
          codes::MaybeUndefined, e->range,
          "'" + n + "' may be undefined here: it is not assigned on every path to this line",
          "assign '" + n + "' before the 'if' or loop that sets it (e.g. '" + n + " = " + value +
              ";'), or in every branch");
      if (state.lastDefinition != kNone) {
        d.related.push_back(
            {{state.lastDefinition, state.lastDefinition + static_cast<uint32_t>(n.size())},
             "'" + n + "' is assigned here"});
      }
      keep(std::move(d));
    } else {
      report(codes::MaybeUndefined, e->range, "'" + n + "' is used before it is assigned",
             "move the assignment to '" + n + "' above this line");
    }
  }
  Value v;
  v.poisoned = true;
  return v;
}

Diagnostic Analyzer::undeclared(const Node* e) {
  const std::string n(e->text);
  std::string lower = n;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  // Other languages' constants: true/false are RCL's True/False in another case, None and its
  // kin have no RCL form.
  if (lower == "true" || lower == "false") {
    const std::string fixed = lower == "true" ? "True" : "False";
    Diagnostic d = diagnostic(codes::UndeclaredVariable, e->range,
                              "undeclared variable '" + n + "'; did you mean '" + fixed + "'?",
                              "RCL writes the truth values 'True' and 'False', with a capital");
    d.fixes.push_back({"Change to '" + fixed + "'", e->range, fixed});
    return d;
  }
  if (lower == "none" || lower == "null" || lower == "nil" || lower == "undefined") {
    return diagnostic(codes::UndeclaredVariable, e->range,
                      "RCL has no '" + n + "': there is no value that stands for nothing",
                      "use a real value instead, such as 0, \"\" or [], and test for it with '=='");
  }
  std::optional<std::string> guess;
  const std::vector<std::string>& candidates = assignedNames();
  if (candidates.size() <= spellingBudget_) {
    spellingBudget_ -= candidates.size();
    guess = closestMatch(n, candidates);
  } else {
    checkpointsUsable_ = false; // the budget ran out: a reused statement could not tell
  }
  if (!guess && e == stringArgument_) {
    // grasp cup: the object's name without its quotes.
    const std::string quoted = "\"" + n + "\"";
    Diagnostic d = diagnostic(codes::UndeclaredVariable, e->range,
                              "undeclared variable '" + n + "'; an object is named by a string",
                              "write the name in quotes: '" +
                                  commands_.at(argumentOf_->command).name + " " + quoted + ";'");
    d.fixes.push_back({"Change to '" + quoted + "'", e->range, quoted});
    return d;
  }
  if (guess) {
    // The misspelling is a use of the variable it stands for: no "unused" warning there.
    readAnywhere_.insert(*assignedAnywhere_.find(*guess));
    recordGuess(*guess);
  }
  Diagnostic d = diagnostic(codes::UndeclaredVariable, e->range,
                            "undeclared variable '" + n + "'" +
                                (guess ? "; did you mean '" + *guess + "'?" : ""),
                            guess ? "use '" + *guess + "', or assign '" + n + "' before this line"
                                  : "assign it before this line, e.g. '" + n + " = 0;'");
  if (guess) {
    d.fixes.push_back({"Change to '" + *guess + "'", e->range, *guess});
  }
  return d;
}

Value Analyzer::evaluateNode(const Node* e, std::span<const Value> operands) {
  Value out;
  for (const Value& v : operands) {
    out.poisoned = out.poisoned || v.poisoned;
  }
  if (e->hasError()) {
    out.poisoned = true;
    return out;
  }
  switch (e->kind) {
  case NodeKind::Number:
    out.type = Type::of(ValueType::Number);
    out.number = e->number;
    return out;
  case NodeKind::String:
    out.type = Type::of(ValueType::String);
    out.string = e->text; // the tree keeps the decoded text
    return out;
  case NodeKind::Bool:
    out.type = Type::of(ValueType::Bool);
    out.boolean = e->number != 0;
    return out;
  case NodeKind::Name:
    return name(e);
  case NodeKind::Tuple: {
    out.type = Type::tuple(operands.size());
    std::vector<std::optional<double>> elements;
    elements.reserve(operands.size());
    for (size_t i = 0; i < operands.size(); ++i) {
      const Type& t = operands[i].type;
      if (!t.isUnknown() && t.kind != ValueType::Number && reporting_ && !operands[i].poisoned) {
        report(codes::OperandType, e->child(i)->range,
               "a tuple holds numbers, but element " + std::to_string(i + 1) + " is " +
                   t.describe(),
               "use a list for other values: [\"a\", \"b\"]");
        out.poisoned = true;
      }
      elements.push_back(operands[i].number);
    }
    out.elements = store_.keep(std::move(elements));
    return out;
  }
  case NodeKind::List: {
    Type element = Type::unknown();
    for (size_t i = 0; i < operands.size(); ++i) {
      element = i == 0 ? operands[i].type : join(element, operands[i].type);
    }
    out.type = element.kind == ValueType::List ? Type::list(ValueType::List)
                                               : Type::list(element.kind, element.length);
    return out;
  }
  case NodeKind::Unary:
    return unary(e, operands[0]);
  case NodeKind::Binary:
    return binary(e, operands[0], operands[1]);
  case NodeKind::Index:
    return index(e, operands[0], operands[1]);
  case NodeKind::Query: {
    const CommandInfo& info = commands_.at(e->command);
    out.type =
        info.result == ValueType::List ? Type::list(ValueType::String) : Type::of(info.result);
    for (size_t i = 0; i < operands.size() && i < info.args.size(); ++i) {
      const Value& a = operands[i];
      if (!a.poisoned && !a.type.isUnknown() && info.args[i].type != ValueType::Any &&
          a.type.kind != info.args[i].type && reporting_) {
        report(codes::ArgumentType, e->child(i)->range,
               info.name + " takes " + Type::of(info.args[i].type).describe() + " (" +
                   info.args[i].name + "), got " + a.type.describe(),
               "write '" + info.example + "'");
      }
    }
    return out;
  }
  default:
    out.poisoned = true;
    return out;
  }
}

} // namespace rcl::sema
