#include "breyer_ig.hpp"

#include "../../../tests/support/grid_map.hpp"

#include <bcse/testing.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace bcse;
using bcse::testing::GridMap;

namespace {

// 20^3 cells of 1 cm, unobserved. Layers z = 10, 11: observed rear side (sdf -1 cm);
// z = 9: observed but deeper than the truncation. Over x < 10 an observed free layer
// (z = 12, sdf +2 cm) sits right on the rear side: rays there cross a sign change and stop.
GridMap rear_side_map() {
  VoxelGrid g = GridMap::make(Vec3(0, 0, 0), 0.01, 20, 20, 20, Cell::Unknown);
  g.sdf.assign(g.lattice.size(), std::numeric_limits<float>::quiet_NaN());
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) {
      g.sdf[g.lattice.index(x, y, 9)] = -0.05f;
      g.sdf[g.lattice.index(x, y, 10)] = -0.01f;
      g.sdf[g.lattice.index(x, y, 11)] = -0.01f;
      if (x < 10) g.sdf[g.lattice.index(x, y, 12)] = 0.02f;
    }
  return GridMap(std::move(g));
}

// Looking straight down from above the plane x = 0.10 (so no ray crosses it).
RgbdFrame camera_above() {
  RgbdFrame f;
  f.intrinsics = {80, 80, 200.0, 200.0, 40.25, 40.0, 0.1, 0.7};
  f.T_base_camera.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  f.T_base_camera.translation() = Vec3(0.10, 0.09, 0.5);
  return f;
}

OrientedBox3 box_cells(Vec3 lo, Vec3 hi) {  // in cell units of 1 cm
  OrientedBox3 b;
  b.center = 0.01 * 0.5 * (lo + hi);
  b.extents = 0.01 * (hi - lo) - Vec3::Constant(1e-6);
  return b;
}

}  // namespace

TEST(BreyerIg, CountsTheRearSideVoxelsAHandCountGives) {
  const GridMap map = rear_side_map();
  const VoxelGrid g = map.grid();
  // Box over cells x 3..14, y 3..14, z 9..11. Seen: x 10..14 (5) x y 3..14 (12) x z 10..11 (2)
  // = 120. Not counted: z = 9 (below -trunc), x < 10 (behind an observed sign change).
  const OrientedBox3 box = box_cells(Vec3(3, 3, 9), Vec3(15, 15, 12));
  views::BreyerOptions o;
  o.downsample = 1;
  o.step_voxels = 0.25;
  std::vector<std::uint32_t> stamp;
  EXPECT_EQ(views::breyer_gain(g, box, camera_above().intrinsics, camera_above().T_base_camera, o, stamp, 1), 120);
  // Removing the free layer opens x 3..9 too: 12 x 12 x 2.
  VoxelGrid open = g;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 10; ++x) open.sdf[open.lattice.index(x, y, 12)] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(views::breyer_gain(open, box, camera_above().intrinsics, camera_above().T_base_camera, o, stamp, 2), 288);
}

TEST(BreyerIg, StageRanksByGainAndNeedsSignedDistances) {
  auto h = bcse::testing::StageHarness::of<views::BreyerIg>({{"downsample", "1"}, {"step_voxels", "0.25"}});
  ViewCandidate above, away;
  above.T_base_camera = camera_above().T_base_camera;
  away.T_base_camera = above.T_base_camera;
  away.T_base_camera.linear() = Mat3::Identity();  // looking up, at nothing
  const auto box = box_cells(Vec3(3, 3, 9), Vec3(15, 15, 12));
  auto out = h.run("score", {{"views", Value::make(ViewList{away, above})},
                             {"map", Value::share<Map>(std::make_shared<GridMap>(rear_side_map()))},
                             {"box", Value::make(box)},
                             {"frame", Value::make(camera_above())}});
  EXPECT_DOUBLE_EQ(out.at("best_score").as<double>(), 120.0);
  EXPECT_DOUBLE_EQ(out.at("ranked").as<ViewList>().back().score, 0.0);

  // With Breyer et al.'s stop rule, views under 10 voxels are dropped.
  auto stop = bcse::testing::StageHarness::of<views::BreyerIg>({{"downsample", "1"}, {"step_voxels", "0.25"}, {"min_gain", "10"}});
  auto kept = stop.run("score", {{"views", Value::make(ViewList{away, above})},
                                 {"map", Value::share<Map>(std::make_shared<GridMap>(rear_side_map()))},
                                 {"box", Value::make(box)},
                                 {"frame", Value::make(camera_above())}});
  EXPECT_EQ(kept.at("ranked").as<ViewList>().size(), 1u);
  auto gone = stop.run("score", {{"views", Value::make(ViewList{away})},
                                 {"map", Value::share<Map>(std::make_shared<GridMap>(rear_side_map()))},
                                 {"box", Value::make(box)},
                                 {"frame", Value::make(camera_above())}});
  EXPECT_TRUE(gone.at("none").as<bool>());

  GridMap no_sdf(GridMap::make(Vec3(0, 0, 0), 0.01, 4, 4, 4, Cell::Unknown));
  try {
    h.run("score", {{"views", Value::make(ViewList{above})},
                    {"map", Value::share<Map>(std::make_shared<GridMap>(no_sdf))},
                    {"box", Value::make(box)},
                    {"frame", Value::make(camera_above())}});
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("signed distances"), std::string::npos);
  }
}
