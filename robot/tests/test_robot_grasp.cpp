#include <bcse/robot/grasp_simulator.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace bcse;
using namespace bcse::robot;

namespace {

Pose at(double x, double y, double z) {
  Pose p = Pose::Identity();
  p.translation() = Vec3(x, y, z);
  return p;
}

PhysicsBody table() {
  return {"table", at(0.5, 0, -0.025), {{"top", Pose::Identity(), CollisionShape::box({1.0, 1.0, 0.05})}}, 0.0, 0.8};
}

/// Top-down grasp at p: approach -z, fingers closing along the base y axis.
Grasp top_down(const Vec3& p, double width) {
  Grasp g;
  g.T_base_grasp = at(p.x(), p.y(), p.z());
  g.T_base_grasp.linear() = Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitX()).toRotationMatrix();
  g.width = width;
  return g;
}

PhysicsBody box(double mass, double friction) {
  return {"box", at(0.5, 0, 0.03), {{"box", Pose::Identity(), CollisionShape::box({0.05, 0.05, 0.06})}}, mass, friction};
}

/// A mug: body cylinder (r 4 cm) with a handle loop on +x (two arms and a bar).
PhysicsBody mug() {
  PhysicsBody m{"mug", at(0.5, 0, 0), {}, 0.25, 0.7};
  m.parts = {{"body", at(0, 0, 0.045), CollisionShape::cylinder(0.04, 0.09)},
             {"handle_top", at(0.0525, 0, 0.07), CollisionShape::box({0.025, 0.012, 0.01})},
             {"handle_bottom", at(0.0525, 0, 0.02), CollisionShape::box({0.025, 0.012, 0.01})},
             {"handle_bar", at(0.07, 0, 0.045), CollisionShape::box({0.01, 0.012, 0.06})}};
  return m;
}

const GripperSpec kGripper = GripperSpec::from_model(*RobotModel::load(default_robot_urdf()));

}  // namespace

TEST(RobotGrasp, SpecComesFromTheUrdf) {
  EXPECT_NEAR(kGripper.max_opening, 0.106, 1e-9);
  EXPECT_NEAR(kGripper.finger_size.y(), 0.01, 1e-9);
  EXPECT_NEAR(kGripper.finger_centre_z, -0.022, 1e-9);
  EXPECT_NEAR(kGripper.T_grasp_palm.translation().z(), 0.0325 - 0.135, 1e-9);
}

TEST(RobotGrasp, CentredGraspLiftsABox) {
  const auto out = simulate_grasp({table(), box(0.3, 0.6)}, "box", top_down({0.5, 0, 0.035}, 0.08), kGripper);
  EXPECT_TRUE(out.success) << out.reason;
  EXPECT_EQ(out.lifted_body, "box");
  EXPECT_GT(out.target_lift, 0.10);
  EXPECT_NEAR(out.final_opening, 0.05, 0.005);  // squeezing the 5 cm box
}

TEST(RobotGrasp, CentredGraspLiftsACylinder) {
  PhysicsBody can{"can", at(0.5, 0, 0.06), {{"can", Pose::Identity(), CollisionShape::cylinder(0.033, 0.12)}}, 0.35, 0.6};
  const auto out = simulate_grasp({table(), can}, "can", top_down({0.5, 0, 0.09}, 0.09), kGripper);
  EXPECT_TRUE(out.success) << out.reason;
  EXPECT_EQ(out.lifted_body, "can");
}

TEST(RobotGrasp, SideGraspOnTheMugHandleLiftsTheMug) {
  // Approach along -y (horizontal), fingers closing along x around the handle bar:
  // the inner finger passes through the loop between the bar and the body.
  Grasp g;
  g.T_base_grasp = at(0.57, 0, 0.045);
  Mat3 R;
  R.col(2) = Vec3(0, -1, 0);  // approach
  R.col(1) = Vec3(1, 0, 0);   // closing axis
  R.col(0) = R.col(1).cross(R.col(2));
  g.T_base_grasp.linear() = R;
  g.width = 0.03;
  GraspSimOptions o;
  o.approach_distance = 0.1;
  const auto out = simulate_grasp({table(), mug()}, "mug", g, kGripper, o);
  EXPECT_TRUE(out.success) << out.reason;
  EXPECT_EQ(out.lifted_body, "mug");
  // The fingers are on the handle, not the body beside it.
  EXPECT_EQ(out.held_part.rfind("handle", 0), 0u) << out.held_part;
}

