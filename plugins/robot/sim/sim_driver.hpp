// robot_driver.sim: the project's arm in the simulated world. The wrist camera
// renders the world from the arm's FK; every motion goes through SafeArm
// (limits, self- and scene collision on the whole path, against the world's
// true geometry); grasps run in the Bullet grasp simulation and what they
// lifted is recorded through the ground-truth interface.
#pragma once

#include "sim_ground_truth.hpp"

#include <bcse/roles/robot_driver.hpp>
#include <bcse/robot/grasp_simulator.hpp>
#include <bcse/robot/safe_arm.hpp>
#include <bcse/world/world.hpp>

#include <memory>
#include <optional>
#include <string>

namespace bcse::robot_sim {

class SimRobotDriver final : public RobotDriver {
 public:
  static StageSpec spec();

  void configure(const Params& params, Context& ctx) override;
  void reset(const EpisodeSpec& episode, Context& ctx) override;

  std::vector<EpisodeSpec> episodes(const std::string& scene, Context& ctx) override;
  Video history(Context& ctx) override;
  RgbdFrame observe(Context& ctx) override;
  std::optional<JointVector> reach_camera(const Pose& T_base_camera, Context& ctx) override;
  bcse::MotionResult move_camera(const Pose& T_base_camera, Context& ctx) override;
  bcse::MotionResult move_joints(const std::vector<JointVector>& path, Context& ctx) override;
  GraspResult grasp(const Grasp& grasp, Context& ctx) override;
  JointVector joints(Context& ctx) override;
  const GroundTruth* ground_truth() const override { return truth_.get(); }

  /// For tests and tools: the episode's world, arm and model.
  world::World& world() { return *world_; }
  robot::SafeArm& arm() { return *arm_; }
  const robot::RobotModel& model() const { return *model_; }

 private:
  JointVector observation_configuration(const std::string& file);
  struct GraspPlan {
    robot::MotionResult pre, approach, lift;
  };
  std::optional<GraspPlan> plan_grasp(const Grasp& g, std::string& reason);
  void allow_holding();
  void sync_checker_scene();
  std::vector<Pose> world_poses() const;

  // configuration
  std::string default_scene_;
  robot::RobotModelPtr model_;
  robot::MotionOptions motion_;
  robot::CollisionCheckerOptions checker_options_;
  robot::GraspSimOptions grasp_options_;
  robot::GripperSpec gripper_;
  JointVector home_;
  double history_speed_ = 1.0;
  bool render_noise_ = true;

  // per episode
  EpisodeSpec episode_;
  std::shared_ptr<world::Scene> scene_;
  std::unique_ptr<world::World> world_;
  std::shared_ptr<robot::CollisionChecker> checker_;
  std::unique_ptr<robot::SafeArm> arm_;
  std::shared_ptr<world::History> history_;
  std::unique_ptr<SimGroundTruth> truth_;
  std::vector<bool> held_;  ///< per scene body: in the gripper
  double clock_ = 0;        ///< stamp of the latest frame
  std::uint64_t frames_rendered_ = 0;
};

}  // namespace bcse::robot_sim
