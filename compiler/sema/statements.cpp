#include "codegen/python_limits.h"
#include "diagnostics/codes.h"
#include "sema/analysis.h"

namespace rcl::sema {

void Analyzer::reportUnreachable(const Node* s) {
  Diagnostic d = diagnostic(
      codes::UnreachableStatement, s->range,
      "this statement can never run: the code before it always leaves this block",
      "remove it, or move it before the 'break', 'continue' or endless loop", Severity::Warning);
  d.unnecessary = true;
  keep(std::move(d));
}

void Analyzer::block(const Node* b, size_t depth) {
  if (depth > static_cast<size_t>(kMaxBlockDepth)) {
    return; // checkNesting reported it (M009); nothing deeper is analysed
  }
  bool reportedHere = false;
  const Node* outerBlock = currentBlock_;
  currentBlock_ = b;
  for (const Node* s : b->children) {
    if (!alive_) {
      if (!reportedHere && reporting_ && warnings_) {
        reportUnreachable(s);
      }
      reportedHere = true;
      continue;
    }
    statement(s, depth);
  }
  currentBlock_ = outerBlock;
}

void Analyzer::statement(const Node* s, size_t depth) {
  switch (s->kind) {
  case NodeKind::Assign: {
    const Node* target = s->child(0);
    if (s->hasError()) {
      // Skipped: an earlier phase reported it. Its variable still counts as defined.
      assign(target, Value::unknown(), true);
      return;
    }
    Value value = evaluate(s->child(1));
    assign(target, std::move(value), false);
    return;
  }
  case NodeKind::Command:
    command(s);
    return;
  case NodeKind::Pass:
    return;
  case NodeKind::Break:
  case NodeKind::Continue:
    if (loops_.empty()) {
      if (reporting_) {
        const std::string word = s->kind == NodeKind::Break ? "break" : "continue";
        Diagnostic d =
            diagnostic(codes::BreakOutsideLoop, s->range, "'" + word + "' outside a loop",
                       "'" + word + "' only works inside a 'while' or 'for' loop; remove it");
        d.fixes.push_back(removeStatement(s, "'" + word + ";'"));
        keep(std::move(d));
      }
      return;
    }
    (s->kind == NodeKind::Break ? loops_.back().breaks : loops_.back().continues)
        .push_back(capture(loops_.back().base));
    if (s->kind == NodeKind::Break) {
      loops_.back().breaks.back().path =
          MissingPath::of(s, MissingPath::Kind::Break, 0, loops_.back().node);
    }
    alive_ = false;
    return;
  case NodeKind::Block:
    block(s, depth + 1);
    return;
  case NodeKind::If:
    ifStatement(s, depth);
    return;
  case NodeKind::While:
  case NodeKind::For:
    loop(s, depth);
    return;
  default:
    return;
  }
}

void Analyzer::assign(const Node* target, Value value, bool poisoned) {
  if (!target || target->kind != NodeKind::Name) {
    return;
  }
  const uint32_t var = varId(target->text);
  value.poisoned = value.poisoned || poisoned;
  VarState state;
  state.must = true;
  state.may = true;
  state.value = std::move(value);
  state.lastDefinition = target->range.begin;
  if (!state.value.poisoned) {
    cleanlyDefined_[var] = true; // a broken right side already has its diagnostic
    recordClean(var);
  }
  if (reporting_) {
    VariableInfo& info = model_.variables[var];
    info.type = info.definitions.empty() ? state.value.type : join(info.type, state.value.type);
    info.definitions.push_back(target->range);
    model_.nameTypes.add(target, state.value.type);
    recordFact(var, target->range, state.value.type, true);
  }
  set(var, std::move(state));
}

void Analyzer::ifStatement(const Node* s, size_t depth) {
  const size_t arms = (s->children.size() - (s->hasElse() ? 1 : 0)) / 2;
  // Conditions have no effects: each is evaluated in the state before the if.
  for (size_t i = 0; i < arms; ++i) {
    if (!s->children[2 * i]->hasError()) {
      evaluate(s->children[2 * i]);
    }
  }
  const size_t base = log_.size();
  const CommandState before = ran_;
  std::vector<Delta> paths;
  ++openScopes_;
  for (size_t i = 0; i < arms; ++i) {
    block(s->children[2 * i + 1], depth + 1);
    paths.push_back(capture(base));
    paths.back().path = MissingPath::of(s, MissingPath::Kind::Arm, static_cast<uint32_t>(i));
    rollback(base);
    ran_ = before;
    alive_ = true;
  }
  if (s->hasElse()) {
    block(s->children.back(), depth + 1);
    paths.push_back(capture(base));
    paths.back().path = MissingPath::of(s, MissingPath::Kind::Arm, static_cast<uint32_t>(arms));
    rollback(base);
    ran_ = before;
    alive_ = true;
  } else {
    paths.push_back(
        {{}, before, true, MissingPath::of(s, MissingPath::Kind::NoArm)}); // no arm taken
  }
  --openScopes_;
  joinInto(base, paths, before);
}

void Analyzer::loopBody(const Node* s, size_t depth, const Value& element) {
  if (s->kind == NodeKind::For) {
    assign(s->child(0), element, false);
  }
  block(s->kind == NodeKind::For ? s->child(2) : s->child(1), depth + 1);
}

void Analyzer::loop(const Node* s, size_t depth) {
  const bool isFor = s->kind == NodeKind::For;
  const Node* condition = isFor ? s->child(1) : s->child(0);
  Value element;
  // A for over something broken (an earlier phase's error, or not a sequence): its variable is
  // defined, but with no type and no "unused" warning; the error is said once, on the for line.
  element.poisoned = isFor && condition->hasError();
  if (!condition->hasError()) {
    const Value iterable = evaluate(condition);
    if (isFor) {
      const Type& t = iterable.type;
      element.poisoned = iterable.poisoned;
      if (t.kind == ValueType::List) {
        element.type = t.elementType();
      } else if (t.kind == ValueType::String) {
        element.type = Type::of(ValueType::String);
      } else if (t.kind == ValueType::Tuple || t.kind == ValueType::Position) {
        element.type = Type::of(ValueType::Number);
      } else if (!t.isUnknown()) {
        element.poisoned = true;
        if (reporting_ && !iterable.poisoned) {
          const std::string var = s->child(0) && s->child(0)->kind == NodeKind::Name
                                      ? std::string(s->child(0)->text)
                                      : "i";
          const std::string count =
              condition->kind == NodeKind::Number || condition->kind == NodeKind::Name
                  ? text(condition)
                  : "n";
          report(codes::OperandType, condition->range,
                 "'for' loops over a list, a string or a tuple, got " + t.describe(),
                 t.kind == ValueType::Number
                     ? "RCL has no range(); to repeat " + count + " times count with a " +
                           "variable: '" + var + " = 0;' before the loop, 'while " + var + " < " +
                           count + ":' as its header and '" + var + " = " + var +
                           " + 1;' at the end of its body"
                     : "loop over a list, e.g. 'for o in objs:' after 'objs = get_objects;'");
        }
      }
    }
  }
  const bool endless = !isFor && condition->kind == NodeKind::Bool && condition->number != 0;
  const size_t base = log_.size();
  const CommandState before = ran_;
  const bool wasReporting = reporting_;

  // Pass 1, quiet: one run of the body from the state before the loop.
  if (wasReporting) {
    reporting_ = false;
    loops_.push_back({s, base, {}, {}});
    ++openScopes_;
    loopBody(s, depth, element);
    std::vector<Delta> paths{capture(base)};
    for (Delta& d : loops_.back().continues) {
      paths.push_back(std::move(d));
    }
    loops_.pop_back();
    rollback(base);
    --openScopes_;
    ran_ = before;
    alive_ = true;
    // Zero runs; inside the body, the first run: what lacks a command before the loop lacks it
    // there until the body runs it.
    paths.push_back({{}, before, true, MissingPath::of(s, MissingPath::Kind::FirstRun)});
    joinInto(base, paths, before); // the loop head: before the loop, or after any pass of it
    alive_ = true;
    reporting_ = true;
  }
  // Pass 2: the body from the loop head, reporting.
  const size_t headBase = log_.size();
  const CommandState head = ran_;
  loops_.push_back({s, headBase, {}, {}});
  ++openScopes_;
  loopBody(s, depth, element);
  Loop done = std::move(loops_.back());
  loops_.pop_back();
  rollback(headBase);
  --openScopes_;
  ran_ = head;
  alive_ = true;
  std::vector<Delta> exits;
  if (!endless) {
    // The condition is false (or the list is empty).
    exits.push_back({{}, head, true, MissingPath::of(s, MissingPath::Kind::ZeroRuns)});
  }
  for (Delta& d : done.breaks) {
    exits.push_back(std::move(d));
  }
  if (endless && done.breaks.empty() && reporting_ && warnings_) {
    Diagnostic d = diagnostic(
        codes::EndlessLoop, {s->range.begin, condition->range.end},
        "'while True' has no 'break': the loop never ends and the robot never stops",
        "add a 'break' when the task is done, or loop while a condition holds", Severity::Warning);
    keep(std::move(d));
  }
  joinInto(headBase, exits, head);
}

} // namespace rcl::sema
