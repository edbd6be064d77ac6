#include "test_scene_fixtures.hpp"

#include <bcse/robot/observation_pose.hpp>
#include <bcse/robot/reach_bound.hpp>
#include <bcse/robot/robot_model.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <limits>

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

// give_up is asked only about a rejected solution, and a yes ends the search
// there: the first seed reaches the pose, is rejected, and no other seed runs.
TEST(RobotIk, GiveUpEndsTheSearchAtTheFirstHopelessRejection) {
  auto m = RobotModel::load(default_robot_urdf());
  const JointVector q{0.3, -0.5, 1.2, -0.4, 0.2, 0.1};
  IkOptions o;
  int asked = 0;
  o.accept = [](const JointVector&) { return false; };
  o.give_up = [&](const JointVector&) { return ++asked > 0; };
  const IkResult r = m->ik_camera(m->fk_camera(q), q, o);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.seeds_tried, 1);
  EXPECT_EQ(asked, 1);
  EXPECT_NE(r.reason.find("1 of 1 seeds reached the pose"), std::string::npos) << r.reason;
  // Accepted solutions never ask it.
  o.accept = nullptr;
  asked = 0;
  EXPECT_TRUE(m->ik_camera(m->fk_camera(q), q, o).ok);
  EXPECT_EQ(asked, 0);
}

// The seeds after the caller's run two at a time on the pool's threads; the
// answer is the one a single thread gives: the same bits on every call, for
// poses that need many seeds (an unreachable one tries all of them).
TEST(RobotIk, ManySeedSolvesGiveTheSameBitsOnEveryCall) {
  auto m = RobotModel::load(default_robot_urdf());
  const auto views = fixtures::sample_table_views(*m, 24, 11);
  const JointVector far_start{2.5, 1.0, -1.5, 2.0, -1.5, 2.5};  // rarely converges: later seeds decide
  IkOptions o;
  o.solutions_to_compare = 3;
  std::vector<IkResult> first;
  for (const auto& v : views) first.push_back(m->ik_camera(v.T_base_camera, far_start, o));
  int needed_seeds = 0;
  for (int round = 0; round < 3; ++round)
    for (std::size_t i = 0; i < views.size(); ++i) {
      const IkResult r = m->ik_camera(views[i].T_base_camera, far_start, o);
      EXPECT_EQ(r.ok, first[i].ok);
      EXPECT_EQ(r.q, first[i].q) << "view " << i << ", round " << round;
      EXPECT_EQ(r.seeds_tried, first[i].seeds_tried);
      needed_seeds += r.seeds_tried > 2;
    }
  EXPECT_GT(needed_seeds, 0) << "no pose needed the parallel seeds";
}

// The old scenes' camera (0.12 m in front of the base, 0.52 m up) is out of reach: the shared
// check says so, and the search proposes the nearest reachable camera looking at the same point.
TEST(RobotObservationPose, UnreachablePoseIsReportedAndTheSearchFindsAReachableOne) {
  auto m = RobotModel::load(default_robot_urdf());
  const Vec3 eye(0.12, 0.0, 0.52), target(0.56, 0.0, 0.0);
  const IkResult far = reach_observation_pose(*m, camera_look_at(eye, target), observation_home());
  EXPECT_FALSE(far.ok);
  EXPECT_NE(far.reason.find("is not reachable by the arm"), std::string::npos) << far.reason;
  const auto found = find_observation_pose(*m, eye, target);
  ASSERT_TRUE(found.has_value());
  EXPECT_GT(found->moved, 0.0);
  EXPECT_LE(found->moved, 0.25 + 1e-9);
  EXPECT_LT((found->eye - eye).norm() - found->moved, 1e-9);
  // It looks at the target, upright, and the arm's FK reproduces it.
  const Vec3 axis = found->T_base_camera.linear().col(2);
  EXPECT_GT(axis.dot((target - found->eye).normalized()), 1 - 1e-9);
  EXPECT_NEAR(found->T_base_camera.linear().col(0).z(), 0.0, 1e-9);  // image x horizontal
  EXPECT_LT(found->T_base_camera.linear().col(1).z(), 0.0);           // image y points down
  EXPECT_LT(position_distance(m->fk_camera(found->q), found->T_base_camera), 1e-4);
  EXPECT_TRUE(reach_observation_pose(*m, found->T_base_camera, observation_home()).ok);
}

