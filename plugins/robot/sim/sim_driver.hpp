// robot_driver.sim: the project's arm in the simulated world. The wrist camera
// renders the world from the arm's FK; every motion is planned through SafeArm
// against what the robot knows (the arm, the table, known furniture, the map it is handed) and
// executed against the world's true geometry, where an unexpected contact
// stops it; grasps run in the Bullet grasp simulation. What was lifted or hit
// is recorded through the ground-truth interface only.
#pragma once

#include "sim_ground_truth.hpp"

#include <bcse/roles/robot_driver.hpp>
#include <bcse/robot/grasp_simulator.hpp>
#include <bcse/robot/map_obstacles.hpp>
#include <bcse/robot/safe_arm.hpp>
#include <bcse/world/world.hpp>

#include <memory>
#include <optional>
#include <set>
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
  std::optional<JointVector> reach_camera(const Pose& T_base_camera, const Map* map, Context& ctx) override;
  bcse::MotionResult move_camera(const Pose& T_base_camera, const Map* map, Context& ctx) override;
  bcse::MotionResult move_joints(const std::vector<JointVector>& path, const Map* map, Context& ctx) override;
  GraspResult grasp(const Grasp& grasp, const Map* map, Context& ctx) override;
  bcse::MotionResult check_grasp(const Grasp& grasp, const Map* map, Context& ctx) override;
  JointVector joints(Context& ctx) override;
  const GroundTruth* ground_truth() const override { return ground_truth_.get(); }

  /// For tests and tools: the episode's world, arm and model.
  world::World& world() { return *world_; }
  robot::SafeArm& arm() { return *arm_; }
  const robot::RobotModel& model() const { return *model_; }
  /// For tests: grasps whose motion was the plan check_grasp had found (not planned again).
  std::size_t grasp_plans_reused() const { return grasp_plans_reused_; }
  /// Camera moves that ran the motion reach_camera planned instead of planning it again.
  std::size_t camera_plans_reused() const { return camera_plans_reused_; }

 private:
  JointVector observation_configuration(const std::string& file);
  struct GraspPlan {
    robot::MotionResult pre, approach, lift;
  };
  std::optional<GraspPlan> plan_grasp(const Grasp& g, const Map* map, std::string& reason);
  /// plan_grasp for the grasp or its half-turn twin; `g` is the one planned.
  std::optional<GraspPlan> plan_either(const Grasp& requested, const Map* map, Grasp& g, std::string& first_reason,
                                       Context& ctx, std::vector<std::string>* logged = nullptr);
  /// What a grasp's plan depends on besides the configuration: the request, the
  /// episode (its scene, held so its address is not reused), the map and its
  /// revision, where the arm is, the space it has swept, what it holds.
  struct GraspPlanKey {
    Pose T_base_grasp = Pose::Identity();
    double width = 0;
    std::shared_ptr<const world::Scene> scene;
    const Map* map = nullptr;
    std::uint64_t revision = 0;
    JointVector start;
    std::size_t swept = 0;
    bool holding = false;
    bool operator==(const GraspPlanKey& o) const {
      return T_base_grasp.matrix() == o.T_base_grasp.matrix() && width == o.width && scene == o.scene &&
             map == o.map && revision == o.revision && start == o.start && swept == o.swept && holding == o.holding;
    }
  };
  GraspPlanKey grasp_plan_key(const Grasp& requested, const Map* map) const;
  /// The last plan check_grasp found (the grasp it planned, its motions and the
  /// debug lines planning logged): grasp() of the same request in the same state
  /// runs it instead of planning the same motion again.
  struct CachedGraspPlan {
    GraspPlanKey key;
    Grasp planned;
    GraspPlan plan;
    std::vector<std::string> log;
  };
  std::optional<CachedGraspPlan> grasp_plan_cache_;
  std::size_t grasp_plans_reused_ = 0;
  /// The last motion reach_camera planned (its key's width: the checker's gripper
  /// value): move_camera to the same pose in the same state runs it.
  struct CachedCameraPlan {
    GraspPlanKey key;
    robot::MotionResult plan;
  };
  GraspPlanKey camera_plan_key(const Pose& T_base_camera, const Map* map) const;
  std::optional<CachedCameraPlan> camera_plan_cache_;
  std::size_t camera_plans_reused_ = 0;
  /// The planning scene: the table, and the map's cells (less those in `ignore`).
  void use_planning_scene(const Map* map, const std::vector<OrientedBox3>& ignore = {});
  /// Planning-checker allowances: the arm's links through unknown map space
  /// (unless the policy says otherwise).
  void apply_allowances();
  /// The map cells a grasp closes on (left out of its approach and lift).
  OrientedBox3 between_fingers(const Grasp& g, const Map& map) const;
  /// Runs a checked plan in the true world; stops at the first unexpected
  /// contact. `gripper_may_touch_objects`: the grasp simulation handles those.
  bcse::MotionResult execute(const robot::MotionResult& plan, bool gripper_may_touch_objects);
  void remember_swept(const std::vector<JointVector>& path);
  /// What the gripper holds after a lift, as the robot knows it (in the grasp
  /// frame `G`): the map's surface between and beyond the fingers, above the
  /// table, with a voxel's margin; without a map, a box from the grasp width.
  OrientedBox3 held_box(const Pose& G, double width, const Map* map) const;
  /// The held box where the gripper is now (planning ignores its own image in the map).
  std::optional<OrientedBox3> held_box_now() const;
  void sync_truth_scene();
  std::vector<Pose> world_poses() const;

  // configuration
  std::string default_scene_;
  robot::RobotModelPtr model_;
  robot::MotionOptions motion_;
  robot::CollisionCheckerOptions checker_options_;
  robot::GraspSimOptions grasp_options_;
  robot::GripperSpec gripper_;
  std::set<std::string> rigid_with_camera_;  ///< links that move with the camera (reach_camera's early end)
  JointVector home_;
  double history_speed_ = 1.0;
  bool render_noise_ = true;
  bool unknown_blocks_arm_ = false;
  double rest_overhang_ = 0.03;  ///< bcse::resting_unknown's overhang; negative: every unknown cell blocks

  // per episode
  EpisodeSpec episode_;
  std::shared_ptr<world::Scene> scene_;
  std::unique_ptr<world::World> world_;
  std::shared_ptr<robot::CollisionChecker> checker_;  ///< planning: what the robot knows
  std::unique_ptr<robot::CollisionChecker> truth_;      ///< execution: the world's true geometry
  robot::CollisionScene known_;                          ///< the table
  struct PlanningKey {
    const Map* map = nullptr;
    std::uint64_t revision = 0;
    std::size_t swept = 0;
    bool ignoring = false;
    bool operator==(const PlanningKey&) const = default;
  };
  std::optional<PlanningKey> planning_key_;
  std::optional<std::pair<PlanningKey, robot::MapObstacleCells>> map_cells_;  ///< the map's blocking cells, by revision
  std::vector<OrientedBox3> swept_;  ///< link boxes the arm has occupied this episode
  JointVector last_swept_;
  bool stopped_ = false;             ///< protective stop after an unexpected contact
  std::unique_ptr<robot::SafeArm> arm_;
  std::shared_ptr<world::History> history_;
  std::unique_ptr<SimGroundTruth> ground_truth_;
  std::vector<bool> held_;  ///< per scene body: in the gripper
  std::optional<OrientedBox3> held_local_;  ///< what the robot knows it holds, in the grasp link's frame
  double table_top_ = 0;                    ///< the known table's top (base z)
  double clock_ = 0;        ///< stamp of the latest frame
  std::uint64_t frames_rendered_ = 0;
};

}  // namespace bcse::robot_sim
