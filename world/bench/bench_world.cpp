// Render rate of colour + depth + masks at 640x480, and the 96-frame event history.
#include <bcse/world/renderer.hpp>
#include <bcse/world/world.hpp>

#include <benchmark/benchmark.h>

#include <ctime>
#include <sstream>

using namespace bcse::world;

namespace {

// The default scene plus a grid of spheres and mugs: about 50k triangles in view.
Scene heavy_scene() {
  std::ostringstream y;
  y << "table: {size: [0.8, 1.0, 0.04], position: [0.55, 0.0]}\n"
       "camera: {position: [0.12, 0.0, 0.52], look_at: [0.56, 0.0, 0.0]}\nobjects:\n";
  int k = 0;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j, ++k) {
      const double x = 0.38 + 0.08 * i, yy = -0.2 + 0.1 * j;
      if (k % 2)
        y << "  - {name: s" << k << ", type: sphere, radius: 0.025, position: [" << x << ", " << yy << ", 0.025]}\n";
      else
        y << "  - {name: m" << k << ", type: mug, radius: 0.03, height: 0.07, thickness: 0.005, position: [" << x << ", " << yy
          << ", 0.035]}\n";
    }
  return parse_scene(y.str(), "bench.yaml", ".");
}

void BM_RenderRgbdMasks(benchmark::State& state) {
  const Scene s = heavy_scene();
  Renderer r(s);
  RenderOptions o;
  o.shadows = state.range(0) != 0;
  // 0, 1: every pixel traced; 2: a still scene rendered incrementally, i.e. the sensor model alone.
  o.incremental = state.range(0) == 2;
  std::uint64_t f = 0;
  const std::clock_t c0 = std::clock();
  for (auto _ : state) {
    o.frame_index = f++;
    auto out = r.render(s.T_base_camera, s.intrinsics, o);
    benchmark::DoNotOptimize(out.depth.data.data());
  }
  // Process CPU time over all threads: on a shared machine wall time says little, this says what
  // two idle cores would do (2 cores * 1000 ms / cpu ms per frame), assuming perfect scaling.
  const double cpu_ms = 1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC / static_cast<double>(state.iterations());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_ms_per_frame"] = cpu_ms;
  state.counters["fps_2_idle_cores"] = 2000.0 / cpu_ms;
  state.counters["triangles"] = static_cast<double>(r.triangle_count());
  state.SetLabel(o.incremental ? "still scene, incremental: sensor model only" : o.shadows ? "with shadow rays" : "no shadows");
}
BENCHMARK(BM_RenderRgbdMasks)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_History96Frames(benchmark::State& state) {
  const Scene s = load_scene(BCSE_SCENES_DIR "/default.yaml");
  for (auto _ : state) {
    state.PauseTiming();
    World w(s);
    // Stretch the idle tail so the video has exactly 96 frames.
    HistoryOptions o;
    o.speed = 1.35;
    o.still_after = 0.45;
    state.ResumeTiming();
    const std::clock_t c0 = std::clock();
    const History h = w.play_history(o);
    benchmark::DoNotOptimize(h.video.frames.data());
    state.counters["frames"] = static_cast<double>(h.video.frames.size());
    state.counters["process_cpu_s"] = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  }
}
BENCHMARK(BM_History96Frames)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
