// A necessary condition for inverse kinematics, cheap enough to ask first: can
// any configuration put a link at a pose? (robot/src/reach_bound.cpp)
#pragma once

#include <bcse/robot/robot_model.hpp>

#include <string>

namespace bcse::robot {

/// False only when no configuration within the joint limits puts the link at
/// the pose, so its IK must fail. Without a structure it knows (joint 1
/// perpendicular to parallel joints 2..m, at most three joints after them) it
/// is true everywhere.
struct ReachBound {
  bool valid = false;
  Pose T_link_wrist = Pose::Identity();             ///< the last arm joint's frame in the link's
  Vec3 axis = Vec3::UnitZ(), point = Vec3::Zero();  ///< joint 1's axis and a point on it
  Vec3 planar = Vec3::UnitY();                      ///< the parallel joints' axis at q1 = 0
  double o2x = 0, o2z = 0;    ///< joint 2's origin in joint 1's frame (x = planar x axis, z along axis 1)
  double y_lo = 0, y_hi = 0;  ///< the wrist point's offset along the parallel axis, margin included
  double reach = 0;           ///< its largest distance from joint 2 across that axis, margin included
  static ReachBound of(const RobotModel& model, const std::string& link);
  bool may_reach(const Pose& T_base_link) const;
};

/// The model's bound for a link, computed once per model and link (thread-safe).
const ReachBound& reach_bound(const RobotModel& model, const std::string& link);

/// False only when IK of `link` to `T_base_link` must fail.
inline bool may_reach(const RobotModel& model, const std::string& link, const Pose& T_base_link) {
  return reach_bound(model, link).may_reach(T_base_link);
}

}  // namespace bcse::robot