TEST(RobotGrasp, TopDownGraspAcrossTheMugBodyHoldsTheBody) {
  // Closing along y, the handle (on +x) is outside the jaws: the fingers touch the body only,
  // although the handle's top arm is as near the grasp centre as the body's wall.
  const auto out = simulate_grasp({table(), mug()}, "mug", top_down({0.5, 0, 0.07}, 0.1), kGripper);
  ASSERT_TRUE(out.success) << out.reason;
  EXPECT_EQ(out.held_body, "mug");
  EXPECT_EQ(out.held_part, "body");
}

TEST(RobotGrasp, WithoutTheLiftNothingRisesAndNothingCountsAsLifted) {
  // The arm's lift was refused after the fingers closed: the box stays on the table, held.
  GraspSimOptions o;
  o.lift = false;
  const auto out = simulate_grasp({table(), box(0.3, 0.6)}, "box", top_down({0.5, 0, 0.035}, 0.08), kGripper, o);
  EXPECT_FALSE(out.success);
  EXPECT_FALSE(out.lift_ran);
  EXPECT_TRUE(out.lifted_body.empty());
  EXPECT_EQ(out.held_body, "box");
  EXPECT_LT(std::abs(out.target_lift), 0.01);
  ASSERT_EQ(out.final_poses.size(), 1u);
  EXPECT_NEAR(out.final_poses[0].second.translation().z(), 0.03, 0.01);
  EXPECT_NE(out.reason.find("without a lift"), std::string::npos) << out.reason;
  // The same grasp with the lift does lift it (so the difference is the lift alone).
  const auto lifted = simulate_grasp({table(), box(0.3, 0.6)}, "box", top_down({0.5, 0, 0.035}, 0.08), kGripper);
  EXPECT_TRUE(lifted.lift_ran);
  EXPECT_EQ(lifted.lifted_body, "box");
}

TEST(RobotGrasp, ClosingOnAirLiftsNothing) {
  const auto out = simulate_grasp({table(), box(0.3, 0.6)}, "box", top_down({0.5, 0.25, 0.035}, 0.08), kGripper);
  EXPECT_FALSE(out.success);
  EXPECT_TRUE(out.lifted_body.empty());
  EXPECT_NE(out.reason.find("closed on air"), std::string::npos) << out.reason;
  EXPECT_LT(out.final_opening, 1e-3);
}

TEST(RobotGrasp, FrictionTooLowForTheMassSlips) {
  // 2 kg at friction 0.05 (x finger 1.0): 2 * 0.05 * 20 N = 2 N < 19.6 N of weight.
  const auto out = simulate_grasp({table(), box(2.0, 0.05)}, "box", top_down({0.5, 0, 0.035}, 0.08), kGripper);
  EXPECT_FALSE(out.success);
  EXPECT_TRUE(out.target_touched);
  EXPECT_LT(out.target_lift, 0.05);
  EXPECT_NE(out.reason.find("slipped"), std::string::npos) << out.reason;
}

TEST(RobotGrasp, WrongBodyIsReported) {
  PhysicsBody other = box(0.3, 0.6);
  other.name = "other";
  other.pose = at(0.5, 0.2, 0.03);
  const auto out = simulate_grasp({table(), box(0.3, 0.6), other}, "box", top_down({0.5, 0.2, 0.035}, 0.08), kGripper);
  EXPECT_FALSE(out.success);
  EXPECT_EQ(out.lifted_body, "other");
  EXPECT_NE(out.reason.find("instead of the target"), std::string::npos) << out.reason;
}

TEST(RobotGrasp, SameInputsSameOutcome) {
  GraspSimOptions o;
  o.position_noise = 0.004;
  o.orientation_noise = 0.02;
  o.seed = 5;
  const auto a = simulate_grasp({table(), mug()}, "mug", top_down({0.5, 0, 0.05}, 0.1), kGripper, o);
  const auto b = simulate_grasp({table(), mug()}, "mug", top_down({0.5, 0, 0.05}, 0.1), kGripper, o);
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.steps, b.steps);
  ASSERT_EQ(a.final_poses.size(), b.final_poses.size());
  for (size_t i = 0; i < a.final_poses.size(); ++i) {
    EXPECT_TRUE(a.final_poses[i].second.isApprox(b.final_poses[i].second, 0.0)) << a.final_poses[i].first;
  }
  o.seed = 6;  // a different seed gives a different (noisy) execution
  const auto c = simulate_grasp({table(), mug()}, "mug", top_down({0.5, 0, 0.05}, 0.1), kGripper, o);
  EXPECT_FALSE(c.final_poses[0].second.isApprox(a.final_poses[0].second, 1e-9));
}
