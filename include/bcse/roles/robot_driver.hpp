// Robot driver: arm, gripper and wrist camera. The simulated world is one
// driver, a replay of recorded frames another, a real robot a third; the method
// never knows which it talks to.
//
// Safety rule: a driver never executes a command that leaves joint limits or
// enters a collision it can detect; it refuses and says why.
#pragma once

#include "bcse/stage.hpp"

#include <optional>

namespace bcse {

struct MotionResult {
  bool ok = false;
  std::string reason;  ///< why the command was refused or failed; empty when ok
};

struct GraspResult {
  bool executed = false;  ///< false when refused before any motion (unreachable, collision)
  bool lifted = false;
  std::string reason;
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
  /// collision-free (a check only; nothing moves).
  virtual std::optional<JointVector> reach_camera(const Pose& T_base_camera, Context& ctx) = 0;
  virtual MotionResult move_camera(const Pose& T_base_camera, Context& ctx) = 0;
  virtual MotionResult move_joints(const std::vector<JointVector>& path, Context& ctx) = 0;
  /// Approach, close, lift, hold.
  virtual GraspResult grasp(const Grasp& grasp, Context& ctx) = 0;
  virtual JointVector joints(Context& ctx) = 0;
  /// Ground truth of the current episode, or nullptr (real robot, replay).
  virtual const GroundTruth* ground_truth() const { return nullptr; }

  void run(std::string_view op, Io& io, Context& ctx) final;
};

}  // namespace bcse
