// The simulated driver end to end on the built-in default scene.
#include "sim_driver.hpp"
#include "true_geometry_map.hpp"

#include <bcse/framework/data_dir.hpp>
#include <bcse/world/ground_truth.hpp>

#include <bcse/testing.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

using namespace bcse;
using bcse::robot_sim::SimRobotDriver;

namespace {

const std::string kScene = std::string(BCSE_ROBOT_SIM_TEST_SCENES) + "/within_reach.yaml";

bcse::testing::StageHarness make_driver(const std::string& scene = kScene,
                                        std::map<std::string, std::string> more = {}) {
  // Fast settings: no depth noise, the person moves three times faster.
  std::map<std::string, std::string> p{
      {"scene", scene}, {"render_noise", "false"}, {"history_speed", "3.0"}, {"scene_padding", "0.002"}};
  p.insert(more.begin(), more.end());
  return bcse::testing::StageHarness::of<SimRobotDriver>(p);
}

SimRobotDriver& driver(bcse::testing::StageHarness& h) { return static_cast<SimRobotDriver&>(h.stage()); }

/// A top-down grasp on the outermost capsule of the mug's handle: the fingers
/// straddle the handle (closing along the body y axis, across the loop's plane).
Grasp handle_grasp(SimRobotDriver& d, const std::string& mug) {
  const auto& scene = d.world().scene();
  const int i = scene.find(mug);
  const auto& body = scene.bodies[static_cast<size_t>(i)];
  const Pose T = d.world().pose(i);
  Vec3 c_body = Vec3::Zero();
  double best = -1;
  for (const auto& part : body.parts) {
    if (part.name != "handle") continue;
    for (const auto& p : part.primitives) {
      if (p.local.translation().x() > best) {
        best = p.local.translation().x();
        c_body = p.local.translation();
      }
    }
  }
  const Vec3 z(0, 0, -1);
  const Vec3 y = T.linear().col(1);
  Grasp g;
  g.T_base_grasp.linear() << y.cross(z), y, z;
  g.T_base_grasp.translation() = T * c_body;
  g.T_base_grasp.translation().z() = std::max(g.T_base_grasp.translation().z(), 0.04);  // fingertips clear the table
  g.width = 0.04;
  return g;
}

Grasp top_down(const Vec3& p, double width, double yaw = 0) {
  Grasp g;
  g.T_base_grasp.linear() = (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitX())).toRotationMatrix();
  g.T_base_grasp.translation() = p;
  g.width = width;
  return g;
}

}  // namespace

TEST(RobotSimDriver, EpisodesListTheScenesQueries) {
  auto h = make_driver();
  const auto eps = driver(h).episodes("", h.context());
  ASSERT_EQ(eps.size(), 2u);
  EXPECT_EQ(eps[0].query, "q_handle");
  EXPECT_EQ(eps[1].query, "q_block");
  EXPECT_EQ(eps[0].scene, kScene);
  EXPECT_FALSE(eps[0].instruction.empty());
}

TEST(RobotSimDriver, HistoryComesFromTheHeldObservationPose) {
  auto h = make_driver();
  auto& d = driver(h);
  const Video v = d.history(h.context());
  ASSERT_FALSE(v.frames.empty());
  const JointVector q = d.joints(h.context());
  EXPECT_TRUE(d.model().within_limits(q));
  EXPECT_TRUE(d.arm().checker().check_configuration(q).ok);
  const Pose T = d.model().fk_camera(q);
  EXPECT_LT(robot::position_distance(T, d.world().scene().T_base_camera), 1e-4);
  for (const auto& f : v.frames) EXPECT_TRUE(f->T_base_camera.isApprox(T));
  ASSERT_NE(d.ground_truth(), nullptr);
  EXPECT_EQ(d.ground_truth()->target(), "mug.handle");
  EXPECT_TRUE(d.ground_truth()->instance_mask(v.frames.back()->stamp));
}

