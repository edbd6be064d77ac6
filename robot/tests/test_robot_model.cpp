#include <bcse/robot/collision_checker.hpp>
#include <bcse/robot/robot_model.hpp>

#include "shared_data.hpp"
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

using namespace bcse;
using namespace bcse::robot;

namespace {
const std::string kRealUrdf = std::string(BCSE_SHARED_DIR) + "/robots/omy_f3m/omy_f3m.urdf";
}

TEST(RobotModel, OwnUrdfLoadsWithArmGripperAndCamera) {
  auto m = RobotModel::load(default_robot_urdf());
  EXPECT_EQ(m->dof(), 6u);
  const std::vector<std::string> expected{"joint1", "joint2", "joint3", "joint4", "joint5", "joint6"};
  EXPECT_EQ(m->joint_names(), expected);
  for (const auto& l : m->limits()) {
    EXPECT_NEAR(l.lower, -6.283185307, 1e-9);
    EXPECT_NEAR(l.upper, 6.283185307, 1e-9);
  }
  EXPECT_EQ(m->camera_link(), "camera_color_optical_frame");
  EXPECT_EQ(m->grasp_link(), "grasp_link");
  ASSERT_TRUE(m->gripper_limits());
  EXPECT_NEAR(m->gripper_limits()->upper, 0.053, 1e-12);
  EXPECT_EQ(m->base_link(), "link0");
}

TEST(RobotModel, SharedRealUrdfLoads) {
  BCSE_REQUIRE_SHARED(kRealUrdf);
  auto m = RobotModel::load(kRealUrdf);
  EXPECT_EQ(m->dof(), 6u);
  EXPECT_EQ(m->base_link(), "world");
  EXPECT_TRUE(m->camera_link().empty());
  EXPECT_EQ(m->grasp_link(), "end_effector_link");
  ASSERT_TRUE(m->gripper_limits());
  EXPECT_EQ(m->gripper_limits()->name, "rh_r1_joint");
  // The gripper meshes were loaded as convex hulls.
  bool has_mesh = false;
  for (const auto& g : m->collision_geometry())
    for (const auto& s : g.shapes) has_mesh |= s.shape.type == CollisionShape::Type::ConvexMesh && !s.shape.vertices.empty();
  EXPECT_TRUE(has_mesh);
}

// The acceptance test: our URDF reproduces the OMY-F3M's kinematics.
TEST(RobotModel, SharedFkAgreesWithRealOmyF3m) {
  BCSE_REQUIRE_SHARED(kRealUrdf);
  auto own = RobotModel::load(default_robot_urdf());
  auto real = RobotModel::load(kRealUrdf);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-6.283185307, 6.283185307);
  double worst_pos = 0, worst_rot = 0, worst_flange = 0;
  for (int i = 0; i < 200; ++i) {
    JointVector q(6);
    for (auto& v : q) v = u(rng);
    // Both models are rooted differently (world vs link0); link0 is the common base.
    const Pose a = own->fk(q, "link0").inverse() * own->fk(q, "end_effector_link");
    const Pose b = real->fk(q, "link0").inverse() * real->fk(q, "end_effector_link");
    worst_pos = std::max(worst_pos, position_distance(a, b));
    worst_rot = std::max(worst_rot, rotation_distance(a, b));
    const Pose fa = own->fk(q, "end_effector_flange_link"), fb = real->fk(q, "end_effector_flange_link");
    worst_flange = std::max(worst_flange, position_distance(fa, fb));
  }
  EXPECT_LT(worst_pos, 1e-3);
  EXPECT_LT(worst_rot, 0.01);
  EXPECT_LT(worst_flange, 1e-3);
  RecordProperty("worst_position_error_m", std::to_string(worst_pos));
}

TEST(RobotModel, FkAtZeroMatchesHandComputedFigures) {
  auto m = RobotModel::load(default_robot_urdf());
  const JointVector zero(6, 0.0);
  // Offsets from the OMY-F3M figures: z = 0.1715 + 0.247 + 0.2195 + 0.1155,
  // y = -0.1215 + 0.1215 - 0.113 - 0.103.
  const Pose f = m->fk_flange(zero);
  EXPECT_NEAR(f.translation().x(), 0.0, 1e-9);
  EXPECT_NEAR(f.translation().y(), -0.216, 1e-9);
  EXPECT_NEAR(f.translation().z(), 0.7535, 1e-9);
  // Joint 1 about z by 90 deg turns the flange offset from -y to +x.
  JointVector q = zero;
  q[0] = std::numbers::pi / 2;
  EXPECT_NEAR(m->fk_flange(q).translation().x(), 0.216, 1e-9);
}

TEST(RobotModel, GraspAndCameraFramesFollowTheConventions) {
  auto m = RobotModel::load(default_robot_urdf());
  const Pose Tf_grasp = m->T_flange("grasp_link");
  // grasp z = approach = flange -y; origin 0.141 m out, as end_effector_link.
  EXPECT_LT((Tf_grasp.linear().col(2) - Vec3(0, -1, 0)).norm(), 1e-9);
  EXPECT_LT((Tf_grasp.translation() - Vec3(0, -0.141, 0)).norm(), 1e-9);
  const Pose Tf_cam = m->T_flange(m->camera_link());
  EXPECT_LT((Tf_cam.linear().col(2) - Vec3(0, -1, 0)).norm(), 1e-9);  // looks along the approach
  EXPECT_GT(Tf_cam.translation().z(), 0.04);                           // mounted above the gripper
  EXPECT_THROW(m->T_flange("link3"), std::runtime_error);
}

