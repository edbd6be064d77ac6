// Every shipped scene is solvable by the arm, checked the way the pipeline runs it: the
// observation pose the driver holds (the scene's own, never moved), a feasible grasp of every
// target from the fixed candidate set, at least three reachable views that see a hidden target
// (the driver's planning check), a visible target visible from the pose used.
#include <bcse/reach/scene_reach.hpp>
#include <bcse/robot/observation_pose.hpp>
#include <bcse/robot/robot_model.hpp>
#include <bcse/world/scene.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <unistd.h>

using namespace bcse;
namespace fs = std::filesystem;

namespace {

/// Every shipped scene; without `heavy`, those of heavy_occlusion/ are left to the heavy test,
/// which checks the same and more on them.
std::vector<std::string> shipped_scenes(bool heavy = true) {
  std::vector<std::string> out{"default.yaml"};
  for (const char* set : {"visible", "occluded", "heavy_occlusion"})
    if (heavy || std::string(set) != "heavy_occlusion")
      for (const auto& e : fs::directory_iterator(fs::path(BCSE_SCENES_DIR) / set))
        if (e.path().extension() == ".yaml") out.push_back(std::string(set) + "/" + e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

class ShippedSceneReach : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(ShippedSceneReach, EveryQueryIsSolvableByTheArm) {
  const fs::path path = fs::path(BCSE_SCENES_DIR) / GetParam();
  reach::ReachOptions o;
  const reach::SceneReach r = reach::check_scene_reach(path, o);
  std::cout << reach::format_reach(r);
  ASSERT_TRUE(r.observation_ok) << r.observation_reason;
  // The arm holds the scene's pose itself (nothing was moved).
  const auto file = world::load_scene(path);
  EXPECT_LT(robot::position_distance(r.T_observation, file.T_base_camera), 1e-4);
  ASSERT_EQ(r.queries.size(), file.queries.size());
  for (const auto& q : r.queries) {
    SCOPED_TRACE(q.id + " " + q.target);
    EXPECT_GE(q.grasps_feasible, 1) << q.grasp_failure;
    if (q.expect_visible) {
      EXPECT_GE(q.initial_pixels, o.min_visible_pixels);
    } else {
      EXPECT_EQ(q.initial_pixels, 0u);
      EXPECT_GE(q.views_seen, 3);
    }
    for (const auto& p : q.problems) ADD_FAILURE() << p;
  }
}

INSTANTIATE_TEST_SUITE_P(All, ShippedSceneReach, ::testing::ValuesIn(shipped_scenes(false)),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           std::string n = i.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

// Issue 7's heavy criteria, the check `bcse scene check --reach --heavy` makes: the target in its
// cabinet (world/README.md) is hidden from the observation pose and from a top view, shown by at
// most 20 of 100 reachable hemisphere views, yet seen by 3 reachable views and grasped top-down.
TEST(SceneReach, HeavyOcclusionScenesMeetTheHeavyCriteria) {
  int scenes = 0;
  for (const auto& f : shipped_scenes()) {
    if (f.rfind("heavy_occlusion/", 0) != 0) continue;
    ++scenes;
    reach::ReachOptions o;
    o.heavy = true;
    o.hemisphere_views = 100;
    const fs::path path = fs::path(BCSE_SCENES_DIR) / f;
    const reach::SceneReach r = reach::check_scene_reach(path, o);
    std::cout << reach::format_reach(r);
    ASSERT_TRUE(r.observation_ok) << r.observation_reason;
    // The plain checks of EveryQueryIsSolvableByTheArm, which leaves these scenes to this test.
    const auto file = world::load_scene(path);
    EXPECT_LT(robot::position_distance(r.T_observation, file.T_base_camera), 1e-4);
    ASSERT_EQ(r.queries.size(), file.queries.size());
    for (const auto& q : r.queries) {
      SCOPED_TRACE(f + " " + q.id);
      EXPECT_FALSE(q.expect_visible);
      EXPECT_EQ(q.initial_pixels, 0u);
      EXPECT_EQ(q.top_view_pixels, 0u);
      EXPECT_EQ(q.hemisphere_reachable, 100);
      EXPECT_LE(q.hemisphere_showing, 20);
      EXPECT_GE(q.views_seen, 3);
      EXPECT_GE(q.grasps_feasible, 1) << q.grasp_failure;
      for (const auto& p : q.problems) ADD_FAILURE() << p;
    }
  }
  EXPECT_EQ(scenes, 4);
}

// A visible target is checked from the observation pose alone, which looks along +x: of the
// can's top-down grasps, those closing across that view see both fingers' space; those closing
// along it put a finger in the can's shadow, where a method that keeps its fingers out of
// unknown space cannot plan it.
TEST(SceneReach, AGraspWithAFingerInTheTargetsShadowIsNotObservable) {
  reach::ReachOptions o;
  o.stop_early = false;
  const reach::SceneReach r = reach::check_scene_reach(fs::path(BCSE_SCENES_DIR) / "visible/visible_1.yaml", o);
  ASSERT_FALSE(r.queries.empty());
  const reach::QueryReach& q = r.queries.front();
  ASSERT_EQ(q.target, "red_can");
  const auto line = [&](const std::string& name) {
    for (const auto& l : q.observability)
      if (l.rfind("grasp " + name + " ", 0) == 0) return l;
    return std::string("(not feasible)");
  };
  for (const char* across : {"top yaw 90", "top yaw 270"}) EXPECT_NE(line(across).find(" observable:"), std::string::npos) << line(across);
  for (const char* along : {"top yaw 0", "top yaw 180"}) EXPECT_NE(line(along).find("NOT observable"), std::string::npos) << line(along);
  EXPECT_GE(q.grasps_observable, 2);
  EXPECT_LT(q.grasps_observable, q.grasps_feasible);
}

// The wrist camera is a stereo pair: a point the right imager cannot see has no depth. In
// heavy_occlusion_2 the one feasible grasp's front finger hangs in the slot behind the cabinet's
// front board, which the views as sampled lose to that occlusion band; the same views turned
// about their optical axis (the roll is free) turn the band with the baseline and show it.
TEST(SceneReach, TheCamerasRollDecidesWhetherAHeavyGraspIsObservable) {
  const fs::path path = fs::path(BCSE_SCENES_DIR) / "heavy_occlusion/heavy_occlusion_2.yaml";
  reach::ReachOptions o;  // as `bcse scene check --reach --heavy --grasps` asks
  o.hemisphere_views = 100;
  o.stop_early = false;
  const auto observable = [&](int rolls) {
    o.observe_rolls = rolls;
    const reach::SceneReach r = reach::check_scene_reach(path, o);
    EXPECT_EQ(r.queries.size(), 1u);
    const reach::QueryReach& q = r.queries.at(0);
    EXPECT_EQ(q.grasp_found, "top yaw 180");
    EXPECT_EQ(q.observability.size(), 1u);
    std::cout << (q.observability.empty() ? "" : q.observability.front()) << "\n";
    return q.grasps_observable;
  };
  EXPECT_EQ(observable(0), 0);
  EXPECT_EQ(observable(3), 1);
}

TEST(SceneReach, AnUnreachableObservationPoseIsAnError) {
  // The old scenes' camera, 0.12 m in front of the base at 0.52 m: out of the arm's reach.
  const fs::path dir = fs::temp_directory_path() / ("bcse_reach_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path f = dir / "far_camera.yaml";
  std::ofstream(f) << "name: far_camera\ncamera: {position: [0.12, 0.0, 0.52], look_at: [0.56, 0.0, 0.0]}\n"
                      "objects:\n  - {name: ball, type: sphere, radius: 0.03, position: [0.35, 0.0]}\n"
                      "queries:\n  - {id: q1, instruction: the ball, target: ball}\n";
  const reach::SceneReach r = reach::check_scene_reach(f);
  EXPECT_FALSE(r.observation_ok);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.observation_reason.find("not reachable"), std::string::npos) << r.observation_reason;
  EXPECT_NE(reach::format_reach(r).find("error: observation pose"), std::string::npos);
  fs::remove_all(dir);
}
