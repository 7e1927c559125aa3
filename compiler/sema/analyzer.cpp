#include "sema/analyzer.h"

#include "codegen/python_limits.h"
#include "diagnostics/codes.h"
#include "sema/abstract_value.h"
#include "sema/nesting.h"
#include "support/spelling.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace rcl {

namespace {

constexpr uint32_t kNone = UINT32_MAX;

struct VarState {
  bool must = false; // assigned on every path here
  bool may = false;  // assigned on some path here
  Value value;
  uint32_t lastDefinition = kNone; // byte offset of the last assignment seen on this path
  friend bool operator==(const VarState&, const VarState&) = default;
};

/// What ran on every path (must) and on some path (may), per command index.
struct CommandState {
  uint64_t must = 0;
  uint64_t may = 0;
};

/// The state at the end of one path, as changes from a base state.
struct Delta {
  std::vector<std::pair<uint32_t, VarState>> vars;
  CommandState commands;
  bool alive = true;
};

struct Loop {
  size_t base;               // undo-log position where the loop began
  std::vector<Delta> breaks;
  std::vector<Delta> continues;
};

class Analyzer {
public:
  Analyzer(const SourceText& source, const CommandTable& commands, bool warnings)
      : source_(source), commands_(commands), warnings_(warnings) {
    missingWhy_.resize(commands.all().size());
  }

  SemanticModel run(const Node* program);

private:
  // --- state ---------------------------------------------------------------------------
  uint32_t varId(std::string_view name);
  void set(uint32_t var, VarState state);
  Delta capture(size_t base);
  /// True the first time `var` is seen since the last ++sightings_: capture() and joinInto()
  /// collect each variable once without a set per call.
  bool firstSight(uint32_t var);
  void rollback(size_t base);
  /// `statement` is the if or loop whose paths join: it names the path on which a command
  /// may not run (whyMissing), a text built only when a prerequisite message needs it.
  void joinInto(size_t base, const std::vector<Delta>& paths, const Node* statement);
  std::string whyMissing(const Node* statement) const;
  uint64_t bit(uint16_t command) const { return command < 64 ? 1ULL << command : 0; }

  // --- walking -------------------------------------------------------------------------
  void block(const Node* block, size_t depth);
  void statement(const Node* s, size_t depth);
  void assign(const Node* target, Value value, bool poisoned);
  void command(const Node* c);
  void ifStatement(const Node* s, size_t depth);
  void loop(const Node* s, size_t depth);
  void loopBody(const Node* s, size_t depth, const Value& element);

  // --- expressions ---------------------------------------------------------------------
  Value evaluate(const Node* e);
  Value evaluateDeep(const Node* e);
  Value evaluateNode(const Node* e, std::span<const Value> operands);
  Value name(const Node* e);
  Value binary(const Node* e, const Value& lhs, const Value& rhs);
  void checkArgument(const Node* c, const CommandInfo& info, size_t index, const Node* arg,
                     const Value& value);
  void checkRange(const Node* where, const CommandInfo& info, const CommandArg& arg, double value,
                  bool literal);

  /// A diagnostic not yet kept, for callers that add fix-its or related places before keep().
  Diagnostic diagnostic(std::string_view code, TextRange range, std::string message,
                        std::string hint, Severity severity = Severity::Error) const;
  /// Into the cap (kMaxSemanticDiagnostics), unless this is a quiet pass.
  void keep(Diagnostic d);
  void report(std::string_view code, TextRange range, std::string message, std::string hint,
              Severity severity = Severity::Error);
  /// The names assigned anywhere, sorted: the did-you-mean candidates, built once.
  const std::vector<std::string>& assignedNames();
  std::string text(const Node* n) const { return std::string(source_.slice(n->range)); }
  uint32_t line(uint32_t offset) const { return source_.lineColumn(offset).line; }

  const SourceText& source_;
  const CommandTable& commands_;
  bool warnings_;
  SemanticModel model_;
  DiagnosticCap kept_{kMaxSemanticDiagnostics};

  struct WorkItem {
    const Node* node;
    bool expanded;
  };
  std::vector<WorkItem> workStack_; // evaluateDeep()'s, kept between expressions
  std::vector<Value> valueStack_;
  /// Levels evaluate() recurses before handing the rest to evaluateDeep(): far below what any
  /// stack holds, far above what real expressions nest.
  static constexpr size_t kRecursiveEvaluationDepth = 64;
  size_t evaluationDepth_ = 0;
  ValueStore store_;