TEST(RobotModel, LimitViolationsAreExplained) {
  auto m = RobotModel::load(default_robot_urdf());
  JointVector q(6, 0.0);
  EXPECT_FALSE(m->limit_violation(q));
  q[2] = 7.0;
  const auto r = m->limit_violation(q);
  ASSERT_TRUE(r);
  EXPECT_NE(r->find("joint3 = 7.000 rad is outside [-6.283, 6.283]"), std::string::npos) << *r;
  EXPECT_TRUE(m->limit_violation(JointVector(5, 0.0)));
  q[2] = std::nan("");
  EXPECT_TRUE(m->limit_violation(q));
  EXPECT_THROW(m->fk(JointVector(3, 0.0), "link6"), std::runtime_error);
  EXPECT_THROW(m->fk(JointVector(6, 0.0), "no_such_link"), std::runtime_error);
}

TEST(RobotModel, GripperMimicMovesBothFingers) {
  auto m = RobotModel::load(default_robot_urdf());
  const JointVector zero(6, 0.0);
  const double w = 0.06;
  const double v = m->gripper_value_for_width(w);
  const Pose g = m->fk_grasp(zero);
  const Pose r = m->fk(zero, "gripper_finger_r", v), l = m->fk(zero, "gripper_finger_l", v);
  // Finger frames sit at the inner faces: +-w/2 along the grasp y axis.
  EXPECT_NEAR((g.inverse() * r).translation().y(), w / 2, 1e-9);
  EXPECT_NEAR((g.inverse() * l).translation().y(), -w / 2, 1e-9);
}

TEST(RobotModel, FkOfAllLinksIsBitForBitEachLinksFk) {
  // fk_all walks the tree once; collision checks and fk() must agree to the bit
  // (plans are compared byte for byte).
  auto m = RobotModel::load(default_robot_urdf());
  const auto names = m->link_names();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), grip(0.0, 0.05);
  for (int k = 0; k < 20; ++k) {
    JointVector q(m->dof());
    for (double& x : q) x = angle(rng);
    const double g = grip(rng);
    const auto all = m->fk_all(q, g);
    ASSERT_EQ(all.size(), names.size());
    for (size_t i = 0; i < names.size(); ++i)
      EXPECT_EQ(all[i].matrix(), m->fk(q, names[i], g).matrix()) << names[i];
  }
  EXPECT_THROW(m->fk_all(JointVector(5, 0.0)), std::runtime_error);
}

TEST(RobotModel, BrokenInputsAreRefusedWithReasons) {
  EXPECT_THROW(RobotModel::load("/nonexistent.urdf"), std::runtime_error);
  RobotModelConfig c;
  c.flange_link = "no_flange";
  EXPECT_THROW(RobotModel::load(default_robot_urdf(), c), std::runtime_error);
}

namespace {
std::string load_error(const std::string& path) {
  try {
    RobotModel::load(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "loaded";
}
std::filesystem::path temp_urdf(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()) + ".urdf");
  std::ofstream(p) << text;
  return p;
}
}  // namespace

// The maxima (1 MiB, 256 links, 256 joints) are refused with the file's name
// before the tree is walked; a FIFO is never opened.
TEST(RobotModel, OversizedOrHugeOrSpecialUrdfIsRefusedNamingTheFile) {
  std::string big = "<robot name=\"r\"><link name=\"l0\"/><!--" + std::string(1u << 20, 'x') + "--></robot>";
  const auto too_big = temp_urdf("bcse-big", big);
  EXPECT_NE(load_error(too_big).find("URDF '" + too_big.string() + "' is " + std::to_string(big.size()) +
                                     " bytes; a robot model is read only up to 1048576 bytes (1 MiB)"),
            std::string::npos)
      << load_error(too_big);

  std::string chain = "<robot name=\"r\"><link name=\"l0\"/>";
  for (int i = 1; i < 300; ++i)
    chain += "<link name=\"l" + std::to_string(i) + "\"/><joint name=\"j" + std::to_string(i) +
             "\" type=\"fixed\"><parent link=\"l" + std::to_string(i - 1) + "\"/><child link=\"l" + std::to_string(i) +
             "\"/></joint>";
  const auto many = temp_urdf("bcse-many-links", chain + "</robot>");
  EXPECT_NE(load_error(many).find("URDF '" + many.string() +
                                  "' has 300 links and 299 joints; a robot model has at most 256 links and 256 joints"),
            std::string::npos)
      << load_error(many);

  const auto fifo = std::filesystem::temp_directory_path() / ("bcse-fifo-" + std::to_string(::getpid()) + ".urdf");
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_EQ(load_error(fifo), "URDF '" + fifo.string() + "' is not a regular file");
  for (const auto& p : {too_big, many, fifo}) std::filesystem::remove(p);
}
