#include "bcse/robot/safe_arm.hpp"

#include <cmath>
#include <stdexcept>

namespace bcse::robot {

SafeArm::SafeArm(RobotModelPtr model, std::shared_ptr<CollisionChecker> checker, JointVector initial,
                 PathExecutor executor, MotionOptions options)
    : model_(std::move(model)),
      checker_(std::move(checker)),
      q_(std::move(initial)),
      executor_(std::move(executor)),
      options_(std::move(options)) {
  if (!model_ || !checker_) throw std::invalid_argument("SafeArm needs a model and a collision checker");
  if (auto v = model_->limit_violation(q_)) throw std::invalid_argument("initial configuration: " + *v);
}

MotionResult SafeArm::refuse(std::string reason) {
  refusals_.push_back(reason);
  MotionResult r;
  r.reason = std::move(reason);
  return r;
}

MotionResult SafeArm::execute(const MotionResult& planned) {
  if (!planned.ok) return refuse(planned.reason);
  // A plan made from another start would jump: never execute it.
  if (planned.waypoints.empty() || planned.waypoints.front().size() != q_.size()) {
    return refuse("refused: the plan is empty");
  }
  for (size_t i = 0; i < q_.size(); ++i) {
    if (std::abs(planned.waypoints.front()[i] - q_[i]) > 1e-9) {
      return refuse("refused: the planned path does not start at the current configuration");
    }
  }
  // The scene may have changed since planning: check the whole path again.
  const auto check = checker_->check_waypoints(planned.waypoints, options_.path_resolution);
  if (!check.ok) return refuse("refused: " + check.reason);
  MotionResult done = planned;
  done.path = checker_->samples(planned.waypoints, options_.path_resolution);
  if (executor_) executor_(done.path);
  q_ = done.path.back();
  return done;
}

MotionResult SafeArm::plan_along_from(const JointVector& from, const std::vector<JointVector>& waypoints) {
  MotionResult r;
  std::vector<JointVector> full{from};
  full.insert(full.end(), waypoints.begin(), waypoints.end());
  const auto check = checker_->check_waypoints(full, options_.path_resolution);
  if (!check.ok) {
    r.reason = "refused: " + check.reason;
    return r;
  }
  r.ok = true;
  r.waypoints = full;
  r.path = checker_->samples(full, options_.path_resolution);
  return r;
}

MotionResult SafeArm::plan_link_from(const JointVector& from, const std::string& link, const Pose& T_base_link) {
  MotionResult r;
  if (link.empty()) {
    r.reason = "refused: the robot has no such frame";
    return r;
  }
  if (!T_base_link.matrix().allFinite()) {
    r.reason = "refused: the target pose is not finite (NaN or infinite values)";
    return r;
  }
  IkOptions ik = options_.ik;
  // The first IK run starts from `from`: its solution is the natural one, so
  // its rejection is the one worth reporting (later seeds fold the arm).
  std::string first_reason;
  int planner_runs = 0;
  std::vector<std::pair<JointVector, std::vector<JointVector>>> routes;
  // A solution is only accepted with a free route to it: the straight joint
  // path, else (a few times) one planned around the obstacles.
  ik.accept = [&](const JointVector& q) {
    if (const auto c = checker_->check_configuration(q); !c.ok) {
      if (first_reason.empty()) first_reason = c.reason;
      return false;
    }
    const auto straight = checker_->check_path(from, q, options_.path_resolution);
    if (straight.ok) {
      routes.push_back({q, {from, q}});
      return true;
    }
    if (first_reason.empty()) first_reason = "path: " + straight.reason;
    if (planner_runs >= options_.planner_attempts) return false;
    ++planner_runs;
    PlannerOptions po = options_.planner;
    po.resolution = options_.path_resolution;
    const PlanResult plan = plan_joint_path(*checker_, from, q, po);
    if (!plan.ok) return false;
    routes.push_back({q, plan.waypoints});
    return true;
  };
  const IkResult sol = model_->ik(link, T_base_link, from, ik);
  if (!sol.ok) {
    r.reason = "refused: " + sol.reason + (first_reason.empty() ? "" : "; first rejected: " + first_reason);
    return r;
  }
  for (auto& [q, route] : routes) {
    if (q == sol.q) r.waypoints = route;
  }
  r.ok = true;
  r.path = checker_->samples(r.waypoints, options_.path_resolution);
  return r;
}

MotionResult SafeArm::move_to_joints(const JointVector& goal) { return execute(plan_along({goal})); }
MotionResult SafeArm::move_along(const std::vector<JointVector>& waypoints) { return execute(plan_along(waypoints)); }
MotionResult SafeArm::move_link_to(const std::string& link, const Pose& T) { return execute(plan_link_to(link, T)); }

}  // namespace bcse::robot
