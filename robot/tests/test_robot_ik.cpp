#include "test_scene_fixtures.hpp"

#include <bcse/robot/robot_model.hpp>

#include <gtest/gtest.h>

#include <iostream>

using namespace bcse;
using namespace bcse::robot;

// Issue: IK succeeds on >= 95% of reachable camera poses around the table, and
// every returned solution is within limits and reproduces the pose.
TEST(RobotIk, CameraPosesAroundTheTable) {
  auto m = RobotModel::load(default_robot_urdf());
  const auto views = fixtures::sample_table_views(*m, 200, 7);
  ASSERT_EQ(views.size(), 200u);
  const JointVector home{0, -0.6, 1.6, -1.0, 0, 0};  // a neutral start, not the answer
  int ok = 0;
  for (const auto& v : views) {
    const IkResult r = m->ik_camera(v.T_base_camera, home);
    if (!r.ok) continue;
    ++ok;
    EXPECT_TRUE(m->within_limits(r.q));
    const Pose T = m->fk_camera(r.q);
    EXPECT_LT(position_distance(T, v.T_base_camera), 1e-4);
    EXPECT_LT(rotation_distance(T, v.T_base_camera), 1e-3);
  }
  EXPECT_GE(ok, 190) << ok << " of 200 solved";
  std::cout << "camera IK: " << ok << " of 200 reachable table views solved\n";
  RecordProperty("camera_ik_success", ok);
}

TEST(RobotIk, GraspFrameAndNearestSolution) {
  auto m = RobotModel::load(default_robot_urdf());
  std::mt19937 rng(3);
  int ok = 0;
  for (int i = 0; i < 50; ++i) {
    const JointVector q = fixtures::random_configuration(*m, rng);
    const Pose T = m->fk_grasp(q);
    // Seeded near the answer, the solver must stay near it (no 2*pi jumps).
    JointVector seed = q;
    for (auto& s : seed) s += 0.05;
    const IkResult r = m->ik_grasp(T, seed);
    ASSERT_TRUE(r.ok) << r.reason;
    ++ok;
    for (size_t j = 0; j < q.size(); ++j) EXPECT_NEAR(r.q[j], q[j], 0.3);
  }
  EXPECT_EQ(ok, 50);
}

TEST(RobotIk, UnreachablePoseFailsWithReason) {
  auto m = RobotModel::load(default_robot_urdf());
  Pose far = Pose::Identity();
  far.translation() = Vec3(3.0, 0, 0.5);
  const IkResult r = m->ik_camera(far, JointVector(6, 0.0));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("no IK solution"), std::string::npos) << r.reason;
}

TEST(RobotIk, AcceptanceTestRejectsSolutions) {
  auto m = RobotModel::load(default_robot_urdf());
  const JointVector q{0.3, -0.5, 1.2, -0.4, 0.2, 0.1};
  IkOptions o;
  o.accept = [](const JointVector&) { return false; };
  const IkResult r = m->ik_camera(m->fk_camera(q), q, o);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.seeds_tried, 1 + o.num_seeds);
}
