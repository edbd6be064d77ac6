// The motion layer: every command is checked (limits, self- and scene
// collision along the whole path) before anything moves. A refused command
// changes nothing and says why. This is the project's driver safety rule.
#pragma once

#include <bcse/robot/collision_checker.hpp>
#include <bcse/robot/joint_planner.hpp>
#include <bcse/robot/robot_model.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace bcse::robot {

struct MotionOptions {
  double path_resolution = 0.02;  ///< rad between checked samples
  IkOptions ik;                   ///< accept is set by SafeArm (collision + path check)
  /// When the straight joint path to an IK solution is blocked, plan around
  /// the obstacles (RRT-Connect) for at most this many solutions (0 = never).
  int planner_attempts = 2;
  PlannerOptions planner;
};

struct MotionResult {
  bool ok = false;
  std::string reason;               ///< why it was refused, empty on success
  std::vector<JointVector> waypoints;  ///< the checked polyline, from the start
  std::vector<JointVector> path;       ///< densified waypoints (what the executor receives)
};

/// Sends a checked path to the hardware (or the simulation). It is only ever
/// called with paths that passed every check.
using PathExecutor = std::function<void(const std::vector<JointVector>& path)>;

class SafeArm {
 public:
  SafeArm(RobotModelPtr model, std::shared_ptr<CollisionChecker> checker, JointVector initial,
          PathExecutor executor, MotionOptions options = {});

  const JointVector& joints() const { return q_; }
  const RobotModel& model() const { return *model_; }
  CollisionChecker& checker() { return *checker_; }
  const MotionOptions& options() const { return options_; }

  MotionResult move_to_joints(const JointVector& goal);
  MotionResult move_along(const std::vector<JointVector>& waypoints);
  /// IK for the camera or grasp frame; among the solutions, the first whose
  /// straight joint path from the current configuration is free is used.
  MotionResult move_link_to(const std::string& link, const Pose& T_base_link);
  MotionResult move_camera_to(const Pose& T_base_camera) { return move_link_to(model_->camera_link(), T_base_camera); }
  MotionResult move_grasp_to(const Pose& T_base_grasp) { return move_link_to(model_->grasp_link(), T_base_grasp); }
  /// Plans (IK + checks) without moving; the returned path is what would run.
  MotionResult plan_link_to(const std::string& link, const Pose& T_base_link) { return plan_link_from(q_, link, T_base_link); }
  MotionResult plan_along(const std::vector<JointVector>& waypoints) { return plan_along_from(q_, waypoints); }
  MotionResult plan_camera_to(const Pose& T_base_camera) { return plan_link_to(model_->camera_link(), T_base_camera); }
  /// The same from another start, e.g. to plan a whole grasp before moving.
  MotionResult plan_link_from(const JointVector& from, const std::string& link, const Pose& T_base_link);
  MotionResult plan_along_from(const JointVector& from, const std::vector<JointVector>& waypoints);

  /// Executes a plan made by a plan_* call, after checking it once more
  /// against the current scene; refused when it does not start here.
  MotionResult execute(const MotionResult& plan);

  /// Commands this layer refused, newest last (for logs and tests).
  const std::vector<std::string>& refusals() const { return refusals_; }

 private:
  MotionResult refuse(std::string reason);

  RobotModelPtr model_;
  std::shared_ptr<CollisionChecker> checker_;
  JointVector q_;
  PathExecutor executor_;
  MotionOptions options_;
  std::vector<std::string> refusals_;
};

}  // namespace bcse::robot
