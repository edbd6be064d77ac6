#include "shared_data.hpp"
#include "test_scene_fixtures.hpp"

#include <bcse/robot/collision_checker.hpp>

#include <gtest/gtest.h>

using namespace bcse;
using namespace bcse::robot;

namespace {
std::shared_ptr<CollisionChecker> make_checker() {
  auto c = std::make_shared<CollisionChecker>(RobotModel::load(default_robot_urdf()));
  c->set_scene(fixtures::table_scene());
  return c;
}
// Arm reaching forward over the table, camera looking down: free.
const JointVector kObserve{0.0, -0.5, 1.3, -0.3, 1.5708, 0.0};
}  // namespace

TEST(RobotCollision, ZeroPoseAndObservationPoseAreFree) {
  auto c = make_checker();
  EXPECT_TRUE(c->zero_pose_self_collisions().empty());
  const auto zero = c->check_configuration(JointVector(6, 0.0));
  EXPECT_TRUE(zero.ok) << zero.reason;
  const auto obs = c->check_configuration(kObserve);
  EXPECT_TRUE(obs.ok) << obs.reason;
}

TEST(RobotCollision, AdjacentPairsAreDisabledOthersAreNot) {
  auto c = make_checker();
  const auto d = c->disabled_self_pairs();
  auto has = [&](std::string a, std::string b) {
    if (b < a) std::swap(a, b);
    return std::find(d.begin(), d.end(), std::make_pair(a, b)) != d.end();
  };
  EXPECT_TRUE(has("link3", "link4"));
  EXPECT_TRUE(has("link0", "link1"));
  EXPECT_TRUE(has("gripper_base", "link6"));  // rigidly attached
  EXPECT_FALSE(has("link2", "link4"));
  EXPECT_FALSE(has("link0", "gripper_base"));
  EXPECT_FALSE(has("link5", "camera_link"));
}

TEST(RobotCollision, ReachingIntoTheTableIsACollisionNamingTheTable) {
  auto c = make_checker();
  // Shoulder folded forward and down: the wrist goes below the table surface.
  const JointVector down{0.0, 1.6, 0.6, 0.0, 0.0, 0.0};
  const auto r = c->check_configuration(down);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("collides with table"), std::string::npos) << r.reason;
  // The same configuration without a scene is only checked for self-collision.
  c->set_scene({});
  EXPECT_TRUE(c->check_configuration(down).ok) << c->check_configuration(down).reason;
}

TEST(RobotCollision, FoldedArmIsASelfCollision) {
  auto c = make_checker();
  const JointVector folded{0.0, 0.0, 2.9, 0.0, 0.0, 0.0};  // elbow folded back onto the upper arm
  const auto r = c->check_configuration(folded);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("self-collision"), std::string::npos) << r.reason;
}

TEST(RobotCollision, LimitsAreCheckedFirst) {
  auto c = make_checker();
  JointVector q = kObserve;
  q[2] = 6.5;
  const auto r = c->check_configuration(q);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("joint3 = 6.500 rad is outside"), std::string::npos) << r.reason;
}

TEST(RobotCollision, PathThroughTheTableIsRefusedWithFirstBadSample) {
  auto c = make_checker();
  // Arm leaning over the table; both ends are free, but swinging the wrist
  // (joint4) from one side to the other sweeps the hand through the table top.
  const JointVector a{0.0, 0.8, 2.0, -1.5, 0.0, 0.0};
  const JointVector b{0.0, 0.8, 2.0, 1.5, 0.0, 0.0};
  ASSERT_TRUE(c->check_configuration(a).ok) << c->check_configuration(a).reason;
  ASSERT_TRUE(c->check_configuration(b).ok) << c->check_configuration(b).reason;
  const auto r = c->check_path(a, b, 0.02);
  ASSERT_FALSE(r.ok);
  EXPECT_GT(r.first_bad_index, 0);
  EXPECT_NE(r.reason.find("collides with table"), std::string::npos) << r.reason;
  const auto samples = c->samples(a, b, 0.02);
  EXPECT_TRUE(c->check_configuration(samples[static_cast<size_t>(r.first_bad_index) - 1]).ok);
  EXPECT_FALSE(c->check_configuration(samples[static_cast<size_t>(r.first_bad_index)]).ok);
}