TEST(RobotSimDriver, ObservesFromTheArmAndMovesOnlyWhenSafe) {
  auto h = make_driver();
  auto& d = driver(h);
  const JointVector q0 = d.joints(h.context());
  const RgbdFrame f0 = d.observe(h.context());
  EXPECT_GT(f0.stamp, 0);
  EXPECT_TRUE(d.ground_truth()->instance_mask(f0.stamp));
  int valid = 0;
  for (float z : f0.depth.data) valid += z > 0;
  EXPECT_GT(valid, f0.depth.width * f0.depth.height / 2);

  // Into the table: refused, nothing moved.
  Pose inside = f0.T_base_camera;
  inside.translation() = Vec3(0.5, 0.0, -0.03);
  const auto refused = d.move_camera(inside, nullptr, h.context());
  EXPECT_FALSE(refused.ok);
  EXPECT_FALSE(refused.reason.empty());
  EXPECT_EQ(d.joints(h.context()), q0);

  // Outside limits: refused with the joint named.
  JointVector bad = q0;
  bad[2] = 7.0;
  const auto limits = d.move_joints({bad}, nullptr, h.context());
  EXPECT_FALSE(limits.ok);
  EXPECT_NE(limits.reason.find("joint3"), std::string::npos) << limits.reason;

  // 6 cm to the side, same orientation: reachable, moved, and the view follows.
  Pose side = f0.T_base_camera;
  side.translation() += Vec3(0.0, 0.06, 0.0);
  ASSERT_TRUE(d.reach_camera(side, nullptr, h.context()));
  const auto moved = d.move_camera(side, nullptr, h.context());
  ASSERT_TRUE(moved.ok) << moved.reason;
  EXPECT_EQ(d.camera_plans_reused(), 1u);  // the motion reach_camera planned
  const RgbdFrame f1 = d.observe(h.context());
  EXPECT_LT(robot::position_distance(f1.T_base_camera, side), 1e-4);
  EXPECT_GT(f1.stamp, f0.stamp);
}

TEST(RobotSimDriver, GraspsTheMugByItsHandleAndRecordsThePart) {
  auto h = make_driver();
  auto& d = driver(h);
  const Grasp g = handle_grasp(d, "mug");
  const GraspResult r = d.grasp(g, nullptr, h.context());
  ASSERT_TRUE(r.executed) << r.reason;
  EXPECT_TRUE(r.lifted) << r.reason;
  EXPECT_EQ(d.ground_truth()->grasped(), "mug.handle");
  EXPECT_EQ(r.reason.find("mug"), std::string::npos) << "the method must not learn names: " << r.reason;
  // The mug is now in the gripper, above the table.
  EXPECT_GT(d.world().pose(d.world().scene().find("mug")).translation().z(), 0.1);
}

TEST(RobotSimDriver, GraspOnAirIsExecutedButLiftsNothing) {
  auto h = make_driver();
  auto& d = driver(h);
  const Grasp g = top_down({0.3, 0.0, 0.08}, 0.06);  // empty table between the objects
  const GraspResult r = d.grasp(g, nullptr, h.context());
  ASSERT_TRUE(r.executed) << r.reason;
  EXPECT_FALSE(r.lifted);
  EXPECT_NE(r.reason.find("closed on air"), std::string::npos) << r.reason;
  EXPECT_EQ(d.ground_truth()->grasped(), "");
}

TEST(RobotSimDriver, GraspIntoTheTableIsRefusedBeforeMoving) {
  auto h = make_driver();
  auto& d = driver(h);
  const JointVector q0 = d.joints(h.context());
  const Grasp g = top_down({0.3, 0.0, 0.0}, 0.06);  // fingertips 26 mm into the table
  const GraspResult r = d.grasp(g, nullptr, h.context());
  EXPECT_FALSE(r.executed);
  EXPECT_NE(r.reason.find("table"), std::string::npos) << r.reason;
  EXPECT_EQ(d.joints(h.context()), q0);
}

TEST(RobotSimDriver, GraspsTheMovedBlockFromAbove) {
  auto h = make_driver();
  auto& d = driver(h);
  const int i = d.world().scene().find("block");
  const Pose T = d.world().pose(i);
  EXPECT_NEAR(T.translation().x(), 0.34, 0.02);  // where the person put it
  const double yaw = std::atan2(T.linear()(1, 0), T.linear()(0, 0));
  const GraspResult r = d.grasp(top_down({T.translation().x(), T.translation().y(), 0.04}, 0.08, yaw), nullptr, h.context());
  ASSERT_TRUE(r.executed) << r.reason;
  EXPECT_TRUE(r.lifted) << r.reason;
  EXPECT_EQ(d.ground_truth()->grasped(), "block");
}

