// Large inputs a user may hand over (issue 8): a 1M-triangle mesh in a scene,
// loaded and settled, and a 3000-file `extends` chain of pipelines.
#include "../tests/large_mesh.hpp"

#include <bcse/framework/pipeline.hpp>
#include <bcse/world/world.hpp>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace bcse::world;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& what) {
  return fs::temp_directory_path() / ("bcse_bench_" + what + "_" + std::to_string(::getpid()));
}

// Load (assimp, vertex clustering for physics) and World (Bullet, Embree, settling).
void BM_LoadMillionTriangleScene(benchmark::State& state) {
  const fs::path dir = scratch("mesh");
  const fs::path file = test::write_large_mesh_scene(dir, static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const Scene s = load_scene(file);
    World w(s);
    benchmark::DoNotOptimize(w.pose(1));
  }
  fs::remove_all(dir);
}
BENCHMARK(BM_LoadMillionTriangleScene)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

// The same scene through its whole event history (only the last frame rendered).
void BM_MillionTriangleHistory(benchmark::State& state) {
  const fs::path dir = scratch("history");
  const fs::path file = test::write_large_mesh_scene(dir, 1000000);
  const Scene s = load_scene(file);
  for (auto _ : state) {
    World w(s);
    HistoryOptions ho;
    ho.render_video = false;
    benchmark::DoNotOptimize(w.play_history(ho).truth.size());
  }
  fs::remove_all(dir);
}
BENCHMARK(BM_MillionTriangleHistory)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

// 3000 pipeline files, each extending the next.
void BM_ExtendsChain(benchmark::State& state) {
  const fs::path dir = scratch("chain");
  fs::create_directories(dir);
  const int n = static_cast<int>(state.range(0));
  for (int i = 0; i < n; ++i) {
    std::ofstream f(dir / ("p" + std::to_string(i) + ".yaml"));
    f << "bcse: 1\n";
    if (i + 1 < n) f << "extends: p" << i + 1 << ".yaml\n";
    else f << "stages:\n  src: {plugin: fixture.source}\nprogram:\n  - call: src.emit\nresult: {success: flag}\n";
  }
  for (auto _ : state) benchmark::DoNotOptimize(bcse::parse_pipeline(dir / "p0.yaml").chain.size());
  fs::remove_all(dir);
}
BENCHMARK(BM_ExtendsChain)->Arg(300)->Arg(3000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
