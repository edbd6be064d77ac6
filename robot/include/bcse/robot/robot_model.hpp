// Kinematic model of a serial arm loaded from URDF: joint names and limits,
// forward kinematics of any link, inverse kinematics of any frame on the arm.
#pragma once

#include <bcse/robot/collision_object.hpp>
#include <bcse/types.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace bcse::robot {

/// Which links play which role. Empty names are auto-detected where possible.
struct RobotModelConfig {
  std::string base_link;    ///< FK/IK reference frame; default: the URDF root link
  std::string flange_link = "end_effector_flange_link";
  std::string camera_link = "camera_color_optical_frame";  ///< optional (optical, z forward)
  std::string grasp_link = "grasp_link";  ///< optional; falls back to "end_effector_link"
  std::string gripper_joint;  ///< actuated gripper joint; default: first movable non-arm, non-mimic joint
};

struct JointLimits {
  std::string name;
  double lower = 0, upper = 0;
  double velocity = 0, effort = 0;
};

struct IkOptions {
  double position_tolerance = 1e-4;     ///< metres, verified by FK
  double orientation_tolerance = 1e-3;  ///< radians, verified by FK
  int num_seeds = 24;                   ///< deterministic seeds tried after the caller's seed
  int max_iterations = 150;             ///< per seed (LMA)
  /// Collect up to this many valid solutions and return the one nearest the
  /// caller's seed (1 = first valid one, fastest).
  int solutions_to_compare = 1;
  /// Extra acceptance test, e.g. collision-free; a rejected solution makes the
  /// solver try the next seed.
  std::function<bool(const JointVector&)> accept;
  /// Asked about a solution `accept` rejected: true ends the search there, when
  /// the caller knows that no other solution can pass (a link rigid with the
  /// target frame collides deeper than the tolerances could move it). The
  /// answer is the same as without it: no solution.
  std::function<bool(const JointVector&)> give_up;
};

struct IkResult {
  bool ok = false;
  JointVector q;
  std::string reason;  ///< why it failed, empty on success
  double position_error = 0, orientation_error = 0;
  int seeds_tried = 0;
};

class RobotModel {
 public:
  /// Loads and converts the URDF; throws std::runtime_error with the reason.
  static std::shared_ptr<const RobotModel> load(const std::string& urdf_path, RobotModelConfig config = {});
  ~RobotModel();
  RobotModel(const RobotModel&) = delete;
  RobotModel& operator=(const RobotModel&) = delete;

  const std::string& name() const;
  const std::string& urdf_path() const;
  const std::string& base_link() const;
  const std::string& flange_link() const;
  const std::string& camera_link() const;  ///< empty when the model has no camera
  const std::string& grasp_link() const;   ///< empty when the model has no grasp frame
  bool has_link(const std::string& link) const;
  std::vector<std::string> link_names() const;

  /// The arm joints, in chain order from base to flange.
  size_t dof() const;
  const std::vector<std::string>& joint_names() const;
  const std::vector<JointLimits>& limits() const;
  /// Actuated gripper joint limits (lower = closed); nullopt without a gripper.
  std::optional<JointLimits> gripper_limits() const;
  /// Gripper joint value for a jaw opening (metres); prismatic jaws: width / 2
  /// per finger. Revolute jaws (RH-P12-RN: 0 open, upper closed) are mapped
  /// linearly over a 0.106 m stroke, which is only approximate.
  double gripper_value_for_width(double width) const;
  /// Joint value of the fully open gripper (0 without a gripper).
  double gripper_open_value() const;

  /// Human-readable reason when q has the wrong size, is not finite or leaves
  /// a joint's limits; nullopt when q is valid.
  std::optional<std::string> limit_violation(const JointVector& q) const;
  bool within_limits(const JointVector& q) const { return !limit_violation(q); }
  /// q moved into the limits (wrapping whole turns first, then clamping).
  JointVector clamp_to_limits(const JointVector& q) const;

  /// Pose of `link` in the base frame. `gripper` is the actuated gripper joint
  /// value (mimic joints follow it). Throws on unknown links or wrong q size.
  Pose fk(const JointVector& q, const std::string& link, double gripper = 0) const;
  Pose fk_flange(const JointVector& q) const { return fk(q, flange_link()); }
  Pose fk_camera(const JointVector& q) const { return fk(q, camera_link()); }
  Pose fk_grasp(const JointVector& q) const { return fk(q, grasp_link()); }
  /// Poses of all links, in link_names() order.
  std::vector<Pose> fk_all(const JointVector& q, double gripper = 0) const;

  /// Fixed transform from `link` to the flange frame, e.g. the calibrated
  /// camera-to-flange transform T_flange_camera. Throws when `link` moves
  /// relative to the flange.
  Pose T_flange(const std::string& link) const;

  /// IK of `link` (on or rigidly after the arm chain) to `T_base_link`. `seed`
  /// (usually the current configuration) is tried first; results are within
  /// limits and reproduce the pose by FK within the tolerances.
  IkResult ik(const std::string& link, const Pose& T_base_link, const JointVector& seed,
              const IkOptions& options = {}) const;
  IkResult ik_camera(const Pose& T_base_camera, const JointVector& seed, const IkOptions& o = {}) const {
    return ik(camera_link(), T_base_camera, seed, o);
  }
  IkResult ik_grasp(const Pose& T_base_grasp, const JointVector& seed, const IkOptions& o = {}) const {
    return ik(grasp_link(), T_base_grasp, seed, o);
  }

  /// Collision geometry of every link, poses in the link frame (meshes loaded).
  struct LinkGeometry {
    std::string link;
    std::vector<CollisionObject> shapes;
  };
  const std::vector<LinkGeometry>& collision_geometry() const;
  /// Links joined by a joint, and links rigidly attached to each other
  /// (through fixed joints only): pairs whose contact never depends on q.
  std::vector<std::pair<std::string, std::string>> adjacent_link_pairs() const;
  /// Links that never move (rigidly attached to the base).
  std::vector<std::string> static_links() const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  explicit RobotModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

using RobotModelPtr = std::shared_ptr<const RobotModel>;

/// The project's own OMY-F3M-like arm with gripper and wrist D435i.
std::string default_robot_urdf();

/// Pose difference: translation norm (m) and rotation angle (rad).
double position_distance(const Pose& a, const Pose& b);
double rotation_distance(const Pose& a, const Pose& b);

}  // namespace bcse::robot