TEST(RobotSimDriver, DefaultSceneLoadsWithAReachableObservationPose) {
  auto h = make_driver("");
  auto& d = driver(h);
  const auto eps = d.episodes("", h.context());
  ASSERT_GE(eps.size(), 2u);
  EXPECT_EQ(eps[0].query, "q_handle");
  const JointVector q = d.joints(h.context());
  EXPECT_TRUE(d.arm().checker().check_configuration(q).ok);
  // Against the file itself, not the copy the driver holds: the arm holds the pose as written.
  const auto file = bcse::world::load_scene(bcse::data_file("scenes/default.yaml"));
  EXPECT_LT(robot::position_distance(d.model().fk_camera(q), file.T_base_camera), 1e-4);
  EXPECT_LT(robot::rotation_distance(d.model().fk_camera(q), file.T_base_camera), 1e-3);
  EXPECT_FALSE(d.history(h.context()).frames.empty());
}

// ---- knowledge boundaries: the driver plans against what a robot knows and
// executes in the true world.

namespace {

const std::string kHidden = std::string(BCSE_ROBOT_SIM_TEST_SCENES) + "/hidden_obstacle.yaml";

struct PathWithObstacle {
  Pose goal;
  JointVector q_goal;
};

/// A camera move the arm can make, with the pillar moved (in the true world only)
/// to where the gripper's palm passes halfway along its straight joint path.
std::optional<PathWithObstacle> block_a_camera_move(SimRobotDriver& d, Context& ctx) {
  const JointVector q0 = d.joints(ctx);
  const Pose T0 = d.model().fk_camera(q0);
  auto palm = [&](const JointVector& q) { return Vec3(d.model().fk(q, "gripper_base").translation()); };
  for (const double dy : {-0.3, 0.3, -0.2, 0.2})
    for (const double dz : {-0.1, 0.0}) {
      Pose goal = T0;
      goal.translation() += Vec3(0.0, dy, dz);
      const auto q1 = d.reach_camera(goal, nullptr, ctx);
      if (!q1) continue;
      JointVector mid(q0.size());
      for (size_t i = 0; i < q0.size(); ++i) mid[i] = 0.5 * (q0[i] + (*q1)[i]);
      // Far from both ends, so that the arm starts free and stops on the way.
      if ((palm(mid) - palm(q0)).norm() < 0.12 || (palm(mid) - palm(*q1)).norm() < 0.12) continue;
      Pose T = Pose::Identity();
      T.translation() = palm(mid);
      // Both ends clear of the pillar as a 1 cm map shows it (a voxel larger), with room to spare.
      auto& c = d.arm().checker();
      c.add_object({"probe", T, robot::CollisionShape::box(Vec3::Constant(0.05 + 0.03))});
      const bool ends_free = c.check_configuration(q0).ok && c.check_configuration(*q1).ok;
      c.remove_object("probe");
      if (!ends_free) continue;
      d.world().physics().set_pose(d.world().scene().find("pillar"), T);
      return PathWithObstacle{goal, *q1};
    }
  return std::nullopt;
}

OrientedBox3 box_of(SimRobotDriver& d, const std::string& body) {
  const int i = d.world().scene().find(body);
  return world::part_box(d.world().scene().bodies[size_t(i)], -1, d.world().pose(i));
}

/// True geometry as a 1 cm map over the table: the pillar and the objects.
robot_sim::testing::TrueGeometryMap true_map(SimRobotDriver& d) {
  OrientedBox3 bounds;  // the arm's workspace in front of it, up to 0.75 m
  bounds.center = Vec3(0.45, 0.0, 0.35);
  bounds.extents = Vec3(0.9, 1.2, 0.8);
  std::vector<OrientedBox3> solids;
  for (const auto& b : d.world().scene().bodies)
    if (b.kind != world::BodyKind::Table) solids.push_back(box_of(d, b.name));
  return robot_sim::testing::TrueGeometryMap(bounds, 0.01, solids);
}

}  // namespace

