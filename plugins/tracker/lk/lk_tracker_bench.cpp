// tracker.lk over a 96-frame 640x480 history with 64 query points (goal < 1 s),
// on a texture moving with sub-pixel steps, the query frame in the middle.
#include "lk_tracker.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

using namespace bcse;

namespace {

Video moving_texture(int frames, int w, int h) {
  // Smooth random texture: sum of a few sinusoids per channel, shifted along a slow curve.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0, 1);
  struct Wave { double kx, ky, ph, a; };
  std::vector<Wave> waves;
  for (int i = 0; i < 12; ++i) waves.push_back({0.02 + 0.2 * U(rng), 0.02 + 0.2 * U(rng), 6.28 * U(rng), 20 * U(rng)});
  Video v;
  for (int f = 0; f < frames; ++f) {
    const double dx = 20 * std::sin(f * 0.05), dy = 0.4 * f;
    auto fr = std::make_shared<RgbdFrame>();
    fr->stamp = f / 15.0;
    fr->color = ColorImage(w, h, 3);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        double s = 128;
        for (const auto& wv : waves) s += wv.a * std::sin(wv.kx * (x - dx) + wv.ky * (y - dy) + wv.ph);
        const auto c = std::uint8_t(std::clamp(s, 0.0, 255.0));
        fr->color.at(x, y, 0) = c, fr->color.at(x, y, 1) = std::uint8_t(255 - c), fr->color.at(x, y, 2) = c / 2;
      }
    v.frames.push_back(fr);
  }
  return v;
}

void BM_TrackerLk96Frames64Points(benchmark::State& state) {
  static const Video v = moving_texture(96, 640, 480);
  PixelList q;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) q.push_back({120 + 50.0 * i, 100 + 40.0 * j});
  for (auto _ : state) benchmark::DoNotOptimize(tracker_lk::track_lk(v, 48, q, {}));
}
BENCHMARK(BM_TrackerLk96Frames64Points)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
