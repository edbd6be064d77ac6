#include "belief_visibility.hpp"

#include "../../../tests/support/grid_map.hpp"

#include <bcse/testing.hpp>
#include <gtest/gtest.h>

using namespace bcse;
using bcse::testing::GridMap;

namespace {

// 40 x 20 x 30 cells of 1 cm, free, with two equal hypothesis blocks A (x 5..9) and
// B (x 30..34) on the table. Over B an unknown slab (z 15..19) that is not in Omega.
struct Scene {
  VoxelGrid grid = GridMap::make(Vec3(0, 0, 0), 0.01, 40, 20, 30, Cell::Free);
  Belief belief;
  Scene() {
    std::vector<std::int64_t> cells;
    for (int z = 0; z < 5; ++z)
      for (int y = 5; y < 15; ++y)
        for (int x : {5, 6, 7, 8, 9, 30, 31, 32, 33, 34}) {
          grid.cells[grid.lattice.index(x, y, z)] = Cell::Unknown;
          cells.push_back(grid.lattice.index(x, y, z));
        }
    std::sort(cells.begin(), cells.end());
    for (int z = 15; z < 20; ++z)
      for (int y = 0; y < 20; ++y)
        for (int x = 25; x < 40; ++x) grid.cells[grid.lattice.index(x, y, z)] = Cell::Unknown;
    belief = make_belief(grid.lattice, cells, std::vector<double>(cells.size(), 1.0), {});
  }
};

RgbdFrame camera() {
  RgbdFrame f;
  f.intrinsics = {32, 24, 60.0, 60.0, 16.0, 12.0, 0.05, 3.0};
  return f;
}

Pose down_at(double x, double y, double z) {
  Pose T = Pose::Identity();
  T.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  T.translation() = Vec3(x, y, z);
  return T;
}

}  // namespace

TEST(BeliefVisibility, UnknownSpaceOnTheWayLowersTheScoreOnlyWithTransmittance) {
  Scene s;
  const auto k = camera().intrinsics;
  const Pose a = down_at(0.075, 0.10, 0.28), b = down_at(0.325, 0.10, 0.28);
  LookAhead on;
  on.sigma_t = 5.0;
  const double sa = lookahead_score(s.belief, s.grid, k, a, on), sb = lookahead_score(s.belief, s.grid, k, b, on);
  EXPECT_GT(sa, 0.0);
  EXPECT_LT(sb, sa * 0.9);
  LookAhead off = on;
  off.sigma_t = 0.0;
  EXPECT_NEAR(lookahead_score(s.belief, s.grid, k, a, off), lookahead_score(s.belief, s.grid, k, b, off), 1e-9 * sa);
}

TEST(BeliefVisibility, AViewThatSeesNoBeliefMassScoresZero) {
  Scene s;
  LookAhead o;
  // Above the free middle (x 15..25) of the table, far from both blocks.
  EXPECT_EQ(lookahead_score(s.belief, s.grid, camera().intrinsics, down_at(0.20, 0.10, 0.12), o), 0.0);
  // Looking up, away from the table.
  Pose up = Pose::Identity();
  up.translation() = Vec3(0.075, 0.10, 0.1);
  EXPECT_EQ(lookahead_score(s.belief, s.grid, camera().intrinsics, up, o), 0.0);
}

TEST(BeliefVisibility, ScoreIsTheIntegralWhateverTheRayDensity) {
  Scene s;
  LookAhead coarse, fine;
  coarse.rays_x = 16;
  fine.rays_x = 128;
  const Pose a = down_at(0.075, 0.10, 0.28);
  const double c = lookahead_score(s.belief, s.grid, camera().intrinsics, a, coarse);
  const double f = lookahead_score(s.belief, s.grid, camera().intrinsics, a, fine);
  EXPECT_NEAR(c, f, 0.05 * f);
  // The whole block A (half the mass) is in view with T = 1 (no unknown above it,
  // but its own cells): S <= 0.5 (1 - L^-), and close to it.
  const double gain = 1 - negative_likelihood(Evidence::Free, s.belief.model);
  EXPECT_LE(f, 0.5 * gain * 1.02);
  EXPECT_GT(f, 0.5 * gain * 0.6);
}

TEST(BeliefVisibility, StageRanksBestFirstAndHonoursItsSwitches) {
  Scene s;
  auto map = std::make_shared<GridMap>(s.grid);
  ViewCandidate va, vb, vnone;
  va.T_base_camera = down_at(0.075, 0.10, 0.28);
  vb.T_base_camera = down_at(0.325, 0.10, 0.28);
  vnone.T_base_camera = down_at(0.20, 0.10, 0.12);
  s.belief.model.sigma_t = 5.0;
  auto in = [&](ViewList v) {
    return std::map<std::string, Value>{{"views", Value::make(std::move(v))}, {"map", Value::share<Map>(map)},
                                        {"belief", Value::make(s.belief)}, {"frame", Value::make(camera())}};
  };
  auto h = bcse::testing::StageHarness::of<views::BeliefVisibility>();
  auto out = h.run("score", in({vnone, vb, va}));
  const auto& r = out.at("ranked").as<ViewList>();
  ASSERT_EQ(r.size(), 3u);
  EXPECT_TRUE(r[0].T_base_camera.isApprox(va.T_base_camera));
  EXPECT_EQ(r[2].score, 0.0);
  EXPECT_FALSE(out.at("none").as<bool>());

  auto flat = bcse::testing::StageHarness::of<views::BeliefVisibility>({{"transmittance", "false"}});
  auto o2 = flat.run("score", in({va, vb}));
  const auto& r2 = o2.at("ranked").as<ViewList>();
  EXPECT_NEAR(r2[0].score, r2[1].score, 1e-9 * r2[0].score);

  // Without belief weights, cleared hypotheses drop out: clear block A.
  for (std::size_t i = 0; i < s.belief.size(); ++i)
    if (s.belief.point(i).x() < 0.2) s.belief.cleared[i] = 1;
  auto uni = bcse::testing::StageHarness::of<views::BeliefVisibility>({{"belief_weights", "false"}});
  auto o3 = uni.run("score", in({va, vb}));
  EXPECT_TRUE(o3.at("best").as<ViewCandidate>().T_base_camera.isApprox(vb.T_base_camera));
  EXPECT_EQ(o3.at("ranked").as<ViewList>()[1].score, 0.0);

  auto empty = h.run("score", in({}));
  EXPECT_TRUE(empty.at("none").as<bool>());
}
