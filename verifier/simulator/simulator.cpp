#include "simulator/simulator.h"

#include "motion/planner.h"
#include "motion/sweep.h"
#include "runtime/command_behaviour.h"
#include "runtime/command_checks.h"
#include "runtime/runtime_diagnostics.h"
#include "simulator/lidar.h"

#include <cmath>
#include <numbers>
#include <span>

namespace rcl::verifier {

namespace {

/// The LiDAR scans again after the robot moved this far or turned this much.
constexpr double kScanEvery = 0.25;    // metres
constexpr double kScanEveryTurn = 0.5; // radians

Pose2D along(const Pose2D& p, double distance) {
  return {p.x + distance * std::cos(p.yaw), p.y + distance * std::sin(p.yaw), p.yaw};
}

/// Query nodes inside an expression, innermost first (so get_position's argument is known).
void collectQueries(const Node* node, std::vector<const Node*>& out) {
  if (node == nullptr) {
    return;
  }
  for (const Node* child : node->children) {
    collectQueries(child, out);
  }
  if (node->kind == NodeKind::Query) {
    out.push_back(node);
  }
}

} // namespace

Simulator::Simulator(const Compilation& compilation, const World& world)
    : compilation_(compilation), world_(world), pose_(world.start), map_(world.map),
      objects_(world.objects) {
  for (const WorldObject& o : objects_) {
    detected_.push_back(o.visible);
  }
  const JointLimits& grip = world.robot.gripper.limits;
  grip_ = std::isfinite(grip.upper) ? grip.upper : 0.0;
  ExecutionReport ignored;
  reveal(ignored);
}

std::vector<WorldObject> Simulator::detectedObjects() const {
  std::vector<WorldObject> out;
  for (size_t i = 0; i < objects_.size(); ++i) {
    if (detected_[i]) {
      out.push_back(objects_[i]);
    }
  }
  return out;
}

RuntimeData Simulator::runtimeData() const {
  RuntimeData data;
  data.pose = pose_;
  data.gripOpening = grip_;
  data.holding = holding_;
  data.map = map_;
  data.objects = detectedObjects();
  data.variables = variables_;
  data.queryResults = pendingAnswers_;
  return data;
}

void Simulator::reveal(ExecutionReport& report) {
  report.cellsRevealed += revealFrom(world_.truth, map_, pose_, world_.robot.lidarRange);
  for (size_t i = 0; i < objects_.size(); ++i) {
    if (detected_[i]) {
      continue;
    }
    const WorldObject& o = objects_[i];
    const double distance = std::hypot(o.x - pose_.x, o.y - pose_.y);
    const double ignore = std::hypot(o.sizeX, o.sizeY) / 2 + 2 * world_.truth.resolution();
    if (distance <= world_.robot.lidarRange &&
        lineOfSight(world_.truth, {pose_.x, pose_.y}, {o.x, o.y}, ignore)) {
      detected_[i] = true;
      report.revealedObjects.push_back(o.name);
    }
  }
  sinceScan_ = 0;
}

/// The simulator as the robot the command entries execute on (runtime/command_behaviour.h).
class Simulator::Robot final : public ExecutingRobot {
public:
  Robot(Simulator& simulator, ExecutionReport& report) : simulator_(simulator), report_(report) {}
  void moveStraight(double signedDistance) override {
    simulator_.moveStraight(signedDistance, report_);
  }
  void turn(double signedRadians) override { simulator_.turn(signedRadians, report_); }
  void followPath(const std::vector<Pose2D>& path) override {
    simulator_.driveAlong(path, report_);
  }
  void say(std::string text) override { report_.said.push_back(std::move(text)); }
  std::vector<WorldObject> detectedObjects() override { return simulator_.detectedObjects(); }
  Pose2D position() override { return simulator_.pose_; }
  std::string nextUserInput() override {
    const std::vector<std::string>& inputs = simulator_.world_.userInputs;
    return simulator_.nextUserInput_ < inputs.size() ? inputs[simulator_.nextUserInput_++] : "";
  }
  ManipulationState manipulation() override {
    return {simulator_.objects_, simulator_.holding_, simulator_.grip_};
  }

private:
  Simulator& simulator_;
  ExecutionReport& report_;
};

RuntimeValue Simulator::answer(const Node* query, const QueryResults& inner) {
  const CommandBehaviour* behaviour =
      findCommandBehaviour(compilation_.commands().at(query->command).name);
  if (behaviour == nullptr || behaviour->answer == nullptr) {
    return RuntimeValue::unknown();
  }
  std::vector<RuntimeValue> args;
  if (!query->children.empty()) {
    RuntimeData data = runtimeData();
    data.queryResults = inner; // the answers to queries inside the arguments
    const EvaluationContext context = evaluationContext(compilation_, data);
    for (const Node* child : query->children) {
      const Evaluation arg = evaluate(child, context);
      args.push_back(arg.known() ? arg.value : RuntimeValue::unknown());
    }
  }
  ExecutionReport nothingToReport; // answering only perceives
  Robot robot(*this, nothingToReport);
  return behaviour->answer(args, robot);
}

Evaluation Simulator::evaluateHere(const Node* expression) {
  std::vector<const Node*> queries;
  collectQueries(expression, queries);
  QueryResults answers;
  for (const Node* q : queries) {
    answers[q->range.begin] = answer(q, answers);
  }
  RuntimeData data = runtimeData();
  data.queryResults = std::move(answers);
  return evaluate(expression, evaluationContext(compilation_, data));
}

// The collision oracle (motion/sweep.h): the same exact sweeps the verifier proves motions
// with, on the truth map, where only occupied cells and the outside are obstacles (an unknown
// truth cell is no wall to hit). A motion the verifier passed on the robot's map therefore hits
// nothing here unless the truth differs from what the robot knew.
namespace {

bool hitsTruth(const SweepResult& sweep) {
  return sweep.verdict == SweepResult::Verdict::Collision ||
         sweep.verdict == SweepResult::Verdict::OutOfMap;
}

} // namespace

bool Simulator::recordTruthHit(const SweepResult& sweep, const std::string& motion,
                               const std::string& after, ExecutionReport& report) {
  if (!hitsTruth(sweep)) {
    return false;
  }
  // What the map the motion was proved on shows at the first contact decides whose fault it
  // is: free there, the world moved; anything else, the verifier passed what it knew blocked.
  const std::optional<Cell> cell = provedOn_.worldToCell(sweep.contact);
  if (sweep.verdict == SweepResult::Verdict::Collision && cell &&
      provedOn_[*cell] == OccupancyGrid::kFree) {
    pendingStop_ = sweep.contact;
    return true;
  }
  ++collisions_;
  report.collisions.push_back(motion + " hits the truth map at " +
                              formatPoint(sweep.contact.x, sweep.contact.y) + after);
  return true;
}

void Simulator::endMotion(const SweepResult& sweep, ExecutionReport& report) {
  // Where the sweep ends: the very pose the verifier predicted for the next command, or the
  // last free pose short of a truth obstacle.
  pose_ = hitsTruth(sweep) ? sweep.lastFree : sweep.end;
  report.trajectory.push_back(pose_);
  reveal(report);
  if (pendingStop_) {
    stopForChangedEnvironment(*pendingStop_, report);
  }
}

void Simulator::stopForChangedEnvironment(Point2 obstacle, ExecutionReport& report) {
  pendingStop_.reset();
  // The scan from the stop normally shows the obstacle (it stands right ahead, well within any
  // LiDAR's range). Should it not reach the contact cell, the stop itself is the news: without
  // the cell the next pass would plan through it again.
  if (const auto cell = map_.worldToCell(obstacle);
      cell && map_[*cell] < OccupancyGrid::kOccupied) {
    map_.set(*cell, world_.truth[*cell]);
    ++report.cellsRevealed;
  }
  // What the motion's scans, on the way and at the stop, changed on the map it was proved on.
  const std::span<const std::int8_t> now = map_.cells();
  const std::span<const std::int8_t> proved = provedOn_.cells();
  size_t seen = 0;
  for (size_t i = 0; i < now.size() && i < proved.size(); ++i) {
    seen += now[i] != proved[i] ? 1 : 0;
  }
  EnvironmentChange change;
  change.step = currentStep_;
  change.instruction = currentInstruction_;
  change.driven = driven_;
  change.turned = turned_;
  change.obstacle = obstacle;
  change.stoppedAt = pose_;
  change.cellsSeen = seen;
  report.environmentChange = change;
  ++environmentChanges_;
  halted_ = true;
}

void Simulator::moveStraight(double signedDistance, ExecutionReport& report) {
  if (halted_) {
    return;
  }
  const Footprint& footprint = world_.robot.paddedFootprint;
  const SweepResult sweep =
      sweepStraight(world_.truth, footprint, pose_, signedDistance, Belief::Optimistic);
  const bool hit = recordTruthHit(sweep, "a motion from " + formatPoint(pose_.x, pose_.y),
                                  " after " + formatMetres(sweep.safeAmount) + " m", report);
  const double travelled = hit ? sweep.safeAmount : std::abs(signedDistance);
  driven_ += travelled;
  // Scan on the way: the LiDAR sees while the robot drives.
  const double sign = signedDistance < 0 ? -1 : 1;
  const Pose2D start = pose_;
  for (double d = kScanEvery; d < travelled; d += kScanEvery) {
    pose_ = along(start, sign * d);
    report.trajectory.push_back(pose_);
    reveal(report);
  }
  endMotion(sweep, report);
}

bool Simulator::turn(double signedAngle, ExecutionReport& report) {
  if (halted_) {
    return true;
  }
  const Footprint& footprint = world_.robot.paddedFootprint;
  const SweepResult sweep =
      sweepRotation(world_.truth, footprint, pose_, signedAngle, Belief::Optimistic);
  const bool hit = recordTruthHit(sweep, "a turn at " + formatPoint(pose_.x, pose_.y), "", report);
  const double amount = hit ? sweep.safeAmount : std::abs(signedAngle);
  turned_ += amount;
  const double sign = signedAngle < 0 ? -1 : 1;
  const double start = pose_.yaw;
  for (double a = kScanEveryTurn; a < amount; a += kScanEveryTurn) {
    pose_.yaw = start + sign * a;
    reveal(report);
  }
  endMotion(sweep, report);
  return hit;
}

void Simulator::driveAlong(const std::vector<Pose2D>& path, ExecutionReport& report) {
  // The planner's motion model (motion/planner.h): consecutive poses share a position (a turn
  // in place) or a yaw (a straight move at that yaw, which may be sideways in a tight spot).
  // Each leg drives to the next position at the current yaw, then turns to the next yaw the
  // shorter way (turnBetween), exactly as the planner proved it.
  if (halted_) {
    return;
  }
  const Footprint& footprint = world_.robot.paddedFootprint;
  for (size_t i = 1; i < path.size(); ++i) {
    const Pose2D& next = path[i];
    const double length = std::hypot(next.x - pose_.x, next.y - pose_.y);
    if (length > 1e-9) {
      const SweepResult sweep =
          sweepSegment(world_.truth, footprint, pose_, {next.x, next.y}, Belief::Optimistic);
      if (recordTruthHit(sweep, "a planned path leg from " + formatPoint(pose_.x, pose_.y), "",
                         report)) {
        driven_ += sweep.safeAmount;
        endMotion(sweep, report);
        return; // the robot stops at the obstacle
      }
      driven_ += length;
      sinceScan_ += length;
      pose_ = Pose2D{next.x, next.y, pose_.yaw};
      report.trajectory.push_back(pose_);
      if (sinceScan_ >= kScanEvery) {
        reveal(report);
      }
    }
    const double delta = turnBetween(pose_.yaw, next.yaw);
    if (std::abs(delta) > 1e-9 && turn(delta, report)) {
      return; // the robot stopped short of the obstacle
    }
    pose_ = next;
  }
  reveal(report);
}

void Simulator::driveTo(const Pose2D& target, ExecutionReport& report) {
  provedOn_ = map_; // the drive is planned on the map as revealed so far
  const PlanResult plan = planPath(map_, world_.robot.paddedFootprint, pose_, target);
  if (plan.verdict == PlanResult::Verdict::Reachable && !plan.path.empty()) {
    driveAlong(plan.path, report);
  }
}

void Simulator::executeCommand(const Node* command, const std::vector<Pose2D>& path,
                               ExecutionReport& report) {
  const CommandInfo& info = compilation_.commands().at(command->command);
  std::vector<RuntimeValue> args;
  for (const Node* arg : command->children) {
    args.push_back(evaluateHere(arg).value);
  }
  const CommandBehaviour* behaviour = findCommandBehaviour(info.name);
  if (behaviour == nullptr || behaviour->execute == nullptr) {
    return; // nothing the simulation tracks (slam, wait, set_end, a robot profile's commands)
  }
  Robot robot(*this, report);
  behaviour->execute(args, path, robot);
}

void Simulator::executeStep(const VerifiedStep& step, ExecutionReport& report) {
  ++report.stepsExecuted;
  if (step.isLoopBinding) {
    variables_[step.bindName] = Binding{step.bindValue, {}};
    return;
  }
  const Node* s = step.statement;
  if (s->kind == NodeKind::Assign) {
    variables_[std::string(s->child(0)->text)] = Binding{evaluateHere(s->child(1)).value, {}};
  } else if (s->kind == NodeKind::Command) {
    executeCommand(s, step.path, report);
  }
}

ExecutionReport Simulator::execute(const VerificationResult& result) {
  ExecutionReport report;
  report.trajectory.push_back(pose_);
  pendingAnswers_.clear();
  halted_ = false;
  provedOn_ = map_; // what the verifier was handed (runtimeData()) and proved the steps on
  for (size_t i = 0; i < result.verified.size() && !halted_; ++i) {
    currentStep_ = i;
    currentInstruction_ = result.verified[i].range;
    driven_ = turned_ = 0;
    executeStep(result.verified[i], report);
  }
  for (size_t i = 0; i < result.explore.size() && !halted_; ++i) {
    currentStep_.reset();
    currentInstruction_ = result.explore[i].instruction;
    driven_ = turned_ = 0;
    driveTo(result.explore[i].target, report);
  }
  if (halted_) {
    return report; // the rest was proved on a map the world no longer matches
  }
  if (result.suspendedAt) {
    for (const Node* query : result.suspendedAt->pendingQueries) {
      pendingAnswers_[query->range.begin] = answer(query, pendingAnswers_);
    }
  }
  return report;
}

} // namespace rcl::verifier
