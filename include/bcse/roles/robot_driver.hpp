// Robot driver: arm, gripper and wrist camera. The simulated world is one
// driver, a replay of recorded frames another, a real robot a third; the method
// never knows which it talks to.
//
// Knowledge: a driver plans against what a robot knows - its own arm, the table
// it stands at and the map the pipeline hands it (the `map` argument, nullptr
// for none) - never against hidden true geometry. Map cells count as obstacles
// through the shared CollisionPolicy (bcse/collision_policy.hpp; workspace = the
// map's bounds).
//
// Safety rule: a driver never executes a command that leaves joint limits or
// enters a collision it can detect; it refuses and says why (in terms of the arm
// and the map, never of objects it cannot know). What it cannot detect may still
// be hit: then the motion stops at the contact, like a real arm's collision
// detection, `collision` is set, and the arm refuses further motion for the
// rest of the episode (a protective stop). What was hit is ground truth.
#pragma once

#include "bcse/stage.hpp"

#include <optional>

namespace bcse {

class Map;

struct MotionResult {
  bool ok = false;
  std::string reason;      ///< why the command was refused or stopped; empty when ok
  bool collision = false;  ///< the motion ran and stopped at an unexpected contact
};

struct GraspResult {
  bool executed = false;  ///< false when refused before any motion (unreachable, collision)
  bool lifted = false;
  std::string reason;
  bool collision = false;  ///< a motion of the grasp stopped at an unexpected contact
};

class BCSE_API RobotDriver : public Stage {
 public:
  static constexpr const char* role = "robot_driver";
  static std::vector<OpSpec> role_ops();

  /// The episodes a scene file, scene folder or recording offers (one per query).
  /// An empty `scene` means the driver's built-in default.
  virtual std::vector<EpisodeSpec> episodes(const std::string& scene, Context& ctx) = 0;

  /// The event-history video; its last frame is the initial observation.
  virtual Video history(Context& ctx) = 0;
  /// An observation from the camera's current pose.
  virtual RgbdFrame observe(Context& ctx) = 0;
  /// Joint configuration that puts the camera at the pose, if reachable and
  /// collision-free against the arm, the table and `map` (may be nullptr) along
  /// the path from the current configuration (a check only; nothing moves).
  /// View generators call it for many candidates: it must be cheap to fail.
  virtual std::optional<JointVector> reach_camera(const Pose& T_base_camera, const Map* map, Context& ctx) = 0;
  virtual MotionResult move_camera(const Pose& T_base_camera, const Map* map, Context& ctx) = 0;
  virtual MotionResult move_joints(const std::vector<JointVector>& path, const Map* map, Context& ctx) = 0;
  /// Approach, close, lift, hold; planned against `map` (may be nullptr).
  virtual GraspResult grasp(const Grasp& grasp, const Map* map, Context& ctx) = 0;
  /// Whether grasp() would find a feasible plan for the grasp's whole motion
  /// (IK and collision-free paths for pre-grasp, approach and lift) against the
  /// arm, the table and `map`: a check only, nothing moves. Grasp generators
  /// call it in rank order. A driver without planning refuses (the default).
  virtual MotionResult check_grasp(const Grasp& grasp, const Map* map, Context& ctx);
  virtual JointVector joints(Context& ctx) = 0;
  /// Ground truth of the current episode, or nullptr (real robot, replay).
  virtual const GroundTruth* ground_truth() const { return nullptr; }

  void run(std::string_view op, Io& io, Context& ctx) final;
};

}  // namespace bcse