  std::unordered_map<std::string_view, uint32_t> ids_;
  std::vector<VarState> vars_;
  std::vector<std::pair<uint32_t, VarState>> log_;
  std::vector<uint32_t> seen_; // per variable: the sightings_ count it was last seen at
  uint32_t sightings_ = 0;
  size_t openScopes_ = 0; // arms and loop bodies being analysed, which roll the log back
  CommandState ran_;
  std::vector<std::string> missingWhy_; // per command: a path on which it does not run
  std::unordered_set<std::string_view> assignedAnywhere_;
  std::vector<std::string> assignedNames_; // sorted, built on the first undeclared use
  bool assignedNamesBuilt_ = false;
  size_t spellingBudget_ = kMaxSpellingComparisons; // did-you-mean comparisons left
  std::vector<bool> cleanlyDefined_; // assigned by a statement without errors
  std::unordered_set<std::string_view> readAnywhere_;
  std::vector<Loop> loops_;
  bool alive_ = true;
  bool reporting_ = true;
};

// --- state ---------------------------------------------------------------------------------

uint32_t Analyzer::varId(std::string_view name) {
  auto [it, inserted] = ids_.emplace(name, static_cast<uint32_t>(vars_.size()));
  if (inserted) {
    vars_.emplace_back();
    cleanlyDefined_.push_back(false);
    model_.variables.push_back({name, {}, {}, Type::unknown()});
  }
  return it->second;
}

void Analyzer::set(uint32_t var, VarState state) {
  // Only an open arm or loop body is ever rolled back. Outside them an undo entry would live to
  // the end: 120 bytes per top-level assignment, 120 MB for a million lines.
  if (openScopes_ > 0) {
    log_.emplace_back(var, vars_[var]);
  }
  vars_[var] = std::move(state);
}

bool Analyzer::firstSight(uint32_t var) {
  if (seen_.size() < vars_.size()) {
    seen_.resize(vars_.size(), 0);
  }
  if (seen_[var] == sightings_) {
    return false;
  }
  seen_[var] = sightings_;
  return true;
}

Delta Analyzer::capture(size_t base) {
  Delta d;
  ++sightings_;
  for (size_t i = base; i < log_.size(); ++i) {
    const uint32_t var = log_[i].first;
    if (firstSight(var)) {
      d.vars.emplace_back(var, vars_[var]);
    }
  }
  d.commands = ran_;
  d.alive = alive_;
  return d;
}

void Analyzer::rollback(size_t base) {
  while (log_.size() > base) {
    vars_[log_.back().first] = std::move(log_.back().second);
    log_.pop_back();
  }
}

std::string Analyzer::whyMissing(const Node* s) const {
  const std::string line = std::to_string(this->line(s->range.begin));
  if (s->kind == NodeKind::If) {
    const size_t arms = (s->children.size() - (s->hasElse() ? 1 : 0)) / 2;
    const bool several = s->hasElse() || arms > 1;
    return "when " + std::string(several ? "some branch" : "the condition") +
           " of the 'if' on line " + line + (several ? " is taken" : " is false");
  }
  return "when the " + std::string(s->kind == NodeKind::For ? "'for'" : "'while'") +
         " loop on line " + line + " runs zero times";
}

void Analyzer::joinInto(size_t base, const std::vector<Delta>& paths, const Node* statement) {
  // The current state is the base (everything after `base` rolled back). Join the live paths.
  std::vector<const Delta*> live;
  for (const Delta& d : paths) {
    if (d.alive) {
      live.push_back(&d);
    }
  }
  if (live.empty()) {
    alive_ = false;
    return;
  }
  alive_ = true;
  std::vector<uint32_t> touched;
  ++sightings_;
  for (const Delta* d : live) {
    for (const auto& [var, _] : d->vars) {
      if (firstSight(var)) {
        touched.push_back(var);
      }
    }
  }
  (void)base;
  for (uint32_t var : touched) {
    VarState joined;
    bool first = true;
    for (const Delta* d : live) {
      const VarState* s = &vars_[var];
      for (const auto& [v, state] : d->vars) {
        if (v == var) {
          s = &state;
          break;
        }
      }
      if (first) {
        joined = *s;
        first = false;
        continue;
      }
      joined.must = joined.must && s->must;
      if (joined.may && s->may) {
        joined.value = join(joined.value, s->value, store_);
      } else if (s->may) {
        joined.value = s->value;
      }
      joined.may = joined.may || s->may;
      if (s->lastDefinition != kNone) {
        joined.lastDefinition = s->lastDefinition;
      }
    }
    if (!(joined == vars_[var])) {
      set(var, std::move(joined));
    }
  }
  CommandState out{~0ULL, 0};
  for (const Delta* d : live) {
    out.must &= d->commands.must;
    out.may |= d->commands.may;
  }
  for (size_t c = 0; c < missingWhy_.size() && c < 64; ++c) {
    if ((out.may & bit(static_cast<uint16_t>(c))) && !(out.must & bit(static_cast<uint16_t>(c))) &&
        missingWhy_[c].empty()) {
      missingWhy_[c] = whyMissing(statement);
    }
  }
  ran_ = out;
}

// --- statements ------------------------------------------------------------------------------

void Analyzer::block(const Node* b, size_t depth) {
  if (depth > static_cast<size_t>(kMaxBlockDepth)) {
    return; // checkNesting reported it (M009); nothing deeper is analysed
  }
  bool reportedHere = false;
  for (const Node* s : b->children) {
    if (!alive_) {
      if (!reportedHere && reporting_ && warnings_) {
        Diagnostic d =
            diagnostic(codes::UnreachableStatement, s->range,
                       "this statement can never run: the code before it always leaves this block",
                       "remove it, or move it before the 'break', 'continue' or endless loop",
                       Severity::Warning);
        d.unnecessary = true;
        keep(std::move(d));
      }
      reportedHere = true;
      continue;
    }
    statement(s, depth);
  }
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
        report(codes::BreakOutsideLoop, s->range, "'" + word + "' outside a loop",
               "'" + word + "' only works inside a 'while' or 'for' loop; remove it");
      }
      return;
    }
    (s->kind == NodeKind::Break ? loops_.back().breaks : loops_.back().continues)
        .push_back(capture(loops_.back().base));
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
  }
  if (reporting_) {
    VariableInfo& info = model_.variables[var];
    info.type = info.definitions.empty() ? state.value.type : join(info.type, state.value.type);
    info.definitions.push_back(target->range);
    model_.nameTypes.add(target, state.value.type);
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
    rollback(base);
    ran_ = before;
    alive_ = true;
  }
  if (s->hasElse()) {
    block(s->children.back(), depth + 1);
    paths.push_back(capture(base));
    rollback(base);
    ran_ = before;
    alive_ = true;
  } else {
    paths.push_back({{}, before, true}); // no arm taken
  }
  --openScopes_;
  joinInto(base, paths, s);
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
  if (!condition->hasError()) {
    const Value iterable = evaluate(condition);
    if (isFor) {
      const Type& t = iterable.type;
      if (t.kind == ValueType::List) {
        element.type = t.elementType();
      } else if (t.kind == ValueType::String) {
        element.type = Type::of(ValueType::String);
      } else if (t.kind == ValueType::Tuple || t.kind == ValueType::Position) {
        element.type = Type::of(ValueType::Number);
      } else if (!t.isUnknown() && reporting_) {
        report(codes::OperandType, condition->range,
               "'for' needs a list to loop over, got " + t.describe(),
               "loop over a list, e.g. 'for item in objs:' with objs = get_objects;");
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
    loops_.push_back({base, {}, {}});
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
    paths.push_back({{}, before, true}); // zero runs
    joinInto(base, paths, s); // the loop head: before the loop, or after any pass of it
    alive_ = true;
    reporting_ = true;
  }
  // Pass 2: the body from the loop head, reporting.
  const size_t headBase = log_.size();
  const CommandState head = ran_;
  loops_.push_back({headBase, {}, {}});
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
    exits.push_back({{}, head, true}); // the condition is false (or the list is empty)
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
  joinInto(headBase, exits, s);
}

// --- commands --------------------------------------------------------------------------------

void Analyzer::command(const Node* c) {
  const CommandInfo& info = commands_.at(c->command);
  if (!c->hasError()) {
    if (info.shape == CommandShape::Pose && c->children.size() == 1) {
      checkArgument(c, info, kNone, c->children[0], evaluate(c->children[0]));
    } else {
      for (size_t i = 0; i < c->children.size() && i < info.args.size(); ++i) {
        checkArgument(c, info, i, c->children[i], evaluate(c->children[i]));
      }
    }
  }
  // Prerequisites, even for a statement with errors: its place in the order still counts.
  for (const std::string& prerequisite : info.prerequisites) {
    const auto index = commands_.indexOf(prerequisite);
    if (!index || (ran_.must & bit(*index))) {
      continue;
    }
    if (reporting_ && !c->hasError()) {
      const bool somePaths = (ran_.may & bit(*index)) != 0;
      std::string message;
      std::string hint;
      if (somePaths) {
        const std::string& why = missingWhy_[*index];
        message = "'" + prerequisite + "' may not have run on every path to this " + info.name +
                  (why.empty() ? "" : ": it does not run " + why);
        hint = "run '" + prerequisite + "' before the branch, so it runs on every path";
      } else {
        message = info.name + " needs '" + prerequisite + "' to run first";
        hint = prerequisite == "slam" ? "add 'slam;' before the first goto or approach"
                                      : "add '" + prerequisite + "' before this " + info.name;
      }
      Diagnostic d = diagnostic(codes::MissingPrerequisite, c->range, message, hint);
      // The fix: insert the prerequisite on its own line before this command.
      const uint32_t lineStart = source_.lineStart(source_.lineOf(c->range.begin));
      const std::string indent(source_.slice({lineStart, c->range.begin}));
      const bool onlySpaces = indent.find_first_not_of(" \t") == std::string::npos;
      const CommandInfo* pre = commands_.find(prerequisite);
      if (onlySpaces && pre && pre->shape == CommandShape::Bare) {
        d.fixes.push_back({"Insert '" + prerequisite + ";' before this " + info.name,
                           {c->range.begin, c->range.begin},
                           prerequisite + ";\n" + indent});
      }
      keep(std::move(d));
    }
    // From here on the analysis assumes it holds: one report per path.
    ran_.must |= bit(*index);
    ran_.may |= bit(*index);
  }
  ran_.must |= bit(c->command);
  ran_.may |= bit(c->command);
}

void Analyzer::checkArgument(const Node* c, const CommandInfo& info, size_t index, const Node* arg,
                             const Value& value) {
  if (value.poisoned || value.type.isUnknown()) {
    return;
  }
  if (index == kNone) {
    // goto p / set_end p: one value holding the three numbers.
    std::string names;
    for (size_t i = 0; i < info.args.size(); ++i) {
      names += (i ? ", " : "") + info.args[i].name;
    }
    if (!value.type.holdsThreeNumbers()) {
      report(codes::ArgumentType, arg->range,
             info.name + " takes 3 numbers (" + names + ") or one position, got " +
                 value.type.describe(),
             "write '" + info.name + " " + names + ";', e.g. '" + info.example + "'");
      return;
    }
    for (size_t i = 0; i < value.elements.size() && i < info.args.size(); ++i) {
      if (value.elements[i]) {
        const Node* element = arg->kind == NodeKind::Tuple ? arg->child(i) : arg;
        checkRange(element, info, info.args[i], *value.elements[i],
                   arg->kind == NodeKind::Tuple && element->kind == NodeKind::Number);
      }
    }
    return;
  }
  const CommandArg& expected = info.args[index];
  const bool ok = expected.type == ValueType::Any || value.type.kind == expected.type;
  if (!ok) {
    std::string hint;
    if (expected.type == ValueType::String) {
      hint = "write the " + expected.name + "'s name in quotes, e.g. '" + info.example + "'";
    } else if (value.type.kind == ValueType::Tuple && info.args.size() == 1) {
      hint = info.name + " takes one number: write '" + info.example + "'";
    } else {
      hint = "write '" + info.example + "'";
    }
    report(codes::ArgumentType, arg->range,
           info.name + " takes " + Type::of(expected.type).describe() + " (" + expected.name +
               "), got " + value.type.describe(),
           hint);
    return;
  }
  if (value.number && expected.range.bounded()) {
    checkRange(arg, info, expected, *value.number, arg->kind == NodeKind::Number);
  }
}

void Analyzer::checkRange(const Node* where, const CommandInfo& info, const CommandArg& arg,
                          double value, bool literal) {
  if (!arg.range.bounded() || arg.range.contains(value)) {
    return;
  }
  if (!reporting_) {
    return; // a quiet pass: nothing to report, nothing to attach a fix to
  }
  // -0.3 is written as a literal too.
  literal = literal || (where->kind == NodeKind::Unary && where->child(0)->kind == NodeKind::Number);
  Diagnostic d =
      diagnostic(codes::ArgumentRange, where->range,
                 info.name + " needs " + arg.range.describe(arg.name) +
                     (arg.unit.empty() ? "" : " (" + arg.unit + ")") + ", got " +
                     formatNumber(value) + (literal ? "" : " (the value of '" + text(where) + "')"),
                 "use a " + arg.name + " in that range" +
                     (arg.range.minExclusive && arg.range.min && *arg.range.min == 0 && value <= 0
                          ? std::string("; a negative ") + arg.name + " is not allowed"
                          : std::string()));
  // A literal can be clamped into range when the bound it crossed is inclusive.
  if (literal) {
    std::optional<double> clamped;
    if (arg.range.max && value > *arg.range.max && !arg.range.maxExclusive) {
      clamped = *arg.range.max;
    } else if (arg.range.min && value < *arg.range.min && !arg.range.minExclusive) {
      clamped = *arg.range.min;
    }
    if (clamped) {
      d.fixes.push_back(
          {"Change to " + formatNumber(*clamped), where->range, formatNumber(*clamped)});
    }
  }
  keep(std::move(d));
}

// --- expressions -----------------------------------------------------------------------------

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
  }
  if (state.must) {
    return state.value;
  }
  if (reporting_) {
    const std::string n(e->text);
    if (!assignedAnywhere_.count(e->text)) {
      std::optional<std::string> guess;
      const std::vector<std::string>& candidates = assignedNames();
      if (candidates.size() <= spellingBudget_) {
        spellingBudget_ -= candidates.size();
        guess = closestMatch(n, candidates);
      }
      if (guess) {
        // The misspelling is a use of the variable it stands for: no "unused" warning there.
        readAnywhere_.insert(*assignedAnywhere_.find(*guess));
      }
      Diagnostic d = diagnostic(
          codes::UndeclaredVariable, e->range,
          "undeclared variable '" + n + "'" + (guess ? "; did you mean '" + *guess + "'?" : ""),
          guess ? "use '" + *guess + "', or assign '" + n + "' before this line"
                : "assign it before this line, e.g. '" + n + " = 0;'");
      if (guess) {
        d.fixes.push_back({"Change to '" + *guess + "'", e->range, *guess});
      }
      keep(std::move(d));
    } else if (state.may) {
      Diagnostic d = diagnostic(
          codes::MaybeUndefined, e->range,
          "'" + n + "' may be undefined here: it is not assigned on every path to this line",
          "assign '" + n + "' before the 'if' or loop that sets it, or in every branch");
      if (state.lastDefinition != kNone) {
        d.related.push_back(
            {{state.lastDefinition, state.lastDefinition + static_cast<uint32_t>(n.size())},
             "'" + n + "' is assigned here"});
      }
      keep(std::move(d));
    } else {
      report(codes::MaybeUndefined, e->range,
             "'" + n + "' is used before it is assigned",
             "move the assignment to '" + n + "' above this line");
    }
  }
  Value v;
  v.poisoned = true;
  return v;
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
               "a tuple holds numbers, but element " + std::to_string(i + 1) + " is " + t.describe(),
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
  case NodeKind::Unary: {
    const Value& v = operands[0];
    if (e->op == Op::Not) {
      out.type = Type::of(ValueType::Bool);
      if (v.boolean) {
        out.boolean = !*v.boolean;
      }
      return out;
    }
    if (!v.type.isUnknown() && v.type.kind != ValueType::Number) {
      if (reporting_ && !v.poisoned) {
        report(codes::OperandType, e->range,
               "'" + std::string(toString(e->op)) + "' needs a number, got " + v.type.describe(), "");
      }
      out.poisoned = true;
      return out;
    }
    out.type = Type::of(ValueType::Number);
    if (v.number) {
      out.number = e->op == Op::Neg ? -*v.number : *v.number;
    }
    return out;
  }
  case NodeKind::Binary:
    return binary(e, operands[0], operands[1]);
  case NodeKind::Index: {
    const Value& base = operands[0];
    const Value& index = operands[1];
    if (!index.type.isUnknown() && index.type.kind != ValueType::Number) {
      if (reporting_ && !index.poisoned) {
        report(codes::OperandType, e->child(1)->range,
               "an index must be a number, got " + index.type.describe(), "write e.g. p[0]");
      }
      out.poisoned = true;
      return out;
    }
    switch (base.type.kind) {
    case ValueType::String:
      out.type = Type::of(ValueType::String);
      break;
    case ValueType::List:
      out.type = base.type.elementType();
      break;
    case ValueType::Tuple:
    case ValueType::Position: {
      out.type = Type::of(ValueType::Number);
      const size_t length = base.type.kind == ValueType::Position ? 3 : base.type.length;
      if (index.number) {
        const double i = *index.number;
        if (i != std::floor(i) || i < -static_cast<double>(length) || i >= static_cast<double>(length)) {
          if (reporting_) {
            report(codes::OperandType, e->child(1)->range,
                   "index " + formatNumber(i) + " is out of range for " + base.type.describe() +
                       " (valid: 0 to " + std::to_string(length - 1) + ")",
                   "");
          }
          out.poisoned = true;
        } else if (base.type.kind == ValueType::Tuple) {
          const size_t at = static_cast<size_t>(i < 0 ? i + static_cast<double>(length) : i);
          if (at < base.elements.size()) {
            out.number = base.elements[at];
          }
        }
      }
      break;
    }
    case ValueType::Unknown:
      break;
    default:
      if (reporting_ && !base.poisoned) {
        report(codes::OperandType, e->child(0)->range,
               "cannot index " + base.type.describe() + ": only strings, lists, tuples and positions have elements",
               "");
      }
      out.poisoned = true;
      break;
    }
    return out;
  }
  case NodeKind::Query: {
    const CommandInfo& info = commands_.at(e->command);
    out.type = info.result == ValueType::List ? Type::list(ValueType::String) : Type::of(info.result);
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

Value Analyzer::binary(const Node* e, const Value& lhs, const Value& rhs) {
  Value out;
  out.poisoned = lhs.poisoned || rhs.poisoned;
  const Type& a = lhs.type;
  const Type& b = rhs.type;
  const bool unknown = a.isUnknown() || b.isUnknown();
  const std::string op(toString(e->op));
  auto mismatch = [&](const std::string& message, const std::string& hint) {
    if (reporting_ && !out.poisoned) {
      report(codes::OperandType, e->range, message, hint);
    }
    out.poisoned = true;
    out.type = Type::unknown();
    return out;
  };
  const bool numbers = a.kind == ValueType::Number && b.kind == ValueType::Number;
  switch (e->op) {
  case Op::Add:
    if (unknown) {
      out.type = a.isUnknown() ? (b.kind == ValueType::Number || b.kind == ValueType::String ? b : Type::unknown()) : a;
      if (!(out.type.kind == ValueType::Number || out.type.kind == ValueType::String)) {
        out.type = Type::unknown();
      }
      return out;
    }
    if (numbers) {
      out.type = a;
      if (lhs.number && rhs.number) {
        out.number = *lhs.number + *rhs.number;
      }
      return out;
    }
    if (a.kind == ValueType::String && b.kind == ValueType::String) {
      out.type = a;
      if (lhs.string && rhs.string &&
          lhs.string->size() + rhs.string->size() <= kMaxConstantStringBytes) {
        out.string = store_.keep(std::string(*lhs.string) + std::string(*rhs.string));
      }
      return out;
    }
    return mismatch("cannot add " + a.describe() + " and " + b.describe() +
                        ": '+' adds two numbers or joins two strings",
                    a.kind == ValueType::String || b.kind == ValueType::String
                        ? "RCL cannot turn a number into text; say the parts separately, e.g. say \"count:\"; say n;"
                        : "");
  case Op::Sub:
  case Op::Mul:
  case Op::Div:
  case Op::Mod: {
    if (!unknown && !numbers) {
      return mismatch("'" + op + "' needs two numbers, got " + a.describe() + " and " + b.describe(), "");
    }
    out.type = Type::of(ValueType::Number);
    if ((e->op == Op::Div || e->op == Op::Mod) && rhs.number && *rhs.number == 0) {
      if (reporting_) {
        report(codes::DivisionByZero, e->range,
               std::string(e->op == Op::Div ? "division" : "remainder") + " by zero: '" +
                   text(e->child(1)) + "' is always 0",
               "divide by a value that is never 0");
      }
      out.poisoned = true;
      return out;
    }
    if (lhs.number && rhs.number) {
      const double x = *lhs.number;
      const double y = *rhs.number;
      out.number = e->op == Op::Sub ? x - y
                   : e->op == Op::Mul ? x * y
                   : e->op == Op::Div ? x / y
                                      : x - y * std::floor(x / y); // Python's %
    }
    return out;
  }
  case Op::Lt:
  case Op::Le:
  case Op::Gt:
  case Op::Ge:
    if (!unknown && !numbers) {
      return mismatch("'" + op + "' compares two numbers, got " + a.describe() + " and " + b.describe(),
                      "compare strings with '==' or '!='");
    }
    out.type = Type::of(ValueType::Bool);
    if (lhs.number && rhs.number) {
      const double x = *lhs.number;
      const double y = *rhs.number;
      out.boolean = e->op == Op::Lt ? x < y : e->op == Op::Le ? x <= y : e->op == Op::Gt ? x > y : x >= y;
    }
    return out;
  case Op::Eq:
  case Op::Ne:
    out.type = Type::of(ValueType::Bool);
    if (lhs.isConstant() && rhs.isConstant()) {
      const bool equal = lhs.number == rhs.number && lhs.string == rhs.string && lhs.boolean == rhs.boolean;
      out.boolean = e->op == Op::Eq ? equal : !equal;
    }
    return out;
  case Op::In:
  case Op::NotIn:
    out.type = Type::of(ValueType::Bool);
    if (!b.isUnknown() && b.kind != ValueType::List && b.kind != ValueType::String) {
      return mismatch("'" + op + "' needs a list or a string on its right, got " + b.describe(),
                      "check against a list, e.g. 'if \"cup\" in objs:' with objs = get_objects;");
    }
    if (!a.isUnknown() && a.kind != ValueType::String) {
      return mismatch("'" + op + "' looks for a string, got " + a.describe(),
                      "write the name in quotes, e.g. 'if \"cup\" in objs:'");
    }
    return out;
  case Op::And:
  case Op::Or:
    out.type = a == b ? a : Type::unknown();
    return out;
  default:
    return out;
  }
}

Diagnostic Analyzer::diagnostic(std::string_view code, TextRange range, std::string message,
                                std::string hint, Severity severity) const {
  return makeDiagnostic(Phase::Semantic, severity, code, range, std::move(message),
                        std::move(hint));
}

void Analyzer::keep(Diagnostic d) {
  if (reporting_) {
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

SemanticModel Analyzer::run(const Node* program) {
  if (!program) {
    return std::move(model_);
  }
  // Names assigned anywhere (a use of anything else is "undeclared") and names read anywhere,
  // even in statements with errors or that never run (so no "unused" warning echoes an error).
  std::vector<const Node*> work{program};
  while (!work.empty()) {
    const Node* n = work.back();
    work.pop_back();
    const bool defines = n->kind == NodeKind::Assign || n->kind == NodeKind::For;
    if (defines && n->child(0) && n->child(0)->kind == NodeKind::Name) {
      assignedAnywhere_.insert(n->child(0)->text);
    }
    if (n->kind == NodeKind::Name) {
      readAnywhere_.insert(n->text);
    }
    for (size_t i = defines ? 1 : 0; i < n->children.size(); ++i) {
      work.push_back(n->children[i]);
    }
  }
  checkNesting(program, kept_);
  block(program, 0);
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
  model_.diagnostics = kept_.take();
  model_.omitted = kept_.omitted();
  return std::move(model_);
}

} // namespace

const Type* NameTypes::find(const Node* name) const {
  if (name == nullptr) {
    return nullptr;
  }
  const uint32_t offset = name->range.begin;
  // The last entry at this offset, as a map's last write would be (there is only one).
  const auto it = std::upper_bound(entries_.begin(), entries_.end(), offset,
                                   [](uint32_t o, const Entry& e) { return o < e.offset; });
  return it != entries_.begin() && std::prev(it)->offset == offset ? &std::prev(it)->type
                                                                    : nullptr;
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
  return Analyzer(source, commands, warnings).run(program);
}

} // namespace rcl
