// Episode reset as `bcse run` does it: robot_driver.sim's reset with its default params (load,
// settle, the observation pose by IK with the collision check, the history video rendered with
// the sensor model, the ground-truth door), and the scene solvability check.
#include "sim_driver.hpp"

#include <bcse/reach/scene_reach.hpp>
#include <bcse/testing.hpp>

#include <benchmark/benchmark.h>

#include <ctime>

using namespace bcse;

namespace {

const char* kScenes[] = {"default.yaml", "visible/visible_1.yaml", "occluded/occluded_1.yaml",
                         "heavy_occlusion/heavy_occlusion_1.yaml"};

void BM_EpisodeReset(benchmark::State& state) {
  const std::string file = std::string(BCSE_SCENES_DIR) + "/" + kScenes[state.range(0)];
  auto h = testing::StageHarness::of<robot_sim::SimRobotDriver>({{"scene", file}});
  auto& d = static_cast<robot_sim::SimRobotDriver&>(h.stage());
  EpisodeSpec e = d.episodes("", h.context()).front();
  std::size_t frames = 0;
  const std::clock_t cpu0 = std::clock();  // the process's CPU time, every thread (the renderer's pool)
  for (auto _ : state) {
    e.seed += 1;  // a new episode each time, as in a run
    h.reset(e);
    frames = d.history(h.context()).frames.size();
  }
  // Process CPU seconds per reset: half of it is the wall time on two idle cores at best.
  state.counters["cpu_s"] = benchmark::Counter(static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC /
                                               static_cast<double>(state.iterations()));
  state.counters["frames"] = static_cast<double>(frames);
  state.SetLabel(kScenes[state.range(0)]);
}
BENCHMARK(BM_EpisodeReset)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

void BM_SceneReachCheck(benchmark::State& state) {
  const std::string file = std::string(BCSE_SCENES_DIR) + "/" + kScenes[state.range(0)];
  reach::ReachOptions o;
  o.heavy = state.range(0) == 3;
  o.hemisphere_views = o.heavy ? 100 : 0;
  for (auto _ : state) benchmark::DoNotOptimize(reach::check_scene_reach(file, o).ok());
  state.SetLabel(kScenes[state.range(0)]);
}
BENCHMARK(BM_SceneReachCheck)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
