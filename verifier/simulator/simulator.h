#pragma once
// The simulated robot of the closed loop (`rclc run`): it executes what the verifier proved on
// the world's *truth* map. It moves the robot, reveals the map by ray-casting its LiDAR from
// each pose it passes, reveals hidden objects (visible: false) once in range and in line of
// sight, answers get_objects / get_position / query_user (user_inputs), and keeps the gripper.
//
// It checks every executed motion against the truth map on its own, with the exact sweeps the
// verifier proves motions with (motion/sweep.h), and tells two kinds of truth obstacle apart by
// what the map the motion was proved on (the round's map, or the map an exploration drive was
// planned on) shows at the first contact:
//  - free there: the environment changed (furniture moved into space the robot's map showed
//    free; VeBot's premise, not a verifier bug). The robot stops at the last safe pose short of
//    it, its LiDAR scans there and writes what it sees into the map (the one map update the
//    drives use; should the LiDAR not reach the contact cell, the stop marks that cell, so the
//    next pass cannot plan through it again), the rest of the round is dropped, and the report
//    says where (ExecutionReport::environmentChange). The closed loop re-verifies from there.
//  - occupied, unknown or outside the map there: the verifier passed a motion into what it
//    knew was not free, a soundness bug, counted in collisions() and described, never silently
//    driven through (the robot stops short and the round goes on).

#include "pipeline/compilation.h"
#include "runtime/runtime_data.h"
#include "runtime/verification.h"
#include "world/world.h"

#include <optional>
#include <string>
#include <vector>

namespace rcl::verifier {

struct SweepResult; // motion/sweep.h

/// A motion stopped short of a truth obstacle standing where the robot's map showed free.
struct EnvironmentChange {
  /// The interrupted verified step (its index in VerificationResult::verified), or nullopt
  /// when an exploration drive was stopped.
  std::optional<size_t> step;
  TextRange instruction; // the command whose motion stopped (a step, or the explored one)
  double driven = 0;     // metres driven by that command before the stop
  double turned = 0;     // radians turned by it before the stop
  Point2 obstacle;       // the centre of the first truth cell the motion would have met
  Pose2D stoppedAt;      // the last safe pose, where the robot stands now
  /// Map cells that differ now from the map the motion was proved on: what the LiDAR saw on
  /// the way and at the stop (and the contact cell, should it have seen none of that).
  size_t cellsSeen = 0;
};

struct ExecutionReport {
  size_t stepsExecuted = 0;
  size_t cellsRevealed = 0;
  std::vector<std::string> said;       // what `say` spoke
  std::vector<std::string> collisions; // truth-map collisions: verifier soundness bugs
  std::vector<std::string> revealedObjects;
  std::vector<Pose2D> trajectory; // every pose the robot passed
  /// Set when a motion stopped for a changed environment; nothing after it ran.
  std::optional<EnvironmentChange> environmentChange;
};

class Simulator {
public:
  /// Starts at the world's start state; the SLAM map starts as the world's map, and the LiDAR
  /// scans once from the start pose.
  Simulator(const Compilation& compilation, const World& world);

  /// Executes a verification pass's verified steps, then its exploration steps, then answers
  /// the queries its suspension left pending.
  ExecutionReport execute(const VerificationResult& result);

  /// The runtime data the verifier resumes with: pose, gripper, the SLAM map as revealed,
  /// detected objects, variables, the pending queries' answers.
  RuntimeData runtimeData() const;

  size_t collisions() const { return collisions_; }
  /// Motions stopped short of an obstacle the robot's map showed free (never collisions).
  size_t environmentChanges() const { return environmentChanges_; }
  const Pose2D& pose() const { return pose_; }

private:
  class Robot;
  void executeStep(const VerifiedStep& step, ExecutionReport& report);
  void executeCommand(const Node* command, const std::vector<Pose2D>& path,
                      ExecutionReport& report);
  void driveAlong(const std::vector<Pose2D>& path, ExecutionReport& report);
  void driveTo(const Pose2D& target, ExecutionReport& report);
  /// Sorts a truth-map hit of `sweep`: a changed environment (recorded in the report, the round
  /// halts) or a soundness bug (counted and described: "<motion> hits the truth map at
  /// (x, y)<after>"). True when the motion hit either way.
  bool recordTruthHit(const SweepResult& sweep, const std::string& motion, const std::string& after,
                      ExecutionReport& report);
  /// The stop for a changed environment, once the robot stands at the last safe pose and
  /// scanned there.
  void stopForChangedEnvironment(Point2 obstacle, ExecutionReport& report);
  /// Moves the robot where `sweep` ends on the truth map and scans there.
  void endMotion(const SweepResult& sweep, ExecutionReport& report);
  void moveStraight(double signedDistance, ExecutionReport& report);
  /// True when the turn hit the truth map (and stopped short).
  bool turn(double signedAngle, ExecutionReport& report);
  void reveal(ExecutionReport& report);
  /// Evaluates an expression with every query in it answered by the robot.
  Evaluation evaluateHere(const Node* expression);
  RuntimeValue answer(const Node* query, const QueryResults& inner);
  std::vector<WorldObject> detectedObjects() const;

  const Compilation& compilation_;
  const World& world_;
  Pose2D pose_;
  OccupancyGrid map_;
  std::vector<WorldObject> objects_;
  std::vector<bool> detected_;
  std::optional<std::string> holding_;
  double grip_ = 0;
  size_t nextUserInput_ = 0;
  std::map<std::string, Binding, std::less<>> variables_;
  QueryResults pendingAnswers_;
  size_t collisions_ = 0;
  double sinceScan_ = 0;
  size_t environmentChanges_ = 0;
  /// The map the motions being executed were proved on: the round's map for its verified steps,
  /// the map an exploration drive was planned on for that drive.
  OccupancyGrid provedOn_;
  /// What is executing now, for a stop's report: the step (nullopt: an exploration drive), its
  /// command, and how far that command has moved so far.
  std::optional<size_t> currentStep_;
  TextRange currentInstruction_;
  double driven_ = 0;
  double turned_ = 0;
  std::optional<Point2> pendingStop_; // set by recordTruthHit, handled once the robot stopped
  bool halted_ = false;               // a changed environment stopped this round
};

} // namespace rcl::verifier
