// Episode reset as robot_driver.sim does it (load, settle, observation pose by IK with the
// collision check, the history video rendered from it), and the scene solvability check.
#include <bcse/reach/scene_reach.hpp>
#include <bcse/robot/collision_checker.hpp>
#include <bcse/robot/observation_pose.hpp>
#include <bcse/world/world.hpp>

#include "scene_conversion.hpp"

#include <benchmark/benchmark.h>

#include <stdexcept>

using namespace bcse;

namespace {

const char* kScenes[] = {"default.yaml", "visible/visible_1.yaml", "occluded/occluded_1.yaml",
                         "heavy_occlusion/heavy_occlusion_1.yaml"};

void BM_EpisodeReset(benchmark::State& state) {
  const std::string file = std::string(BCSE_SCENES_DIR) + "/" + kScenes[state.range(0)];
  const auto model = robot::RobotModel::load(robot::default_robot_urdf());
  robot::CollisionCheckerOptions co;
  co.padding = 0.005;
  robot::CollisionChecker checker(model, co);
  std::size_t frames = 0;
  for (auto _ : state) {
    const world::Scene scene = world::load_scene(file);
    world::World w(scene);
    checker.set_scene(robot_sim::collision_scene(scene, w.poses()));
    const auto obs = robot::reach_observation_pose(*model, scene.T_base_camera, robot::observation_home(),
                                                   [&](const JointVector& q) { return checker.check_configuration(q).ok; });
    if (!obs.ok) throw std::runtime_error(obs.reason);
    world::HistoryOptions h;  // as the driver: video with depth noise and holes
    const world::History history = w.play_history(h);
    frames = history.video.frames.size();
    benchmark::DoNotOptimize(history.video.frames.data());
  }
  state.SetLabel(std::string(kScenes[state.range(0)]) + ", " + std::to_string(frames) + " frames");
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