TEST(RobotSimDriver, HiddenObstacleIsNotPlannedAroundAndStopsTheArmOnContact) {
  auto h = make_driver(kHidden);
  auto& d = driver(h);
  const JointVector q0 = d.joints(h.context());
  const auto blocked = block_a_camera_move(d, h.context());
  ASSERT_TRUE(blocked) << "no reachable camera move to block";
  // The robot cannot know the pillar: planning still succeeds.
  const auto planned = d.reach_camera(blocked->goal, nullptr, h.context());
  ASSERT_TRUE(planned);
  EXPECT_EQ(*planned, blocked->q_goal);

  const auto r = d.move_camera(blocked->goal, nullptr, h.context());
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.collision) << r.reason;
  EXPECT_NE(r.reason.find("unexpected contact"), std::string::npos) << r.reason;
  EXPECT_EQ(r.reason.find("pillar"), std::string::npos) << "the method must not learn names: " << r.reason;
  // It ran up to the contact and stopped there.
  const JointVector q = d.joints(h.context());
  EXPECT_NE(q, q0);
  EXPECT_NE(q, blocked->q_goal);
  // What was hit is ground truth.
  EXPECT_NE(d.ground_truth()->collided().find("with pillar"), std::string::npos) << d.ground_truth()->collided();
  // Protective stop: nothing moves any more this episode.
  const auto again = d.move_camera(d.model().fk_camera(q0), nullptr, h.context());
  EXPECT_FALSE(again.ok);
  EXPECT_NE(again.reason.find("protective stop"), std::string::npos) << again.reason;
  EXPECT_EQ(d.joints(h.context()), q);
  EXPECT_FALSE(d.reach_camera(blocked->goal, nullptr, h.context()));

  // The next episode starts afresh.
  h.reset();
  EXPECT_TRUE(d.ground_truth()->collided().empty());
  EXPECT_TRUE(d.reach_camera(blocked->goal, nullptr, h.context()));
}

TEST(RobotSimDriver, MapThatHoldsTheObstacleIsPlannedAround) {
  // Planning around an obstacle takes the planner a few tries.
  auto h = make_driver(kHidden, {{"planner_attempts", "3"}, {"planner_iterations", "3000"}});
  auto& d = driver(h);
  const auto blocked = block_a_camera_move(d, h.context());
  ASSERT_TRUE(blocked);
  const auto map = true_map(d);
  ASSERT_TRUE(map.bounds().contains(box_of(d, "pillar").center));
  const auto r = d.move_camera(blocked->goal, &map, h.context());
  EXPECT_FALSE(r.collision) << r.reason;
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_LT(robot::position_distance(d.model().fk_camera(d.joints(h.context())), blocked->goal), 1e-4);
  EXPECT_TRUE(d.ground_truth()->collided().empty()) << d.ground_truth()->collided();
}

TEST(RobotSimDriver, RefusalsSpeakOfTheArmAndTheMap) {
  auto h = make_driver(kHidden);
  auto& d = driver(h);
  const auto map = true_map(d);
  const JointVector q0 = d.joints(h.context());
  // A grasp whose fingers would close inside the block: the map says occupied.
  const OrientedBox3 block = box_of(d, "block");
  const GraspResult g = d.grasp(top_down(block.center + Vec3(0.03, 0, 0), 0.02), &map, h.context());
  EXPECT_FALSE(g.executed);
  EXPECT_EQ(g.reason.find("block "), std::string::npos) << g.reason;
  EXPECT_EQ(d.joints(h.context()), q0);
  // A camera pose inside the pillar: refused for the arm's reasons, the pillar unnamed.
  Pose into_pillar = Pose::Identity();
  into_pillar.linear() = d.model().fk_camera(q0).linear();
  into_pillar.translation() = box_of(d, "pillar").center;
  const auto m = d.move_camera(into_pillar, &map, h.context());
  EXPECT_FALSE(m.ok);
  EXPECT_FALSE(m.collision);
  EXPECT_NE(m.reason.find("occupied map space"), std::string::npos) << m.reason;
  EXPECT_EQ(m.reason.find("pillar"), std::string::npos) << m.reason;
}

