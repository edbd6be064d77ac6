// Every shipped scene: the driver's refusals and stops speak of the arm, the
// table and the map, never of the scene's objects (they would tell the method
// what it cannot know).
#include "sim_driver.hpp"
#include "true_geometry_map.hpp"

#include <bcse/testing.hpp>
#include <bcse/world/ground_truth.hpp>

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <numbers>

using namespace bcse;
using bcse::robot_sim::SimRobotDriver;
namespace fs = std::filesystem;

namespace {

bool names_word(const std::string& text, const std::string& word) {
  for (auto at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    auto part = [&](std::size_t i) { return std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_'; };
    const bool before = at > 0 && part(at - 1), after = at + word.size() < text.size() && part(at + word.size());
    if (!before && !after) return true;
  }
  return false;
}

std::vector<fs::path> shipped_scenes() {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(BCSE_SHIPPED_SCENES))
    if (e.is_regular_file() && e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

Grasp top_down(const Vec3& p, double width) {
  Grasp g;
  g.T_base_grasp.linear() = Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitX()).toRotationMatrix();
  g.T_base_grasp.translation() = p;
  g.width = width;
  return g;
}

}  // namespace

TEST(RobotSimShippedScenes, NoRefusalOrStopNamesAnObject) {
  const auto scenes = shipped_scenes();
  ASSERT_FALSE(scenes.empty());
  for (const auto& file : scenes) {
    SCOPED_TRACE(file.string());
    auto h = bcse::testing::StageHarness::of<SimRobotDriver>(
        {{"scene", file.string()}, {"render_noise", "false"}, {"history_speed", "10.0"}, {"planner_iterations", "50"}});
    auto& d = static_cast<SimRobotDriver&>(h.stage());
    const auto& bodies = d.world().scene().bodies;
    std::vector<OrientedBox3> solids;
    for (size_t i = 0; i < bodies.size(); ++i) solids.push_back(world::part_box(bodies[i], -1, d.world().pose(int(i))));
    OrientedBox3 bounds;
    bounds.center = Vec3(0.5, 0.0, 0.25);
    bounds.extents = Vec3(0.8, 1.1, 0.6);
    const robot_sim::testing::TrueGeometryMap map(bounds, 0.02, solids);
    const Pose down = d.model().fk_camera(d.joints(h.context()));
    std::vector<std::string> reasons;
    // Grasps and camera poses at every body, with the map and without: refused
    // (or executed); then a camera move into each body without a map, which the
    // driver cannot refuse and the true world stops.
    for (const auto& s : solids) {
      reasons.push_back(d.grasp(top_down(s.center, 0.03), &map, h.context()).reason);
      reasons.push_back(d.grasp(top_down(s.center - Vec3(0, 0, 0.05), 0.03), nullptr, h.context()).reason);
      Pose T = down;
      T.translation() = s.center;
      reasons.push_back(d.move_camera(T, &map, h.context()).reason);
    }
    for (const auto& s : solids) {
      Pose T = down;
      T.translation() = s.center + Vec3(0, 0, 0.02);
      reasons.push_back(d.move_camera(T, nullptr, h.context()).reason);
    }
    for (const auto& r : reasons)
      for (const auto& b : bodies)
        if (b.kind != world::BodyKind::Table) {
          EXPECT_FALSE(names_word(r, b.name)) << b.name << " in: " << r;
        }
  }
}