TEST(RobotIk, NonFinitePoseIsNeverReachable) {
  auto m = RobotModel::load(default_robot_urdf());
  const JointVector home{0, -0.6, 1.6, -1.0, 0, 0};
  Pose T = m->fk_camera(home);  // reachable as it is
  ASSERT_TRUE(m->ik_camera(T, home).ok);
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    Pose P = T;
    P.translation().x() = bad;
    const IkResult r = m->ik_camera(P, home);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.reason.find("not finite"), std::string::npos) << r.reason;
    P = T;
    P.linear()(1, 2) = bad;
    EXPECT_FALSE(m->ik_camera(P, home).ok);
  }
}

// The reach bound is a necessary condition: no configuration within the limits
// puts a link where the bound says it cannot be, also at the rim of the
// workspace (every other sample stretched: joint 3 straight).
TEST(RobotReachBound, NeverRejectsAPointAConfigurationReaches) {
  auto m = RobotModel::load(default_robot_urdf());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  for (const std::string& link : {m->camera_link(), m->grasp_link(), m->flange_link()}) {
    const ReachBound& b = reach_bound(*m, link);
    ASSERT_TRUE(b.valid) << link;
    int rejected = 0;
    for (int i = 0; i < 20000; ++i) {
      JointVector q(m->dof());
      for (double& v : q) v = angle(rng);
      if (i % 2) q[2] = 0;       // the planar links in line
      if (i % 4 == 1) q[3] = 0;  // and the wrist too: the arm stretched
      if (!may_reach(*m, link, m->fk(q, link))) ++rejected;
    }
    EXPECT_EQ(rejected, 0) << link;
  }
}

// Where it says no, IK fails: the refinement views of a grasp generator
// (target-centred look-at poses at 0.3-0.5 m, 40-75 deg up, 12 azimuths), most
// of them out of reach; it rejects most of the failures (each costs every IK
// seed) and no pose the IK reaches.
TEST(RobotReachBound, AgreesWithIkOnTargetCentredViews) {
  auto m = RobotModel::load(default_robot_urdf());
  const JointVector home{0, -0.6, 1.6, -1.0, 0, 0};
  const Vec3 p(0.45, 0.1, 0.08);
  int solved = 0, failed = 0, rejected = 0, wrong = 0;
  for (const double dist : {0.3, 0.4, 0.5})
    for (const double el : {75.0, 60.0, 40.0})
      for (int a = 0; a < 12; ++a) {
        const double az = 2 * std::numbers::pi * a / 12, e = el * std::numbers::pi / 180;
        const Vec3 eye = p + dist * Vec3(std::cos(e) * std::cos(az), std::cos(e) * std::sin(az), std::sin(e));
        const Pose T = camera_look_at(eye, p);
        const bool ok = m->ik_camera(T, home).ok, may = may_reach(*m, m->camera_link(), T);
        solved += ok;
        failed += !ok;
        rejected += !may;
        wrong += ok && !may;
      }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(solved, 0);
  EXPECT_GE(rejected, failed * 3 / 4) << rejected << " of " << failed << " failures rejected";
  std::cout << "reach bound: " << rejected << " of " << failed << " IK failures rejected, " << solved << " solved\n";
}

// It rejects points beyond the stretched arm, where IK fails too.
TEST(RobotReachBound, RejectsPointsBeyondTheArmWhereIkFails) {
  auto m = RobotModel::load(default_robot_urdf());
  const JointVector home{0, -0.6, 1.6, -1.0, 0, 0};
  int rejected = 0;
  for (const Vec3& eye : {Vec3(1.1, 0, 0.2), Vec3(0, -1.0, 0.6), Vec3(-0.6, 0.6, 0.9), Vec3(0.2, 0.1, 1.3)}) {
    const Pose T = camera_look_at(eye, Vec3(0.4, 0, 0));
    EXPECT_FALSE(m->ik_camera(T, home).ok) << eye.transpose();
    if (!may_reach(*m, m->camera_link(), T)) ++rejected;
  }
  EXPECT_EQ(rejected, 4);
  EXPECT_TRUE(may_reach(*m, m->camera_link(), m->fk_camera(home)));
}
