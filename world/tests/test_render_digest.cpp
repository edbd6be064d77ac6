// The bytes of a few rendered frames, pinned: the same seed must give the same images release after
// release (recorded runs, figures and cached method answers depend on it), so a change meant to
// make rendering or the sensor model faster must leave this digest as it is. Covers a full render,
// incremental ones (a moved body with its shadow, the hand, a still frame: the sensor model alone)
// and the sensor model's switches (holes without noise, no quantisation).
#include "test_util.hpp"

#include <bcse/world/renderer.hpp>
#include <bcse/world/scene.hpp>

#include <gtest/gtest.h>

#include <cstdio>

using namespace bcse::world;
using bcse::Pose;
using bcse::Vec3;

TEST(RenderDigest, FramesOfTheDefaultSceneKeepTheirBytes) {
  const Scene s = load_scene(BCSE_SCENES_DIR "/default.yaml");
  Renderer r(s);
  const int mug = s.find("red_mug");
  ASSERT_GE(mug, 0);
  std::uint64_t h = 1469598103934665603ull;
  for (int k = 0; k < 6; ++k) {
    RenderOptions o;
    o.seed = 5;
    o.frame_index = static_cast<std::uint64_t>(k);
    if (k == 1 || k == 2) {
      Pose P = s.bodies[static_cast<std::size_t>(mug)].pose;
      P.translation() += Vec3(0.01 * k, -0.02, 0.03);
      r.set_pose(static_cast<std::size_t>(mug), P);
    }
    if (k == 2) {
      Pose hand = Pose::Identity();
      hand.translation() = Vec3(0.5, 0.0, 0.25);
      r.set_hand(hand, Vec3(0.95, 0.1, 0.45));
    }
    if (k == 4) o.depth_noise = false;
    if (k == 5) o.sensor.depth_unit = 0;
    const RenderResult out = r.render(s.T_base_camera, s.intrinsics, o);
    h = test::fnv(out.color.data, h);
    h = test::fnv(out.depth.data, h);
    h = test::fnv(out.instance.data, h);
    h = test::fnv(out.part.data, h);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  // Embree capped at AVX2 (renderer.cpp): 3d61b92f4bc92631 was AVX-512 kernels' digest of the same frames.
  EXPECT_STREQ(hex, "583431e98481b3aa");
}
