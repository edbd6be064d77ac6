// The depth sensor model: seeded noise with the documented spread, grazing-angle holes, range
// limits; each switchable, all deterministic.
#include "test_util.hpp"

#include <bcse/world/renderer.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace bcse::world;
using bcse::Vec3;

namespace {

Scene analytic() { return load_scene(BCSE_WORLD_TEST_DIR "/scenes/good/analytic.yaml"); }
// 0.8 m above the table, the ball out of view.
const bcse::Pose kDown = look_at(Vec3(0.1, -0.45, 0.8), Vec3(0.1, -0.45, 0.0), Vec3::UnitX());

}  // namespace

TEST(DepthModel, NoiseHasTheModelledSpreadAndNoBias) {
  const Scene s = analytic();
  Renderer r(s);
  RenderOptions o;
  o.depth_holes = false;
  o.depth_step = 0;
  o.seed = 42;
  const auto out = r.render(kDown, s.intrinsics, o);
  double sum = 0, sq = 0;
  int n = 0;
  for (float z : out.depth.data)
    if (z > 0) sum += z - 0.8, sq += (z - 0.8) * (z - 0.8), ++n;
  ASSERT_EQ(n, 640 * 480);
  const double mean = sum / n, sd = std::sqrt(sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 1e-4);
  EXPECT_NEAR(sd, o.noise_k * 0.64, 0.1 * o.noise_k * 0.64);
}

TEST(DepthModel, SameSeedSameFrameIdenticalOtherwiseDifferent) {
  const Scene s = analytic();
  Renderer r(s);
  RenderOptions o;
  o.seed = 7;
  const auto a = r.render(kDown, s.intrinsics, o);
  const auto b = r.render(kDown, s.intrinsics, o);
  EXPECT_EQ(test::fnv(a.depth.data), test::fnv(b.depth.data));
  EXPECT_EQ(test::fnv(a.color.data), test::fnv(b.color.data));
  o.frame_index = 1;
  const auto c = r.render(kDown, s.intrinsics, o);
  EXPECT_NE(test::fnv(a.depth.data), test::fnv(c.depth.data));
  o.frame_index = 0;
  o.seed = 8;
  EXPECT_NE(test::fnv(a.depth.data), test::fnv(r.render(kDown, s.intrinsics, o).depth.data));
  o.depth_noise = false;
  const auto clean = r.render(kDown, s.intrinsics, o);
  for (float z : clean.depth.data) ASSERT_NEAR(z, 0.8, 5e-4);  // 1 mm quantisation only
}

TEST(DepthModel, GrazingAnglesLeaveHolesOnlyWhenEnabled) {
  const Scene s = analytic();
  Renderer r(s);
  // Nearly level with the table: the far part of the table is seen at a grazing angle.
  const bcse::Pose T = look_at(Vec3(-0.7, -0.6, 0.03), Vec3(1.0, -0.6, 0.0));
  RenderOptions o;
  o.depth_noise = false;
  auto count = [&](const RenderResult& out, bool valid) {
    int n = 0;
    for (std::size_t i = 0; i < out.depth.data.size(); ++i)
      if (out.instance.data[i] == Scene::instance_id(0) && (out.depth.data[i] > 0) == valid) ++n;
    return n;
  };
  const auto holes = r.render(T, s.intrinsics, o);
  EXPECT_GT(count(holes, false), 10000);
  o.depth_holes = false;
  const auto filled = r.render(T, s.intrinsics, o);
  // With holes off only the range limits remain (the table ends well inside 3 m here).
  int outside = 0;
  for (std::size_t i = 0; i < filled.depth.data.size(); ++i)
    if (filled.instance.data[i] == Scene::instance_id(0) && filled.depth.data[i] == 0) ++outside;
  EXPECT_EQ(outside, 0);
}

TEST(DepthModel, RangeLimitsInvalidateNearAndFar) {
  Scene s = analytic();
  Renderer r(s);
  RenderOptions o;
  o.depth_noise = false;
  auto K = s.intrinsics;
  K.max_depth = 0.7;  // the table is 0.8 m away
  for (float z : r.render(kDown, K, o).depth.data) ASSERT_EQ(z, 0.f);
  K = s.intrinsics;
  const bcse::Pose close = look_at(Vec3(0.2, -0.4, 0.05), Vec3(0.2, -0.4, 0.0), Vec3::UnitX());
  const auto out = r.render(close, K, o);
  for (std::size_t i = 0; i < out.depth.data.size(); ++i) {
    ASSERT_EQ(out.depth.data[i], 0.f);   // 5 cm is below the 0.1 m minimum
    ASSERT_NE(out.instance.data[i], 0);  // but colour and masks still see the table
  }
}
