// The observation pose: where the wrist camera watches the person's history.
// `reach_observation_pose` is the one check the driver and `bcse scene check`
// share (IK of the camera frame, limits, an optional collision test); the
// search finds a reachable pose for scene authors and the generator. Nothing
// here changes a scene's pose behind its back.
#pragma once

#include <bcse/robot/robot_model.hpp>

#include <functional>
#include <optional>
#include <string>

namespace bcse::robot {

/// The IK seed used for the observation pose (an elbow-up pose over the table).
JointVector observation_home();

/// Camera pose at `eye` looking at `target`, image upright (optical frame: z
/// forward, x right, y down; the same convention as the scene files' look_at).
Pose camera_look_at(const Vec3& eye, const Vec3& target);

/// IK of the camera frame at exactly `T_base_camera`, seeded from `home`;
/// `accept` (e.g. collision-free against what the driver knows) may reject
/// solutions. The reason says how far the best attempt stayed from the pose.
IkResult reach_observation_pose(const RobotModel& model, const Pose& T_base_camera, const JointVector& home,
                                const std::function<bool(const JointVector&)>& accept = {});

struct ObservationSearchOptions {
  JointVector home = observation_home();
  std::function<bool(const JointVector&)> accept;  ///< extra test of a solution (collision-free)
  double step = 0.025;     ///< m between candidate eye positions
  double margin = 0.04;    ///< m the camera must be able to move along every axis (not on the reach rim)
  int max_steps = 10;      ///< search radius in steps
};

struct ObservationPose {
  Vec3 eye = Vec3::Zero();
  Vec3 target = Vec3::Zero();
  Pose T_base_camera = Pose::Identity();
  JointVector q;
  double moved = 0;  ///< m from the wanted eye
};

/// The nearest eye to `eye` (on a `step` grid, up to `max_steps` away) whose
/// camera, looking at `target`, the arm reaches with room to move `margin` along
/// each axis. nullopt when none is found.
std::optional<ObservationPose> find_observation_pose(const RobotModel& model, const Vec3& eye, const Vec3& target,
                                                     const ObservationSearchOptions& options = {});

}  // namespace bcse::robot
