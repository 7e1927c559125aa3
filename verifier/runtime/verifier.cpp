#include "runtime/verifier.h"

#include "runtime/command_checks.h"
#include "runtime/runtime_diagnostics.h"
#include "support/enum_names.h"

#include <algorithm>
#include <stdexcept>

namespace rcl::verifier {

std::string_view toString(VerificationStatus status) {
  static constexpr std::string_view kNames[] = {"complete", "suspended", "error"};
  return enumName<VerificationStatus::Error>(status, kNames);
}

std::string_view toString(Suspension::Reason reason) {
  static constexpr std::string_view kNames[] = {"needs-value", "explore", "step-limit",
                                                "undecided"};
  return enumName<Suspension::Reason::Undecided>(reason, kNames);
}

namespace {

/// Where a `for` loop is in its list: the list was evaluated once by its ForInit instruction.
struct LoopState {
  RuntimeValue list;
  size_t next = 0;
};

} // namespace

/// The program point Algorithm 1 is at: node N, the index of its next instruction, and the
/// state of the loops being unrolled. Kept between passes so resume() goes on from here.
struct RuntimeVerifier::Cursor {
  uint32_t node = 0;
  size_t index = 0;
  bool finished = false;
  VerificationStatus finalStatus = VerificationStatus::Complete;
  std::unordered_map<uint32_t, LoopState> loops; // by ForHead node id
};

RuntimeVerifier::RuntimeVerifier(const Compilation& compilation, const World& world,
                                 VerifyOptions options)
    : compilation_(compilation), world_(world), options_(std::move(options)),
      cursor_(std::make_unique<Cursor>()) {}

void RuntimeVerifier::throwIfCancelled() const {
  if (options_.stop.stop_requested()) {
    throw VerificationCancelled();
  }
}

RuntimeVerifier::~RuntimeVerifier() = default;

bool RuntimeVerifier::finished() const {
  return cursor_->finished;
}

VerificationResult RuntimeVerifier::verify(RuntimeData data) {
  *cursor_ = Cursor{};
  cursor_->node = compilation_.cfg().entry();
  return walk(std::move(data));
}

VerificationResult RuntimeVerifier::resume(RuntimeData data) {
  if (cursor_->finished) {
    VerificationResult result;
    result.status = cursor_->finalStatus;
    result.state = std::move(data);
    return result;
  }
  return walk(std::move(data));
}

VerificationResult RuntimeVerifier::resumeFrom(size_t step, RuntimeData data) {
  const auto at = std::find_if(commandCursors_.begin(), commandCursors_.end(),
                               [step](const auto& entry) { return entry.first == step; });
  if (at == commandCursors_.end()) {
    throw std::invalid_argument("resumeFrom: step " + std::to_string(step) +
                                " is no verified command of the last pass");
  }
  *cursor_ = at->second;
  return walk(std::move(data));
}

namespace {

/// The ForHead node a ForInit instruction's loop starts at: the Next successor of its block.
uint32_t forHeadOf(const ControlFlowGraph& cfg, uint32_t block) {
  return cfg.successor(block, EdgeLabel::Next);
}

void suspend(VerificationResult& result, Suspension::Reason reason, TextRange range,
             std::string message, const Node* pendingQuery) {
  result.status = VerificationStatus::Suspended;
  Suspension s;
  s.reason = reason;
  s.range = range;
  s.message = std::move(message);
  if (pendingQuery != nullptr) {
    s.pendingQueries.push_back(pendingQuery);
  }
  result.suspendedAt = std::move(s);
}

} // namespace

VerificationResult RuntimeVerifier::walk(RuntimeData data) {
  const ControlFlowGraph& cfg = compilation_.cfg();
  const SourceText& source = compilation_.source();
  Cursor& at = *cursor_;
  commandCursors_.clear();
  VerificationResult result;
  result.state = std::move(data);
  RuntimeData& d = result.state;

  auto stop = [&](VerificationStatus status) {
    at.finished = true;
    at.finalStatus = status;
    result.status = status;
  };

  if (compilation_.hasErrors()) {
    stop(VerificationStatus::Error);
    return result; // the caller reports the compile errors; nothing here is meaningful
  }

  size_t steps = 0; // verified instructions
  size_t tests = 0; // branch conditions evaluated
  while (true) {
    if (at.node == cfg.exit()) {
      stop(VerificationStatus::Complete);
      return result;
    }
    const CfgNode& node = cfg.node(at.node);
    switch (node.kind) {
    case CfgNodeKind::Entry:
    case CfgNodeKind::Exit:
      at.node = cfg.successor(at.node, EdgeLabel::Next);
      at.index = 0;
      continue;

    case CfgNodeKind::Block: {
      throwIfCancelled();
      const Instruction* instruction = cfg.instructionAt(at.node, at.index);
      if (instruction == nullptr) {
        at.node = cfg.successor(at.node, EdgeLabel::Next);
        at.index = 0;
        continue;
      }
      if (steps >= kMaxSteps) {
        suspend(result, Suspension::Reason::StepLimit, instruction->range(),
                "verification stopped after " + std::to_string(kMaxSteps) +
                    " steps (a loop that may not end); run the verified part and resume",
                nullptr);
        return result;
      }
      const Node* statement = instruction->node;
      const EvaluationContext context = evaluationContext(compilation_, d);

      if (instruction->kind == Instruction::ForInit) {
        Evaluation list = evaluate(statement->child(1), context);
        if (list.error) {
          result.diagnostics.push_back(evaluationErrorDiagnostic(source, *list.error, d));
          stop(VerificationStatus::Error);
          return result;
        }
        if (!list.known()) {
          suspend(result, Suspension::Reason::NeedsValue, statement->child(1)->range,
                  "the loop needs its list: " + list.unknownBecause, list.pendingQuery);
          return result;
        }
        if (!list.value.isSequence() && !list.value.isString()) {
          result.diagnostics.push_back(evaluationErrorDiagnostic(
              source,
              EvaluationError{statement->child(1)->range,
                              "'for' needs a list to go through, but the value is " +
                                  list.value.describe(),
                              {},
                              std::nullopt},
              d));
          stop(VerificationStatus::Error);
          return result;
        }
        if (list.value.isString()) { // Python iterates a string's characters
          std::vector<RuntimeValue> chars;
          for (char c : list.value.asString()) {
            chars.push_back(RuntimeValue::string(std::string(1, c)));
          }
          list.value = RuntimeValue::list(std::move(chars));
        }
        at.loops[forHeadOf(cfg, at.node)] = LoopState{std::move(list.value), 0};
        d.queryResults.clear();
        ++at.index;
        continue;
      }

      switch (statement->kind) {
      case NodeKind::Pass:
        result.verified.push_back(VerifiedStep{statement, false, {}, {}, statement->range, {}, {}});
        break;
      case NodeKind::Assign: {
        Evaluation value = evaluate(statement->child(1), context);
        if (value.error) {
          result.diagnostics.push_back(evaluationErrorDiagnostic(source, *value.error, d));
          stop(VerificationStatus::Error);
          return result;
        }
        Binding binding;
        binding.value = value.value;
        if (!value.known()) {
          binding.unknownOrigin = value.pendingQuery != nullptr
                                      ? describeOrigin(value.pendingQuery, context)
                                      : std::string();
        }
        d.variables[std::string(statement->child(0)->text)] = std::move(binding);
        result.verified.push_back(VerifiedStep{statement, false, {}, {}, statement->range, {}, {}});
        break;
      }
      case NodeKind::Command: {
        SearchBudget budget(options_.stop, options_.search);
        CheckOutcome outcome = checkCommand(compilation_, world_, statement, d, budget);
        throwIfCancelled(); // a planner stopped by the cancellation gives no verdict

        switch (outcome.verdict) {
        case CheckOutcome::Verdict::Verified:
          commandCursors_.emplace_back(result.verified.size(), at); // still before the command
          result.verified.push_back(VerifiedStep{statement,
                                                 false,
                                                 {},
                                                 {},
                                                 statement->range,
                                                 std::move(outcome.path),
                                                 outcome.clearance});
          break;
        case CheckOutcome::Verdict::NeedsValue:
          suspend(result, Suspension::Reason::NeedsValue, statement->range,
                  std::move(outcome.reason), outcome.pendingQuery);
          return result;
        case CheckOutcome::Verdict::Explore:
          if (outcome.explore) {
            result.explore.push_back(*outcome.explore);
          }
          suspend(result, Suspension::Reason::Explore, statement->range, std::move(outcome.reason),
                  nullptr);
          result.diagnostics.push_back(suspensionNote(source, *result.suspendedAt));
          return result;
        case CheckOutcome::Verdict::Undecided:
          // Not verified and not refuted: verification stops before the command, saying why.
          suspend(result, Suspension::Reason::Undecided, statement->range,
                  std::move(outcome.reason), nullptr);
          result.diagnostics.push_back(std::move(*outcome.error));
          return result;
        case CheckOutcome::Verdict::Error:
          result.diagnostics.push_back(std::move(*outcome.error));
          result.errorAt = outcome.errorAt;
          stop(VerificationStatus::Error);
          return result;
        }
        break;
      }
      default:
        break; // Break/Continue are edges, not instructions
      }
      d.queryResults.clear();
      ++steps;
      ++at.index;
      continue;
    }

    case CfgNodeKind::Branch: {
      throwIfCancelled();
      if (++tests > 4 * kMaxSteps) { // a loop that verifies nothing, e.g. `while True: continue`
        suspend(result, Suspension::Reason::StepLimit, node.range,
                "verification stopped: this loop runs without end", nullptr);
        return result;
      }
      const EvaluationContext context = evaluationContext(compilation_, d);
      Evaluation condition = evaluate(node.condition, context);
      if (condition.error) {
        result.diagnostics.push_back(evaluationErrorDiagnostic(source, *condition.error, d));
        stop(VerificationStatus::Error);
        return result;
      }
      if (!condition.known()) {
        suspend(result, Suspension::Reason::NeedsValue, node.condition->range,
                "the condition needs a value only the robot can give: " + condition.unknownBecause,
                condition.pendingQuery);
        result.diagnostics.push_back(suspensionNote(source, *result.suspendedAt));
        return result;
      }
      d.queryResults.clear();
      at.node =
          cfg.successor(at.node, condition.value.truthy() ? EdgeLabel::True : EdgeLabel::False);
      at.index = 0;
      continue;
    }

    case CfgNodeKind::ForHead: {
      auto loop = at.loops.find(at.node);
      if (loop == at.loops.end() || loop->second.next >= loop->second.list.elements().size()) {
        if (loop != at.loops.end()) {
          at.loops.erase(loop);
        }
        at.node = cfg.successor(at.node, EdgeLabel::False);
        at.index = 0;
        continue;
      }
      const Node* variable = node.statement->child(0);
      RuntimeValue element = loop->second.list.elements()[loop->second.next++];
      d.variables[std::string(variable->text)] = Binding{element, {}};
      TextRange header{node.statement->range.begin, node.statement->child(1)->range.end};
      result.verified.push_back(
          VerifiedStep{node.statement, true, std::string(variable->text), element, header, {}, {}});
      at.node = cfg.successor(at.node, EdgeLabel::True);
      at.index = 0;
      continue;
    }
    }
  }
}

VerificationResult verifyProgram(const Compilation& compilation, const World& world,
                                 const VerifyOptions& options) {
  RuntimeVerifier verifier(compilation, world, options);
  return verifier.verify(initialRuntimeData(world));
}

} // namespace rcl::verifier
