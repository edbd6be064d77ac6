#include "test_scene_fixtures.hpp"

#include <bcse/robot/safe_arm.hpp>

#include <gtest/gtest.h>

using namespace bcse;
using namespace bcse::robot;

namespace {
const JointVector kObserve{0.0, -0.5, 1.3, -0.3, 1.5708, 0.0};

struct Fixture {
  RobotModelPtr model = RobotModel::load(default_robot_urdf());
  std::shared_ptr<CollisionChecker> checker = std::make_shared<CollisionChecker>(model);
  std::vector<std::vector<JointVector>> executed;
  SafeArm arm{model, checker, kObserve, [this](const std::vector<JointVector>& p) { executed.push_back(p); }};
  Fixture() { checker->set_scene(fixtures::table_scene()); }
};
}  // namespace

TEST(RobotMotion, RefusesGoalsOutsideLimitsAndNeverExecutesThem) {
  Fixture f;
  JointVector goal = kObserve;
  goal[2] = 7.0;
  const auto r = f.arm.move_to_joints(goal);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("joint3 = 7.000 rad is outside"), std::string::npos) << r.reason;
  EXPECT_TRUE(f.executed.empty());
  EXPECT_EQ(f.arm.joints(), kObserve);
  EXPECT_EQ(f.arm.refusals().size(), 1u);
}

TEST(RobotMotion, RefusesPathsIntoCollision) {
  Fixture f;
  const auto r = f.arm.move_to_joints({0.0, 1.6, 0.6, 0.0, 0.0, 0.0});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("collides with table"), std::string::npos) << r.reason;
  EXPECT_TRUE(f.executed.empty());
  EXPECT_EQ(f.arm.joints(), kObserve);
}

TEST(RobotMotion, ExecutesCheckedPathsOnly) {
  Fixture f;
  const JointVector goal{0.4, -0.4, 1.2, -0.3, 1.5708, 0.2};
  const auto r = f.arm.move_to_joints(goal);
  ASSERT_TRUE(r.ok) << r.reason;
  ASSERT_EQ(f.executed.size(), 1u);
  EXPECT_EQ(f.executed[0].back(), goal);
  EXPECT_EQ(f.arm.joints(), goal);
  for (const auto& q : f.executed[0]) EXPECT_TRUE(f.checker->check_configuration(q).ok);
}

TEST(RobotMotion, MovesTheCameraThroughCheckedIk) {
  Fixture f;
  const auto views = fixtures::sample_table_views(*f.model, 20, 11);
  int moved = 0;
  for (const auto& v : views) {
    const auto r = f.arm.move_camera_to(v.T_base_camera);
    if (!r.ok) continue;
    ++moved;
    EXPECT_LT(position_distance(f.model->fk_camera(f.arm.joints()), v.T_base_camera), 1e-4);
  }
  EXPECT_GE(moved, 15);
  // A camera pose inside the table is refused.
  Pose inside = views.front().T_base_camera;
  inside.translation() = Vec3(0.5, 0.0, -0.02);
  const size_t before = f.executed.size();
  EXPECT_FALSE(f.arm.move_camera_to(inside).ok);
  EXPECT_EQ(f.executed.size(), before);
}

TEST(RobotMotion, PlannerFindsAWayAroundABlockedStraightPath) {
  Fixture f;
  // The straight path sweeps the hand through the table (see the collision
  // tests); RRT-Connect must route around it with every edge free.
  const JointVector a{0.0, 0.8, 2.0, -1.5, 0.0, 0.0};
  const JointVector b{0.0, 0.8, 2.0, 1.5, 0.0, 0.0};
  ASSERT_FALSE(f.checker->check_path(a, b).ok);
  const PlanResult p = plan_joint_path(*f.checker, a, b);
  ASSERT_TRUE(p.ok) << p.reason;
  EXPECT_EQ(p.waypoints.front(), a);
  EXPECT_EQ(p.waypoints.back(), b);
  EXPECT_TRUE(f.checker->check_waypoints(p.waypoints).ok);
  // Deterministic for the same seed.
  const PlanResult again = plan_joint_path(*f.checker, a, b);
  EXPECT_EQ(again.waypoints, p.waypoints);
  // Refusal of invalid ends.
  EXPECT_FALSE(plan_joint_path(*f.checker, a, {0.0, 1.6, 0.6, 0.0, 0.0, 0.0}).ok);
}

TEST(RobotMotion, StalePlansAreCheckedAgainBeforeExecution) {
  Fixture f;
  const JointVector goal{0.4, -0.4, 1.2, -0.3, 1.5708, 0.2};
  const MotionResult plan = f.arm.plan_along({goal});
  ASSERT_TRUE(plan.ok);
  // Something appears in the way after planning.
  const Pose T = f.model->fk_grasp(CollisionChecker::interpolate(kObserve, goal, 0.02)[10]);
  f.checker->add_object({"newcomer", T, CollisionShape::sphere(0.05)});
  const MotionResult r = f.arm.execute(plan);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("newcomer"), std::string::npos) << r.reason;
  EXPECT_TRUE(f.executed.empty());
}
