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

MotionResult SafeArm::execute(MotionResult planned) {
  if (!planned.ok) return refuse(planned.reason);
  // A plan made from another start would jump: never execute it.
  for (size_t i = 0; i < q_.size(); ++i) {
    if (planned.path.empty() || std::abs(planned.path.front()[i] - q_[i]) > 1e-9) {
      return refuse("refused: the planned path does not start at the current configuration");
    }
  }
  if (executor_) executor_(planned.path);
  q_ = planned.path.back();
  return planned;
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
  r.path = CollisionChecker::densify(full, options_.path_resolution);
  return r;
}

MotionResult SafeArm::plan_link_from(const JointVector& from, const std::string& link, const Pose& T_base_link) {
  MotionResult r;
  if (link.empty()) {
    r.reason = "refused: the robot has no such frame";
    return r;
  }
  IkOptions ik = options_.ik;
  std::string last_reason;
  // A solution is only accepted when it and the whole path to it are free.
  ik.accept = [&](const JointVector& q) {
    const auto c = checker_->check_path(from, q, options_.path_resolution);
    if (!c.ok) last_reason = c.reason;
    return c.ok;
  };
  const IkResult sol = model_->ik(link, T_base_link, from, ik);
  if (!sol.ok) {
    r.reason = "refused: " + sol.reason + (last_reason.empty() ? "" : "; last rejected path: " + last_reason);
    return r;
  }
  r.ok = true;
  r.path = CollisionChecker::interpolate(from, sol.q, options_.path_resolution);
  return r;
}

MotionResult SafeArm::move_to_joints(const JointVector& goal) { return execute(plan_along({goal})); }
MotionResult SafeArm::move_along(const std::vector<JointVector>& waypoints) { return execute(plan_along(waypoints)); }
MotionResult SafeArm::move_link_to(const std::string& link, const Pose& T) { return execute(plan_link_to(link, T)); }

}  // namespace bcse::robot
