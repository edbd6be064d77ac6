// Every shipped scene plays to its logged final state, and its targets are visible or hidden in the
// initial observation as its set says (checked with the instance and part masks). What the arm can
// do in them (observation pose, grasps, reachable views) is robot/reach/tests/test_scene_reach.cpp.
#include "outcomes.hpp"

#include <bcse/world/ground_truth.hpp>
#include <bcse/world/world.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace bcse::world;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> shipped_scenes() {
  std::vector<std::string> out{"default.yaml"};
  for (const char* set : {"visible", "occluded", "heavy_occlusion"})
    for (const auto& e : fs::directory_iterator(fs::path(BCSE_SCENES_DIR) / set))
      if (e.path().extension() == ".yaml") out.push_back(std::string(set) + "/" + e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

class ShippedScene : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST(ShippedScenes, SetsHaveThePaperProtocolSizes) {
  auto count = [](const char* set, std::size_t& scenes, std::size_t& queries) {
    scenes = queries = 0;
    for (const auto& e : fs::directory_iterator(fs::path(BCSE_SCENES_DIR) / set))
      if (e.path().extension() == ".yaml") ++scenes, queries += load_scene(e.path()).queries.size();
  };
  std::size_t s = 0, q = 0;
  count("visible", s, q);
  EXPECT_EQ(s, 4u);
  EXPECT_EQ(q, 10u);
  count("occluded", s, q);
  EXPECT_EQ(s, 10u);
  EXPECT_EQ(q, 20u);
  count("heavy_occlusion", s, q);
  EXPECT_EQ(s, 4u);
}

TEST_P(ShippedScene, PlaysToItsFinalStateWithTargetsAsItsSetSays) {
  const fs::path path = fs::path(BCSE_SCENES_DIR) / GetParam();
  const std::string set = path.parent_path().filename().string();
  auto scene = std::make_shared<const Scene>(load_scene(path));
  World world(*scene);
  // Written positions are where things start: nothing overlaps and gets pushed while settling.
  for (std::size_t i = 0; i < scene->bodies.size(); ++i) {
    const double moved = (world.pose(static_cast<int>(i)).translation() - scene->bodies[i].pose.translation()).head<2>().norm();
    EXPECT_LT(moved, 0.015) << scene->bodies[i].name << " moved while the scene settled";
  }
  HistoryOptions ho;
  ho.render_video = false;  // the outcome and the initial view are what is checked here
  auto history = std::make_shared<const History>(world.play_history(ho));
  for (const auto& m : test::event_outcome_problems(*scene, *history)) ADD_FAILURE() << m;
  EXPECT_TRUE(world.physics().at_rest());
  ASSERT_FALSE(scene->queries.empty());
  GroundTruth gt(scene, history);
  const std::size_t last = gt.frame_count() - 1;
  for (const auto& q : scene->queries) {
    SCOPED_TRACE(q.id + ": " + q.instruction);
    const std::size_t px = gt.target_pixels(q.id, last);
    const bool want_visible = q.expect_visible.value_or(true);
    if (set == "visible") {
      EXPECT_TRUE(want_visible);
    }
    if (set == "occluded" || set == "heavy_occlusion") {
      EXPECT_FALSE(want_visible);
    }
    if (want_visible) EXPECT_GE(px, 60u);
    else EXPECT_EQ(px, 0u);
    const TargetTruth t = gt.target(q.id);
    EXPECT_GT(t.box.extents.minCoeff(), 0.0);
    // heavy_occlusion: the target stands in a cabinet (world/README.md); the top view and the
    // share of hemisphere views that show it are the arm's check (HeavyOcclusionScenesMeetThe-
    // HeavyCriteria in robot/reach/tests).
    // That hidden targets can be found from views the arm reaches, and grasped, is checked with
    // the arm itself in robot/reach/tests/test_scene_reach.cpp.
  }
}

INSTANTIATE_TEST_SUITE_P(All, ShippedScene, ::testing::ValuesIn(shipped_scenes()),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           std::string n = i.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });
