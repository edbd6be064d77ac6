// Benchmarks of grasp_generator.antipodal (Google Benchmark):
//   BM_Sample: the sampler alone (virtual views, normals, antipodal pairs,
//     collision checks on both maps, association, NMS) on a single can; items = pooled candidates.
//   BM_GraspStage/<scene>: the whole generate() with the driver's motion checks in
//     rank order until the first feasible grasp (no refinement), on the clutter
//     test scene (a can partly hidden by its neighbours) and the default scene's cup.
// Run: build/plugins/grasp/antipodal/bench_grasp_antipodal --benchmark_min_time=1
#include "search_map_clearance.hpp"
#include "test_episode.hpp"

#include <benchmark/benchmark.h>

using namespace bcse;
using namespace bcse::grasp::testing_support;

static void BM_Sample(benchmark::State& state) {
  Episode e("single_cylinder.yaml", 1);
  WithRobot ctx(e.grasp_h.context(), nullptr);
  e.grasps.generate({*e.map, e.p_star, nullptr, &e.frame, false}, ctx);  // builds the fine map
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
  int feasible = 0, checks = 0;
  for (auto _ : state) {
    e.grasp_h.reset();  // a fresh fine map each time: the whole stage
    const GraspProposal p = e.grasps.generate({*e.map, e.p_star, nullptr, &e.frame, false}, ctx);
    feasible += p.plan.has_value();
    checks += int(p.grasps.size());
  }
  state.counters["feasible"] = double(feasible) / double(state.iterations());
  state.counters["grasps"] = double(checks) / double(state.iterations());
}
BENCHMARK_CAPTURE(BM_GraspStage, clutter, std::string(BCSE_GRASP_TEST_SCENES), std::string("clutter.yaml"), std::string())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GraspStage, default_cup, std::string(BCSE_SCENES_DIR), std::string("default.yaml"),
                  std::string("q_cup"))
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
