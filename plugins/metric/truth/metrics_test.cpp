#include "metrics.hpp"

#include <bcse/ground_truth.hpp>
#include <bcse/roles/belief.hpp>
#include <bcse/testing.hpp>
#include <gtest/gtest.h>

using namespace bcse;

namespace {
// A 10 x 4 x 2 cm box at (0.5, 0, 0.1), turned 90 degrees about z.
class OneBox : public GroundTruth {
 public:
  EventRecord events() const override { return {}; }
  std::string target() const override { return "cup"; }
  OrientedBox3 target_box() const override {
    OrientedBox3 b;
    b.center = Vec3(0.5, 0, 0.1);
    b.rotation = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
    b.extents = Vec3(0.10, 0.04, 0.02);
    return b;
  }
  int mask_id(const std::string&) const override { return 0; }
  std::optional<MaskImage> instance_mask(double) const override { return std::nullopt; }
  std::optional<MaskImage> part_mask(double) const override { return std::nullopt; }
  std::optional<bcse::OrientedBox3> target_box_at(double) const override { return std::nullopt; }
  std::optional<bcse::Pose> instance_pose(int, double) const override { return std::nullopt; }
  std::string grasped() const override { return grasped_; }
  std::string grasped_;
};

std::map<std::string, Value> at(double x, double y, bool valid = true) {
  return {{"point", Value::make(Vec3(x, y, 0.1))}, {"valid", Value::make(valid)}};
}
}  // namespace

TEST(LocalizationMetric, InsideTheRotatedBoxOnly) {
  OneBox gt;
  auto h = bcse::testing::StageHarness::of<metric::Localization>();
  h.set_ground_truth(&gt);
  // Rotated: the 10 cm side runs along y.
  EXPECT_TRUE(h.run("check", at(0.5, 0.04)).at("inside").as<bool>());
  EXPECT_FALSE(h.run("check", at(0.54, 0.0)).at("inside").as<bool>());
  EXPECT_NEAR(h.run("check", at(0.5, 0.04)).at("distance").as<double>(), 0.04, 1e-12);
  EXPECT_FALSE(h.run("check", at(0.5, 0.0, false)).at("inside").as<bool>());
  EXPECT_EQ(h.run("check", at(0.5, 0.0, false)).at("distance").as<double>(), -1.0);
}

TEST(LocalizationMetric, MarginWidensTheBox) {
  OneBox gt;
  auto h = bcse::testing::StageHarness::of<metric::Localization>({{"margin", "0.03"}});
  h.set_ground_truth(&gt);
  EXPECT_TRUE(h.run("check", at(0.54, 0.0)).at("inside").as<bool>());
}

TEST(GraspMetric, TheTargetOrItsRequestedPartMustBeLifted) {
  EXPECT_TRUE(metric::GraspSuccess::matches("mug", "mug.handle"));
  EXPECT_TRUE(metric::GraspSuccess::matches("mug.handle", "mug.handle"));
  EXPECT_FALSE(metric::GraspSuccess::matches("mug.handle", "mug.body"));
  EXPECT_FALSE(metric::GraspSuccess::matches("mug", "mugs"));
  EXPECT_FALSE(metric::GraspSuccess::matches("mug", ""));
  OneBox gt;
  auto h = bcse::testing::StageHarness::of<metric::GraspSuccess>();
  h.set_ground_truth(&gt);  // target "cup"
  gt.grasped_ = "cup";
  EXPECT_TRUE(h.run("check", {{"lifted", Value::make(true)}}).at("success").as<bool>());
  EXPECT_FALSE(h.run("check", {{"lifted", Value::make(false)}}).at("success").as<bool>());
  gt.grasped_ = "pear";
  auto out = h.run("check", {{"lifted", Value::make(true)}});
  EXPECT_FALSE(out.at("success").as<bool>());
  EXPECT_EQ(out.at("grasped").as<std::string>(), "pear");
  EXPECT_EQ(out.at("cause").as<std::string>(), "lifted pear, not the target cup");
  // Otherwise the driver's account stands.
  const auto held = [&](bool lifted) {
    return h.run("check", {{"lifted", Value::make(lifted)}, {"reason", Value::make(std::string("the driver's words"))}})
        .at("cause")
        .as<std::string>();
  };
  EXPECT_EQ(held(false), "the driver's words");
  gt.grasped_ = "cup";
  EXPECT_EQ(held(true), "the driver's words");
}

TEST(BeliefMassMetric, MassInTheTrueBoxAndWhetherItRoseAtEveryStep) {
  OneBox gt;  // the box around (0.5, 0, 0.1)
  auto h = bcse::testing::StageHarness::of<metric::BeliefMass>();
  h.set_ground_truth(&gt);
  VoxelLattice L;
  L.origin = Vec3(0.495, -0.005, 0.095);  // cell 0's centre is the box centre, cell 9's 9 cm off it
  L.voxel = 0.01;
  L.nx = 10, L.ny = 1, L.nz = 1;
  const auto step = [&](double inside, double outside) {
    return h.run("track", {{"belief", Value::make(make_belief(L, {0, 9}, {inside, outside}, {}))}});
  };
  auto out = step(1, 1);
  EXPECT_DOUBLE_EQ(out.at("mass").as<double>(), 0.5);
  EXPECT_TRUE(out.at("rising").as<bool>());  // nothing to compare the first with
  EXPECT_TRUE(step(3, 1).at("rising").as<bool>());
  out = step(2, 1);  // 0.75 -> 0.667
  EXPECT_NEAR(out.at("mass").as<double>(), 2.0 / 3.0, 1e-12);
  EXPECT_FALSE(out.at("rising").as<bool>());
  EXPECT_FALSE(step(5, 1).at("rising").as<bool>());  // once fallen, the episode's answer stays
  h.reset();
  step(1, 1);
  EXPECT_TRUE(step(1.5, 1).at("rising").as<bool>());
  EXPECT_FALSE(step(1.5, 1).at("rising").as<bool>());  // equal is not a rise
}
