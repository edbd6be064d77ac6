// Prints a digest of every history frame's colour, depth and mask bytes of a scene, so a change
// meant to be byte-for-byte neutral (a faster sensor model or renderer) can be checked:
//   history_digest SCENE.yaml [seed]   (the robot sim driver's history settings: noise on, speed 1)
#include <bcse/world/world.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

// FNV-1a over bytes, 64 bit.
struct Fnv {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void add(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 0x100000001b3ull;
  }
  template <class I>
  void image(const I& im) {
    add(&im.width, sizeof im.width), add(&im.height, sizeof im.height);
    add(im.data.data(), im.data.size() * sizeof(im.data[0]));
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENE.yaml [seed]\n", argv[0]);
    return 2;
  }
  using namespace bcse::world;
  World w(load_scene(argv[1]));
  HistoryOptions o;
  o.render.seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 0;
  const History h = w.play_history(o);
  Fnv all;
  for (std::size_t i = 0; i < h.video.frames.size(); ++i) {
    Fnv f;
    f.image(h.video.frames[i]->color);
    f.image(h.video.frames[i]->depth);
    f.image(h.truth[i].instance);
    f.image(h.truth[i].part);
    std::printf("frame %3zu %016llx\n", i, static_cast<unsigned long long>(f.h));
    all.add(&f.h, sizeof f.h);
  }
  std::printf("total %zu frames %016llx\n", h.video.frames.size(), static_cast<unsigned long long>(all.h));
  return 0;
}