TEST(RobotSimDriver, KnownFurnitureIsPlannedAgainstWithoutAMapAndUnnamed) {
  // Two equal posts: the one the scene declares known is in the planning scene
  // like the table; the other only a map could show.
  auto h = make_driver(std::string(BCSE_ROBOT_SIM_TEST_SCENES) + "/known_furniture.yaml");
  auto& d = driver(h);
  const JointVector q0 = d.joints(h.context());
  const auto camera_in = [&](const std::string& post) {
    Pose T = d.model().fk_camera(q0);
    T.translation() = box_of(d, post).center;
    return T;
  };
  EXPECT_TRUE(d.reach_camera(camera_in("post_unknown"), nullptr, h.context()))
      << "the robot cannot know the unmarked post: planning into it succeeds";
  EXPECT_FALSE(d.reach_camera(camera_in("post_known"), nullptr, h.context()));
  const auto m = d.move_camera(camera_in("post_known"), nullptr, h.context());
  EXPECT_FALSE(m.ok);
  EXPECT_FALSE(m.collision) << "refused while planning, not stopped by a contact: " << m.reason;
  EXPECT_NE(m.reason.find("known furniture"), std::string::npos) << m.reason;
  EXPECT_EQ(m.reason.find("post"), std::string::npos) << "the method must not learn names: " << m.reason;
  EXPECT_EQ(d.joints(h.context()), q0);
}

// ---- the driver's door and what it holds

TEST(RobotSimDriver, NonFinitePosesAndGraspsAreRefused) {
  auto h = make_driver();
  auto& d = driver(h);
  const JointVector q0 = d.joints(h.context());
  Pose nan_pose = d.model().fk_camera(q0);
  nan_pose.translation().y() = std::nan("");
  EXPECT_FALSE(d.reach_camera(nan_pose, nullptr, h.context()));
  const auto m = d.move_camera(nan_pose, nullptr, h.context());
  EXPECT_FALSE(m.ok);
  EXPECT_NE(m.reason.find("not finite"), std::string::npos) << m.reason;
  Pose skew = d.model().fk_camera(q0);
  skew.linear() *= 2.0;  // not a rotation
  EXPECT_FALSE(d.move_camera(skew, nullptr, h.context()).ok);
  Grasp g = top_down({0.3, 0.0, 0.08}, 0.06);
  g.T_base_grasp.translation().z() = std::numeric_limits<double>::infinity();
  const GraspResult r = d.grasp(g, nullptr, h.context());
  EXPECT_FALSE(r.executed);
  EXPECT_NE(r.reason.find("not finite"), std::string::npos) << r.reason;
  g = top_down({0.3, 0.0, 0.08}, std::nan(""));
  EXPECT_FALSE(d.grasp(g, nullptr, h.context()).executed);
  JointVector nan_q = q0;
  nan_q[1] = std::nan("");
  EXPECT_FALSE(d.move_joints({nan_q}, nullptr, h.context()).ok);
  EXPECT_EQ(d.joints(h.context()), q0);
}