TEST(RobotCollision, PathThroughTheArmItselfIsRefused) {
  auto c = make_checker();
  c->set_scene({});
  // The elbow turning from 1.5 to 4.5 rad passes the forearm through the upper
  // arm (both ends are free: the forearm is offset, so it clears on either side).
  const JointVector fold_a{0.0, 0.0, 1.5, 0.0, 0.0, 0.0}, fold_b{0.0, 0.0, 4.5, 0.0, 0.0, 0.0};
  ASSERT_TRUE(c->check_configuration(fold_a).ok);
  ASSERT_TRUE(c->check_configuration(fold_b).ok) << c->check_configuration(fold_b).reason;
  const auto r = c->check_path(fold_a, fold_b, 0.02);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("link2 collides with link4 (self-collision"), std::string::npos) << r.reason;
}

TEST(RobotCollision, AllowedContactsAndPadding) {
  auto c = make_checker();
  const JointVector down{0.0, 1.6, 0.6, 0.0, 0.0, 0.0};
  c->allow_contact("*", "table");
  EXPECT_TRUE(c->check_configuration(down).ok);
  c->clear_allowed_contacts();
  EXPECT_FALSE(c->check_configuration(down).ok);
  // Padding: a ball 1 cm beyond the fingertips is free without a safety
  // distance and a collision with a 1.5 cm one.
  const Pose g = c->model().fk_grasp(kObserve);
  const Vec3 ball = g * Vec3(0, 0, 0.026 + 0.01 + 0.01);  // fingertips end 26 mm past the grasp centre
  const CollisionScene scene{{"ball", Pose(Eigen::Translation3d(ball)), CollisionShape::sphere(0.01)}};
  c->set_scene(scene);
  c->set_gripper_value(0.0);  // fingers shut, on the axis
  EXPECT_TRUE(c->check_configuration(kObserve).ok) << c->check_configuration(kObserve).reason;
  CollisionCheckerOptions o;
  o.padding = 0.015;
  CollisionChecker padded(RobotModel::load(default_robot_urdf()), o);
  padded.set_scene(scene);
  padded.set_gripper_value(0.0);
  const auto r = padded.check_configuration(kObserve);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("collides with ball (closer than the safety distance"), std::string::npos) << r.reason;
}

TEST(RobotCollision, VoxelAndMeshObstacles) {
  auto c = make_checker();
  c->set_scene({});
  const Pose camera = c->model().fk_camera(kObserve);
  // A block of unknown voxels right in front of the camera.
  std::vector<Vec3> centres;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) centres.push_back(camera * Vec3((i - 1.5) * 0.02, (j - 1.5) * 0.02, 0.0));
  c->add_object({"unknown_space", Pose::Identity(), CollisionShape::voxels(centres, 0.02)});
  auto r = c->check_configuration(kObserve);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("unknown_space"), std::string::npos) << r.reason;
  EXPECT_TRUE(c->remove_object("unknown_space"));
  EXPECT_TRUE(c->check_configuration(kObserve).ok);
  // A triangle mesh (two triangles) spanning the gripper.
  const Pose g = c->model().fk_grasp(kObserve);
  std::vector<Vec3> v{g * Vec3(-0.2, -0.2, 0), g * Vec3(0.2, -0.2, 0), g * Vec3(0.2, 0.2, 0), g * Vec3(-0.2, 0.2, 0)};
  c->add_object({"sheet", Pose::Identity(), CollisionShape::triangle_mesh(v, {{0, 1, 2}, {0, 2, 3}})});
  r = c->check_configuration(kObserve);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("sheet"), std::string::npos) << r.reason;
}

