// robot_driver.sim motion checks against a 1 cm map (what view generators pay
// per candidate), the map's conversion into collision boxes, and the episode
// reset (scene load, settling, observation pose, the history video).
#include "sim_driver.hpp"
#include "true_geometry_map.hpp"

#include <bcse/testing.hpp>
#include <bcse/world/ground_truth.hpp>

#include <benchmark/benchmark.h>

#include <ctime>

using namespace bcse;
using bcse::robot_sim::SimRobotDriver;

namespace {

struct Fixture {
  bcse::testing::StageHarness h = bcse::testing::StageHarness::of<SimRobotDriver>(
      {{"scene", std::string(BCSE_ROBOT_SIM_TEST_SCENES) + "/within_reach.yaml"},
       {"render_noise", "false"},
       {"history_speed", "3.0"}});
  SimRobotDriver& d = static_cast<SimRobotDriver&>(h.stage());
  Pose home = d.model().fk_camera(d.joints(h.context()));
  std::unique_ptr<robot_sim::testing::TrueGeometryMap> map;

  /// A 1 cm map over the table (0.7 x 1.0 x 0.5 m: 350k cells): the bodies
  /// occupied, the far third of the table up to 0.3 m unknown, the rest free.
  explicit Fixture(bool with_map) {
    if (!with_map) return;
    std::vector<OrientedBox3> solids;
    const auto& bodies = d.world().scene().bodies;
    for (size_t i = 0; i < bodies.size(); ++i) solids.push_back(world::part_box(bodies[i], -1, d.world().pose(int(i))));
    OrientedBox3 bounds;
    bounds.center = Vec3(0.55, 0.0, 0.25);
    bounds.extents = Vec3(0.7, 1.0, 0.5);
    map = std::make_unique<robot_sim::testing::TrueGeometryMap>(bounds, 0.01, solids);
    for (double x = 0.655; x < 0.9; x += 0.01)
      for (double y = -0.495; y < 0.5; y += 0.01)
        for (double z = 0.005; z < 0.3; z += 0.01) map->set(Vec3(x, y, z), Cell::Unknown);
  }
  Pose side(double dy) const {
    Pose T = home;
    T.translation() += Vec3(0.0, dy, 0.0);
    return T;
  }
};

void BM_ReachCamera(benchmark::State& state) {
  Fixture f(state.range(0) != 0);
  const Pose goal = f.side(0.06);
  if (!f.d.reach_camera(goal, f.map.get(), f.h.context())) state.SkipWithError("not reachable");
  for (auto _ : state) benchmark::DoNotOptimize(f.d.reach_camera(goal, f.map.get(), f.h.context()));
}
BENCHMARK(BM_ReachCamera)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);  // arg: 1 cm map

void BM_ReachCameraFails(benchmark::State& state) {
  Fixture f(true);
  Pose goal = f.home;
  if (state.range(0) == 0) goal.translation() = Vec3(1.2, 0.0, 0.4);   // out of reach
  if (state.range(0) == 1) goal.translation() = Vec3(0.4, 0.0, -0.05);  // in the table
  if (state.range(0) == 2) goal.translation() = Vec3(0.34, -0.12, 0.05);  // in the block (occupied map space)
  if (f.d.reach_camera(goal, f.map.get(), f.h.context())) state.SkipWithError("reachable");
  for (auto _ : state) benchmark::DoNotOptimize(f.d.reach_camera(goal, f.map.get(), f.h.context()));
}
BENCHMARK(BM_ReachCameraFails)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_MoveCamera(benchmark::State& state) {
  Fixture f(state.range(0) != 0);
  const Pose a = f.side(0.06), b = f.side(-0.06);
  bool flip = false;
  for (auto _ : state) {
    const auto r = f.d.move_camera(flip ? a : b, f.map.get(), f.h.context());
    if (!r.ok) state.SkipWithError(r.reason.c_str());
    flip = !flip;
  }
}
BENCHMARK(BM_MoveCamera)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_NewMapRevision(benchmark::State& state) {
  // The first check after every integration: grid(), policy, merged boxes, Bullet.
  Fixture f(true);
  const Pose goal = f.side(0.06);
  for (auto _ : state) {
    f.map->set(Vec3(0.85, 0.45, 0.01), Cell::Free);  // a new revision
    benchmark::DoNotOptimize(f.d.reach_camera(goal, f.map.get(), f.h.context()));
  }
}
BENCHMARK(BM_NewMapRevision)->Unit(benchmark::kMillisecond);

// The reset every episode pays, with the driver's defaults (sensor noise on, the
// history at its own speed) on one scene of each shipped set. Issue 7's goal is
// under 2 s wall on two idle cores; process CPU over all threads is reported
// too, since wall time on a shared machine says little.
void BM_EpisodeReset(benchmark::State& state) {
  static const char* kScenes[] = {"default.yaml", "visible/visible_1.yaml", "occluded/occluded_1.yaml",
                                  "heavy_occlusion/heavy_occlusion_1.yaml"};
  const std::string scene = std::string(BCSE_SCENES_DIR) + "/" + kScenes[state.range(0)];
  bcse::testing::StageHarness h = bcse::testing::StageHarness::of<SimRobotDriver>({{"scene", scene}});
  auto& d = static_cast<SimRobotDriver&>(h.stage());
  double cpu_s = 0;
  for (auto _ : state) {
    const std::clock_t c0 = std::clock();
    h.reset();
    cpu_s += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  }
  state.counters["frames"] = static_cast<double>(d.history(h.context()).frames.size());
  state.counters["process_cpu_s"] = cpu_s / static_cast<double>(state.iterations());
  state.SetLabel(kScenes[state.range(0)]);
}
BENCHMARK(BM_EpisodeReset)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