TEST(RobotSimDriver, HeldObjectIsInTheCollisionModelUntilTheEpisodeEnds) {
  auto h = make_driver();
  auto& d = driver(h);
  const int i = d.world().scene().find("block");
  const Pose T = d.world().pose(i);
  const double yaw = std::atan2(T.linear()(1, 0), T.linear()(0, 0));
  // The map the robot has: the block's surface hangs below the fingertips.
  const auto map = true_map(d);
  const GraspResult r =
      d.grasp(top_down({T.translation().x(), T.translation().y(), 0.04}, 0.08, yaw), &map, h.context());
  ASSERT_TRUE(r.executed) << r.reason;
  ASSERT_TRUE(r.lifted) << r.reason;
  EXPECT_EQ(d.arm().checker().attached_names(), std::vector<std::string>{"held object"});
  // Back down to where the gripper grasped: the fingers alone would fit, the
  // block under them would go into the table. Refused, and nothing moved.
  const JointVector q_lifted = d.joints(h.context());
  Pose down = d.model().fk_camera(q_lifted);
  down.translation().z() -= 0.15;  // the lift height
  const auto refused = d.move_camera(down, nullptr, h.context());
  EXPECT_FALSE(refused.ok);
  EXPECT_FALSE(refused.collision) << "refused while planning, not stopped by a contact: " << refused.reason;
  EXPECT_NE(refused.reason.find("held object collides with table"), std::string::npos) << refused.reason;
  EXPECT_EQ(refused.reason.find("block "), std::string::npos) << "the method must not learn names: " << refused.reason;
  EXPECT_EQ(d.joints(h.context()), q_lifted);
  // A smaller move down stays clear and is made, the block still in the gripper.
  Pose lower = d.model().fk_camera(q_lifted);
  lower.translation().z() -= 0.05;
  const auto moved = d.move_camera(lower, nullptr, h.context());
  EXPECT_TRUE(moved.ok) << moved.reason;
  // A second grasp while holding is refused; the next episode holds nothing.
  EXPECT_FALSE(d.grasp(top_down({0.3, 0.0, 0.08}, 0.06), nullptr, h.context()).executed);
  h.reset();
  EXPECT_TRUE(d.arm().checker().attached_names().empty());
}

TEST(RobotSimDriver, HeldObjectWithoutAMapIsABoxFromTheOpening) {
  auto h = make_driver();
  auto& d = driver(h);
  const int i = d.world().scene().find("block");
  const Pose T = d.world().pose(i);
  const double yaw = std::atan2(T.linear()(1, 0), T.linear()(0, 0));
  const GraspResult r =
      d.grasp(top_down({T.translation().x(), T.translation().y(), 0.04}, 0.08, yaw), nullptr, h.context());
  ASSERT_TRUE(r.lifted) << r.reason;
  EXPECT_EQ(d.arm().checker().attached_names(), std::vector<std::string>{"held object"});
}