TEST(RobotCollision, SharedRealUrdfChecks) {
  BCSE_REQUIRE_SHARED(std::string(BCSE_SHARED_DIR) + "/robots/omy_f3m/omy_f3m.urdf");
  auto real = RobotModel::load(std::string(BCSE_SHARED_DIR) + "/robots/omy_f3m/omy_f3m.urdf");
  CollisionChecker c(real);
  // Open gripper (RH-P12-RN: joint 0): nothing collides at the zero pose; the
  // big link6 cylinder around the gripper is found always colliding and disabled.
  EXPECT_TRUE(c.zero_pose_self_collisions().empty());
  EXPECT_TRUE(c.check_configuration(JointVector(6, 0.0)).ok) << c.check_configuration(JointVector(6, 0.0)).reason;
  const auto d = c.disabled_self_pairs();
  EXPECT_NE(std::find(d.begin(), d.end(), std::make_pair(std::string("link6"), std::string("rh_p12_rn_l1"))), d.end());
  c.set_scene(fixtures::table_scene());
  const auto r = c.check_configuration({0.0, 1.6, 0.6, 0.0, 0.0, 0.0});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("table"), std::string::npos) << r.reason;
}

TEST(RobotCollision, CoarseResolutionStillChecksBetweenTheEnds) {
  auto c = make_checker();
  // A 0.2 rad turn of the base; a 1 cm cube where a hand link passes halfway,
  // clear of the arm at both ends.
  const JointVector a = kObserve;
  JointVector b = kObserve, mid = kObserve;
  b[0] += 0.2;
  mid[0] += 0.1;
  bool placed = false;
  const Pose G = c->model().fk_grasp(mid);
  for (const double y : {0.058, -0.058, 0.0})  // the open fingers, then the palm's middle
    for (const double z : {-0.022, -0.06, -0.1}) {
      if (placed) break;
      Pose P = Pose::Identity();
      P.translation() = G * Vec3(0, y, z);
      c->set_scene(fixtures::table_scene());
      c->add_object({"cube", P, CollisionShape::box(Vec3::Constant(0.01))});
      placed = c->check_configuration(a).ok && c->check_configuration(b).ok && !c->check_configuration(mid).ok;
    }
  ASSERT_TRUE(placed) << "no hand link passes a cube that both ends clear";
  // A path resolution of 0.2 rad (the param's maximum) may not skip the middle.
  const auto r = c->check_path(a, b, 0.2);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("collides with cube"), std::string::npos) << r.reason;
  // Between two samples no joint moves more than kMaxJointStep, and the grasp
  // frame (inside the arm's boxes) no more than kMaxCartesianStep.
  const auto s = c->samples(a, b, 0.2);
  for (size_t k = 1; k < s.size(); ++k) {
    for (size_t j = 0; j < a.size(); ++j) EXPECT_LE(std::abs(s[k][j] - s[k - 1][j]), kMaxJointStep + 1e-12);
    EXPECT_LE((c->model().fk_grasp(s[k]).translation() - c->model().fk_grasp(s[k - 1]).translation()).norm(),
              kMaxCartesianStep + 1e-9);
  }
}

TEST(RobotCollision, LongReachMovesAreRefinedToTheCartesianStep) {
  auto c = make_checker();
  c->set_scene({});
  // Stretched out, a turn of the base sweeps the hand fastest: the joint step
  // alone (0.02 rad at about 0.7 m) would move it 14 mm.
  const JointVector a{0.0, 1.2, 0.2, 0.0, 0.0, 0.0};
  JointVector b = a;
  b[0] = 0.3;
  const auto s = c->samples(a, b, 0.02);
  EXPECT_GT(s.size(), CollisionChecker::interpolate(a, b, 0.02).size());
  for (size_t k = 1; k < s.size(); ++k)
    EXPECT_LE((c->model().fk_grasp(s[k]).translation() - c->model().fk_grasp(s[k - 1]).translation()).norm(),
              kMaxCartesianStep + 1e-9);
}

