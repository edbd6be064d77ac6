// The simulated driver end to end on the built-in default scene.
#include "sim_driver.hpp"

#include <bcse/testing.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace bcse;
using bcse::robot_sim::SimRobotDriver;

namespace {

const std::string kScene = std::string(BCSE_ROBOT_SIM_TEST_SCENES) + "/within_reach.yaml";

bcse::testing::StageHarness make_driver(const std::string& scene = kScene) {
  // Fast settings: no depth noise, the person moves three times faster.
  return bcse::testing::StageHarness::of<SimRobotDriver>(
      {{"scene", scene}, {"render_noise", "false"}, {"history_speed", "3.0"}, {"scene_padding", "0.002"}});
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
  const auto refused = d.move_camera(inside, h.context());
  EXPECT_FALSE(refused.ok);
  EXPECT_FALSE(refused.reason.empty());
  EXPECT_EQ(d.joints(h.context()), q0);

  // Outside limits: refused with the joint named.
  JointVector bad = q0;
  bad[2] = 7.0;
  const auto limits = d.move_joints({bad}, h.context());
  EXPECT_FALSE(limits.ok);
  EXPECT_NE(limits.reason.find("joint3"), std::string::npos) << limits.reason;

  // 6 cm to the side, same orientation: reachable, moved, and the view follows.
  Pose side = f0.T_base_camera;
  side.translation() += Vec3(0.0, 0.06, 0.0);
  ASSERT_TRUE(d.reach_camera(side, h.context()));
  const auto moved = d.move_camera(side, h.context());
  ASSERT_TRUE(moved.ok) << moved.reason;
  const RgbdFrame f1 = d.observe(h.context());
  EXPECT_LT(robot::position_distance(f1.T_base_camera, side), 1e-4);
  EXPECT_GT(f1.stamp, f0.stamp);
}

TEST(RobotSimDriver, GraspsTheMugByItsHandleAndRecordsThePart) {
  auto h = make_driver();
  auto& d = driver(h);
  const Grasp g = handle_grasp(d, "mug");
  const GraspResult r = d.grasp(g, h.context());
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
  const GraspResult r = d.grasp(g, h.context());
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
  const GraspResult r = d.grasp(g, h.context());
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
  const GraspResult r = d.grasp(top_down({T.translation().x(), T.translation().y(), 0.04}, 0.08, yaw), h.context());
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
  const auto file = bcse::world::load_scene(BCSE_DEFAULT_SCENE);
  EXPECT_LT(robot::position_distance(d.model().fk_camera(q), file.T_base_camera), 1e-4);
  EXPECT_LT(robot::rotation_distance(d.model().fk_camera(q), file.T_base_camera), 1e-3);
  EXPECT_FALSE(d.history(h.context()).frames.empty());
}