// `home` is declared (and checked at validate) with the 6 values of a 6-DoF arm: a URDF
// whose arm has another number of joints is refused at configure, naming the file.
TEST(RobotSimDriver, AnArmOfAnotherJointCountIsRefusedAtConfigure) {
  std::ifstream in(bcse::data_file("models/bcse_arm.urdf"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string urdf = ss.str();
  const std::string joint6 = "<joint name=\"joint6\" type=\"revolute\">";
  ASSERT_NE(urdf.find(joint6), std::string::npos);
  urdf.replace(urdf.find(joint6), joint6.size(), "<joint name=\"joint6\" type=\"fixed\">");
  const auto file = std::filesystem::temp_directory_path() / ("bcse-five-dof-" + std::to_string(::getpid()) + ".urdf");
  std::ofstream(file) << urdf;
  try {
    make_driver(kScene, {{"urdf", file.string()}});
    ADD_FAILURE() << "a 5-DoF arm was configured";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("URDF '" + file.string() +
                                         "' has an arm of 5 joints, but robot_driver.sim drives 6-DoF arms"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(file);
}

TEST(RobotSimDriver, GraspRunsThePlanItsCheckFoundUnlessTheStateChanged) {
  auto h = make_driver();
  auto& d = driver(h);
  const auto block_grasp = [&] {
    const Pose T = d.world().pose(d.world().scene().find("block"));
    const double yaw = std::atan2(T.linear()(1, 0), T.linear()(0, 0));
    return top_down({T.translation().x(), T.translation().y(), 0.04}, 0.08, yaw);
  };
  struct Outcome {
    GraspResult r;
    JointVector q;
    std::vector<Pose> poses;
  };
  const auto outcome = [&](const GraspResult& r) {
    Outcome o{r, d.joints(h.context()), {}};
    for (std::size_t i = 0; i < d.world().scene().bodies.size(); ++i) o.poses.push_back(d.world().pose(int(i)));
    return o;
  };
  const auto expect_same = [](const Outcome& a, const Outcome& b) {
    EXPECT_EQ(a.r.executed, b.r.executed);
    EXPECT_EQ(a.r.lifted, b.r.lifted);
    EXPECT_EQ(a.r.reason, b.r.reason);
    EXPECT_EQ(a.q, b.q) << "the arm ended elsewhere: another motion ran";
    ASSERT_EQ(a.poses.size(), b.poses.size());
    for (std::size_t i = 0; i < a.poses.size(); ++i) EXPECT_EQ(a.poses[i].matrix(), b.poses[i].matrix()) << "body " << i;
  };

  // Planned by grasp() alone: the reference.
  const Grasp g = block_grasp();
  const auto map = true_map(d);
  const Outcome fresh = outcome(d.grasp(g, &map, h.context()));
  ASSERT_TRUE(fresh.r.lifted) << fresh.r.reason;
  EXPECT_EQ(d.grasp_plans_reused(), 0u);

  // Checked first: grasp() runs the checked plan, and it is the same motion.
  h.reset();
  ASSERT_TRUE(d.check_grasp(g, &map, h.context()).ok);
  const Outcome reused = outcome(d.grasp(g, &map, h.context()));
  EXPECT_EQ(d.grasp_plans_reused(), 1u);
  expect_same(reused, fresh);

  // The map's revision changed after the check (its cells did not): planned again.
  h.reset();
  auto changed = true_map(d);
  ASSERT_TRUE(d.check_grasp(g, &changed, h.context()).ok);
  const Vec3 corner = changed.bounds().center - 0.49 * changed.bounds().extents;
  changed.set(corner, changed.state(corner));
  const Outcome replanned = outcome(d.grasp(g, &changed, h.context()));
  EXPECT_EQ(d.grasp_plans_reused(), 1u) << "a plan checked on an older map revision was run";
  expect_same(replanned, fresh);

  // Checked in an earlier episode (the same scene, reset): planned again.
  h.reset();
  ASSERT_TRUE(d.check_grasp(g, &map, h.context()).ok);
  h.reset();
  expect_same(outcome(d.grasp(g, &map, h.context())), fresh);
  EXPECT_EQ(d.grasp_plans_reused(), 1u);

  // The arm moved after the check, or another request than the one checked: planned again.
  h.reset();
  ASSERT_TRUE(d.check_grasp(g, &map, h.context()).ok);
  JointVector q = d.joints(h.context());
  q.back() += 0.05;
  ASSERT_TRUE(d.move_joints({q}, &map, h.context()).ok);
  EXPECT_TRUE(d.grasp(g, &map, h.context()).executed);
  EXPECT_EQ(d.grasp_plans_reused(), 1u);
  h.reset();
  ASSERT_TRUE(d.check_grasp(g, &map, h.context()).ok);
  Grasp other = g;
  other.width = 0.079;
  EXPECT_TRUE(d.grasp(other, &map, h.context()).executed);
  EXPECT_EQ(d.grasp_plans_reused(), 1u);
}

// move_camera after reach_camera of the same pose runs the motion reach_camera
// planned: the arm ends where a move planned afresh ends it; after the arm
// moved, the pose is planned again.
TEST(RobotSimDriver, CameraMoveRunsTheMotionReachCameraPlanned) {
  auto h1 = make_driver();
  auto h2 = make_driver();
  auto& a = driver(h1);
  auto& b = driver(h2);
  Pose side = a.observe(h1.context()).T_base_camera;
  side.translation() += Vec3(0.03, 0.08, 0.02);
  ASSERT_TRUE(b.move_camera(side, nullptr, h2.context()).ok);
  ASSERT_TRUE(a.reach_camera(side, nullptr, h1.context()));
  ASSERT_TRUE(a.move_camera(side, nullptr, h1.context()).ok);
  EXPECT_EQ(a.camera_plans_reused(), 1u);
  EXPECT_EQ(b.camera_plans_reused(), 0u);
  EXPECT_EQ(a.joints(h1.context()), b.joints(h2.context()));

  Pose back = side;
  back.translation() -= Vec3(0.0, 0.05, 0.0);
  ASSERT_TRUE(a.reach_camera(back, nullptr, h1.context()));
  JointVector q = a.joints(h1.context());
  q.back() += 0.05;
  ASSERT_TRUE(a.move_joints({q}, nullptr, h1.context()).ok);
  ASSERT_TRUE(a.move_camera(back, nullptr, h1.context()).ok);
  EXPECT_EQ(a.camera_plans_reused(), 1u) << "a plan from another start was run";
}