TEST(RobotCollision, AttachedObjectMovesWithTheLinkAndMeetsTheTable) {
  auto c = make_checker();
  // The hand above the table, its approach axis pointing down.
  const JointVector q = kObserve;
  ASSERT_TRUE(c->check_configuration(q).ok);
  const Pose G = c->model().fk_grasp(q);
  // A rod hanging straight down from the grasp frame, 5 cm longer than the way to the table top.
  const double length = G.translation().z() - fixtures::table_surface_z() + 0.05;
  ASSERT_GT(length, 0.06);
  Pose P = Pose::Identity();
  P.linear() = G.linear().transpose();  // axes along the base's
  P.translation() = G.linear().transpose() * Vec3(0, 0, -0.5 * length);
  c->attach(c->model().grasp_link(), {"held object", P, CollisionShape::box(Vec3(0.02, 0.02, length))},
            {"gripper_base", "gripper_finger_r", "gripper_finger_l"});
  const auto r = c->check_configuration(q);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("held object collides with table"), std::string::npos) << r.reason;
  // Without the table it is free: between the fingers it touches nothing of the arm.
  c->set_scene({});
  EXPECT_TRUE(c->check_configuration(q).ok) << c->check_configuration(q).reason;
  EXPECT_EQ(c->attached_names(), std::vector<std::string>{"held object"});
  EXPECT_EQ(c->detach_all(), 1u);
  c->set_scene(fixtures::table_scene());
  EXPECT_TRUE(c->check_configuration(q).ok);
}

// The checker keeps each pair's closest-point algorithm between queries (collision_checker.cpp):
// what a configuration reports must not depend on what was checked before it, and an object
// removed and added again under the same name is measured with its new shape.
TEST(RobotCollision, ContactsDoNotDependOnTheConfigurationsCheckedBefore) {
  const auto scene = [](CollisionChecker& c) {
    c.set_scene(fixtures::table_scene());
    const Pose camera = c.model().fk_camera(kObserve);
    std::vector<Vec3> centres;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) centres.push_back(camera * Vec3((i - 1.5) * 0.02, (j - 1.5) * 0.02, 0.0));
    c.add_object({"unknown_space", Pose::Identity(), CollisionShape::voxels(centres, 0.02)});
  };
  const std::vector<JointVector> qs{kObserve, {0.0, 1.6, 0.6, 0.0, 0.0, 0.0}, {0.0, 0.0, 2.9, 0.0, 0.0, 0.0},
                                    {0.3, 1.2, 0.9, -0.2, 0.4, 0.1}, kObserve, {0.0, 1.6, 0.6, 0.0, 0.0, 0.0}};
  auto reused = make_checker();
  scene(*reused);
  int contacts = 0;
  for (const auto& q : qs) {
    const auto got = reused->contacts(q);
    auto fresh = make_checker();
    scene(*fresh);
    const auto want = fresh->contacts(q);
    ASSERT_EQ(got.size(), want.size());
    for (size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].link, want[i].link);
      EXPECT_EQ(got[i].other, want[i].other);
      EXPECT_EQ(got[i].distance, want[i].distance) << got[i].link << "/" << got[i].other;
    }
    contacts += static_cast<int>(got.size());
  }
  EXPECT_GT(contacts, 3);  // the sequence meets the table, the voxels and the arm itself
  // Same name, new shape: a sphere where the voxels were, farther than the padding.
  ASSERT_FALSE(reused->contacts(kObserve).empty());
  EXPECT_TRUE(reused->remove_object("unknown_space"));
  const Pose camera = reused->model().fk_camera(kObserve);
  reused->add_object({"unknown_space", Pose(Eigen::Translation3d(camera * Vec3(0, 0, 0.3))), CollisionShape::sphere(0.02)});
  EXPECT_TRUE(reused->contacts(kObserve).empty());
  reused->remove_object("unknown_space");
  reused->add_object({"unknown_space", Pose(Eigen::Translation3d(camera * Vec3(0, 0, 0.0))), CollisionShape::sphere(0.02)});
  const auto near = reused->contacts(kObserve);
  ASSERT_FALSE(near.empty());
  EXPECT_EQ(near.front().other, "unknown_space");
}
