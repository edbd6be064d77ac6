#include "belief_topdown.hpp"

#include "../../../tests/support/grid_map.hpp"

#include <bcse/testing.hpp>
#include <gtest/gtest.h>

#include <filesystem>

using namespace bcse;
using bcse::testing::GridMap;

namespace {
struct Scene {
  VoxelGrid grid = GridMap::make(Vec3(0, 0, 0), 0.01, 20, 10, 5, Cell::Free);
  Belief belief;
  Scene() {
    std::vector<std::int64_t> cells;
    std::vector<double> w;
    for (int z = 1; z < 5; ++z)
      for (int x = 10; x < 20; ++x) {
        const auto i = grid.lattice.index(x, 5, z);
        grid.cells[i] = Cell::Unknown;
        cells.push_back(i);
        w.push_back(x == 15 ? 10.0 : 1.0);
      }
    std::sort(cells.begin(), cells.end());
    belief = make_belief(grid.lattice, cells, w, {});
  }
};
int sum(const ColorImage& img, int x, int y) { return img.at(x, y, 0) + img.at(x, y, 1) + img.at(x, y, 2); }
}  // namespace

TEST(BeliefTopdown, HotWhereTheMassIs) {
  Scene s;
  const ColorImage img = viz::draw_topdown(s.belief, s.grid, nullptr, nullptr, nullptr, 4, 0.0);
  ASSERT_EQ(img.width, 80);
  ASSERT_EQ(img.height, 40);
  // Row y = 5 (picture rows 16..19, y grows downwards): column 15 holds the peak
  // (bright yellow), 12 a tenth of it (dark red), 5 no mass (the free-space colour).
  const int row = 40 - 6 * 4 + 1;
  EXPECT_EQ(img.at(5 * 4 + 2, row, 0), 215);
  EXPECT_GT(img.at(15 * 4 + 2, row, 0), 240);
  EXPECT_GT(sum(img, 15 * 4 + 2, row), sum(img, 12 * 4 + 2, row) + 200);
  EXPECT_LT(img.at(12 * 4 + 2, row, 1), 120);
}

TEST(BeliefTopdown, WritesOnePngPerStepAndMarksTruthPictures) {
  Scene s;
  auto h = bcse::testing::StageHarness::of<viz::BeliefTopdown>();
  auto map = std::make_shared<GridMap>(s.grid);
  ViewCandidate v;
  v.T_base_camera.translation() = Vec3(0.1, 0.05, 0.3);
  v.score = 1;
  std::map<std::string, Value> in{{"belief", Value::make(s.belief)}, {"map", Value::share<Map>(map)},
                                  {"views", Value::make(ViewList{v})}, {"best", Value::make(v)}};
  const std::string first = h.run("draw", in).at("picture").as<std::string>();
  in["box"] = Value::make(OrientedBox3{});
  const std::string second = h.run("draw", in).at("picture").as<std::string>();
  EXPECT_TRUE(std::filesystem::exists(first));
  EXPECT_TRUE(std::filesystem::exists(second));
  EXPECT_EQ(std::filesystem::path(first).filename().string().rfind("eval_", 0), std::string::npos);
  EXPECT_EQ(std::filesystem::path(second).filename().string().rfind("eval_", 0), 0u);
  EXPECT_NE(std::filesystem::path(second).filename().string().find("_01.png"), std::string::npos);
}
