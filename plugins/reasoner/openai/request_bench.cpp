// Request assembly for Record over a 96-frame 640x480 history: sample, resize,
// JPEG-encode and base64 the frames (goal < 0.5 s on 2 cores). No server: the
// encoded parts are built exactly as a request would carry them.
#include "openai_reasoner.hpp"

#include <bcse/testing.hpp>

#include <benchmark/benchmark.h>

#include <cmath>

using namespace bcse;

namespace {

Video history(int frames) {
  Video v;
  for (int f = 0; f < frames; ++f) {
    auto fr = std::make_shared<RgbdFrame>();
    fr->stamp = f / 15.0;
    fr->color = ColorImage(640, 480, 3);
    for (int y = 0; y < 480; ++y)
      for (int x = 0; x < 640; ++x)
        for (int c = 0; c < 3; ++c)
          fr->color.at(x, y, c) = std::uint8_t(127 + 100 * std::sin(0.05 * x + 0.07 * y + f * 0.1 + c));
    v.frames.push_back(fr);
  }
  return v;
}

void BM_RequestAssembly96Frames(benchmark::State& state) {
  static const Video v = history(96);
  auto h = testing::StageHarness::of<reasoner_openai::OpenAiReasoner>({{"prompts_dir", BCSE_OPENAI_PROMPTS}});
  auto& r = static_cast<reasoner_openai::OpenAiReasoner&>(h.stage());
  std::size_t bytes = 0;
  for (auto _ : state) {
    h.reset();  // drops the per-episode encodings: every iteration encodes all 96 frames
    bytes = r.frame_parts(v).dump().size();
  }
  state.counters["request_MB"] = double(bytes) / 1e6;
}
BENCHMARK(BM_RequestAssembly96Frames)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
