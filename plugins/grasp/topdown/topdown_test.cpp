#include "topdown.hpp"

#include <bcse/testing.hpp>
#include <gtest/gtest.h>

using namespace bcse;

TEST(TopDownGrasp, ApproachesDownBelowThePointWithSpreadClosingAxes) {
  auto h = bcse::testing::StageHarness::of<grasp::TopDown>({{"depth", "0.03"}, {"directions", "3"}});
  const auto grasps = h.run("propose", {{"point", Value::make(Vec3(0.4, -0.1, 0.12))}}).at("grasps").as<GraspList>();
  ASSERT_EQ(grasps.size(), 3u);
  for (size_t k = 0; k < grasps.size(); ++k) {
    const Pose& T = grasps[k].T_base_grasp;
    EXPECT_TRUE(T.linear().isUnitary(1e-12));
    EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
    EXPECT_TRUE(T.linear().col(2).isApprox(Vec3(0, 0, -1)));
    EXPECT_TRUE(T.translation().isApprox(Vec3(0.4, -0.1, 0.09)));
    const double yaw = std::atan2(T.linear()(1, 1), T.linear()(0, 1));
    EXPECT_NEAR(yaw, M_PI * k / 3, 1e-12);
    EXPECT_DOUBLE_EQ(grasps[k].width, 0.1);
  }
  EXPECT_GT(grasps[0].score, grasps[2].score);
}

TEST(TopDownGrasp, GraspCentreStaysAboveTheTable) {
  auto h = bcse::testing::StageHarness::of<grasp::TopDown>({{"depth", "0.03"}, {"min_height", "0.035"}});
  const auto grasps = h.run("propose", {{"point", Value::make(Vec3(0.3, 0.0, 0.02))}}).at("grasps").as<GraspList>();
  for (const auto& g : grasps) EXPECT_DOUBLE_EQ(g.T_base_grasp.translation().z(), 0.035);
}
