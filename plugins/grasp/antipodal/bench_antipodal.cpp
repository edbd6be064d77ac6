// Benchmarks of grasp_generator.antipodal (Google Benchmark):
//   BM_Sample: the sampler alone (virtual views, normals, antipodal pairs,
//     collision checks on both maps, association, NMS) on a single can after its
//     refinement views; items = pooled candidates.
//   BM_GraspStage/<scene>: the whole grasp stage after the refinement views it asks
//     for (taken untimed first): one generate() per view from a fresh fine map,
//     the last with the driver's motion checks in rank order until the first
//     feasible grasp (the time to the first feasible grasp), on the clutter test
//     scene (a can partly hidden by its neighbours), the default scene's cup and a
//     single can (planned after two views: feasible = 1).
// Run: build/plugins/grasp/antipodal/bench_grasp_antipodal --benchmark_min_time=1
#include "search_map_clearance.hpp"
#include "test_episode.hpp"

#include <benchmark/benchmark.h>

using namespace bcse;
using namespace bcse::grasp::testing_support;

// The views the program would take before the last call: the generator's
// refinement views (up to its two), moved to, observed and integrated.
static std::vector<RgbdFrame> refinement_views(Episode& e, Context& ctx) {
  std::vector<RgbdFrame> frames{e.frame};
  for (int k = 0; k < 3; ++k) {
    const GraspProposal p = e.grasps.generate({*e.map, e.p_star, nullptr, &frames.back(), true}, ctx);
    if (!p.refine || !e.driver.move_camera(p.refine->T_base_camera, e.map.get(), e.driver_h.context()).ok) break;
    frames.push_back(e.driver.observe(e.driver_h.context()));
    e.mapping.integrate(*e.map, frames.back(), nullptr, e.mapping_h.context());
  }
  return frames;
}

static void BM_Sample(benchmark::State& state) {
  Episode e("single_cylinder.yaml", 1);
  WithRobot ctx(e.grasp_h.context(), &e.driver);
  refinement_views(e, ctx);  // the fine map holds every view
  grasp::LocalGeometry geo{*e.map, e.grasps.fine_map(), CollisionPolicy{e.map->bounds(), false}};
  // As generate() sees it: resting unknown cells and the search map's clearance.
  const VoxelGrid grid = e.map->grid();
  geo.rest_lattice = grid.lattice;
  geo.resting = resting_unknown(grid, 0.03);
  const auto search = grasp::SearchMapClearance::of(grid, geo.policy, geo.resting, 0.005, 0.08);
  geo.search = &search;
  grasp::SamplerOptions o;
  std::int64_t candidates = 0;
  for (auto _ : state) {
    const auto s = grasp::sample_grasps(geo, e.p_star, nullptr, e.grasps.gripper(), o, 1);
    candidates += s.pooled_candidates;
    benchmark::DoNotOptimize(s.ranked.data());
  }
  state.SetItemsProcessed(candidates);
  state.counters["candidates"] = double(candidates) / double(state.iterations());
}
BENCHMARK(BM_Sample)->Unit(benchmark::kMillisecond);

static void BM_GraspStage(benchmark::State& state, const std::string& dir, const std::string& scene,
                          const std::string& query) {
  Episode e(scene, 1, dir, query);
  WithRobot ctx(e.grasp_h.context(), &e.driver);
  const std::vector<RgbdFrame> frames = refinement_views(e, ctx);  // not timed
  // Timed: the stage's calls as the program makes them, one per view, from a
  // fresh fine map, on the final map; the last may not refine: plan or abstain.
  int feasible = 0, grasps = 0, calls = 0;
  for (auto _ : state) {
    e.grasp_h.reset();
    GraspProposal p;
    for (std::size_t i = 0; i < frames.size(); ++i, ++calls)
      p = e.grasps.generate({*e.map, e.p_star, nullptr, &frames[i], i + 1 < frames.size()}, ctx);
    feasible += p.plan.has_value();
    grasps += int(p.grasps.size());
  }
  state.counters["views"] = double(frames.size());
  state.counters["feasible"] = double(feasible) / double(state.iterations());
  state.counters["grasps"] = double(grasps) / double(state.iterations());
  state.counters["ms_per_call"] = benchmark::Counter(double(calls), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(BM_GraspStage, cylinder, std::string(BCSE_GRASP_TEST_SCENES), std::string("single_cylinder.yaml"),
                  std::string())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GraspStage, clutter, std::string(BCSE_GRASP_TEST_SCENES), std::string("clutter.yaml"), std::string())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GraspStage, default_cup, std::string(BCSE_SCENES_DIR), std::string("default.yaml"),
                  std::string("q_cup"))
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
