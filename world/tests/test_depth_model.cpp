// The depth sensor model: stereo noise with the modelled spread and correlation, the occlusion band
// on the correct side with the predicted width, dark/specular/grazing holes, flying pixels, range
// limits, colour noise and the ideal switch; each switchable, all deterministic.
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

// A grey table with a 0.2 m tall box (top 0.6 m from the camera) and, off to one side, a flat
// black plate (1 cm: no depth edge worth a flying pixel); the camera looks straight down from 0.8 m.
Scene boxes() {
  return parse_scene(
      "table: {size: [2.0, 2.0, 0.04], position: [0.5, 0.0], material: {color: [150, 150, 150], texture: solid}}\n"
      "camera: {position: [0.5, 0.0, 0.8], look_at: [0.5, 0.0, 0.0]}\n"
      "lights: [{type: ambient, intensity: 1.0}]\n"
      "objects:\n"
      "  - {name: tall, type: box, size: [0.1, 0.1, 0.2], position: [0.5, 0.0, 0.1], material: {color: [200, 200, 200], texture: solid}}\n"
      "  - {name: black, type: box, size: [0.2, 0.16, 0.01], position: [0.5, 0.28, 0.005], material: {color: [10, 10, 10], texture: solid}}\n",
      "boxes.yaml", ".");
}
const bcse::Pose kAbove = look_at(Vec3(0.5, 0.0, 0.8), Vec3(0.5, 0.0, 0.0), Vec3::UnitX());

// Only the effect under test: the other hole causes off.
RenderOptions only_occlusion() {
  RenderOptions o;
  o.depth_noise = false;
  o.sensor.dropout = 0;
  o.sensor.edge_invalid = 0;
  o.sensor.specular_hole = 0;
  o.sensor.dark_hole = 0;
  return o;
}

double stereo_sigma(const RenderOptions& o, const bcse::CameraIntrinsics& K, double z) {
  return z * z * o.sensor.sigma_d / (K.fx * o.sensor.baseline);
}

}  // namespace

TEST(DepthModel, NoiseFollowsTheStereoModelAndIsSpatiallyCorrelated) {
  const Scene s = analytic();
  Renderer r(s);
  RenderOptions o;
  o.depth_holes = false;
  o.sensor.depth_unit = 0;
  o.seed = 42;
  for (double sigma_d : {0.08, 0.2}) {
    for (double baseline : {0.05, 0.1}) {
      o.sensor.sigma_d = sigma_d;
      o.sensor.baseline = baseline;
      const auto out = r.render(kDown, s.intrinsics, o);
      double sum = 0, sq = 0;
      int n = 0;
      for (float z : out.depth.data)
        if (z > 0) sum += z - 0.8, sq += (z - 0.8) * (z - 0.8), ++n;
      ASSERT_EQ(n, 640 * 480);
      const double mean = sum / n, sd = std::sqrt(sq / n - mean * mean);
      const double want = stereo_sigma(o, s.intrinsics, 0.8);  // 1.67 mm at 0.8 m for 0.08 px, 50 mm
      EXPECT_NEAR(mean, 0.0, 0.05 * want);
      EXPECT_NEAR(sd, want, 0.08 * want) << "sigma_d " << sigma_d << " baseline " << baseline;
      // Correlation of the error with its neighbour 1 px and 40 px to the right.
      auto corr = [&](int lag) {
        double c = 0;
        int m = 0;
        for (int y = 0; y < 480; y += 2)
          for (int x = 0; x + lag < 640; ++x, ++m) c += (out.depth.at(x, y) - 0.8 - mean) * (out.depth.at(x + lag, y) - 0.8 - mean);
        return c / m / (sd * sd);
      };
      EXPECT_GT(corr(1), 0.55);
      EXPECT_LT(std::abs(corr(40)), 0.1);
    }
  }
}

TEST(DepthModel, DepthIsQuantisedToTheDepthUnit) {
  const Scene s = analytic();
  Renderer r(s);
  RenderOptions o;
  o.seed = 3;
  for (float z : r.render(kDown, s.intrinsics, o).depth.data)
    if (z > 0) {
      ASSERT_NEAR(z * 1000.0, std::round(z * 1000.0), 1e-3);
    }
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
  EXPECT_NE(test::fnv(a.color.data), test::fnv(c.color.data));
  o.frame_index = 0;
  o.seed = 8;
  EXPECT_NE(test::fnv(a.depth.data), test::fnv(r.render(kDown, s.intrinsics, o).depth.data));
  o.depth_noise = false;
  o.depth_holes = false;
  const auto clean = r.render(kDown, s.intrinsics, o);
  for (float z : clean.depth.data) ASSERT_NEAR(z, 0.8, 5e-4);  // 1 mm quantisation only
}

TEST(DepthModel, OcclusionBandLiesLeftOfTheNearSurfaceWithTheStereoWidth) {
  const Scene s = boxes();
  Renderer r(s);
  const auto& K = s.intrinsics;
  const RenderOptions o = only_occlusion();
  const auto out = r.render(kAbove, K, o);
  // On the centre row, find the tall box's columns in the (true) instance mask.
  const int y = 240;
  const std::uint16_t tall = Scene::instance_id(1), table = Scene::instance_id(0);
  int x0 = -1, x1 = -1;
  for (int x = 0; x < 640; ++x)
    if (out.instance.at(x, y) == tall) (x0 < 0 ? x0 = x : 0), x1 = x;
  ASSERT_GT(x0, 100);
  ASSERT_LT(x1, 540);
  // The right imager sits 50 mm to the right: table just left of the box is hidden from it over
  // f B (1/0.6 - 1/0.8) = 615 * 0.05 * 0.4167 = 12.8 px, plus the matching margin each side
  // (into the box top too); right of the box nothing is hidden.
  const int margin = static_cast<int>(o.sensor.occlusion_margin);
  const double want = K.fx * o.sensor.baseline * (1 / 0.6 - 1 / 0.8) + margin;
  int band = 0;
  for (int x = x0 - 1; x >= 0 && out.depth.at(x, y) == 0.f; --x) ++band;
  EXPECT_NEAR(band, want, 1.5);
  EXPECT_EQ(out.instance.at(x0 - band / 2, y), table);  // masks stay true: it is the table there
  for (int x = x0; x < x0 + margin; ++x) EXPECT_EQ(out.depth.at(x, y), 0.f) << x;
  for (int x = x1 + 1; x < x1 + 30; ++x) EXPECT_GT(out.depth.at(x, y), 0.f) << x;
  // The rest of the box top is valid.
  for (int x = x0 + margin; x <= x1; ++x) EXPECT_NEAR(out.depth.at(x, y), 0.6, 1e-3) << x;
  RenderOptions off = o;
  off.depth_holes = false;
  const auto filled = r.render(kAbove, K, off);
  for (int x = 0; x < 640; ++x) EXPECT_GT(filled.depth.at(x, y), 0.f) << x;
}

TEST(DepthModel, DarkSurfacesLoseDepthInBlobsBrightOnesKeepIt) {
  const Scene s = boxes();
  Renderer r(s);
  RenderOptions o = only_occlusion();
  o.sensor.dark_hole = 0.9;
  o.sensor.dropout = 0.05;
  o.seed = 11;
  const auto out = r.render(kAbove, s.intrinsics, o);
  long dark = 0, dark_invalid = 0, grey = 0, grey_invalid = 0, pairs = 0, both = 0;
  for (int y = 1; y < 480; ++y)
    for (int x = 1; x < 640; ++x) {
      const auto id = out.instance.at(x, y);
      const bool bad = out.depth.at(x, y) == 0.f;
      if (id == Scene::instance_id(2)) dark++, dark_invalid += bad;
      if (id == Scene::instance_id(0)) {
        grey++, grey_invalid += bad;
        if (bad && out.instance.at(x - 1, y) == id) ++pairs, both += out.depth.at(x - 1, y) == 0.f;
      }
    }
  ASSERT_GT(dark, 2000);
  // Albedo 10/255 = 0.04 against the 0.15 threshold: 0.9 * (0.15 - 0.04) / 0.15 = 0.66 lost,
  // and the 5 % dropout of the rest.
  const double lum = 10.0 / 255, want = 1 - 0.95 * (1 - 0.9 * (0.15 - lum) / 0.15);
  EXPECT_NEAR(double(dark_invalid) / dark, want, 0.08);
  // The grey table loses the dropout share plus its occlusion bands, in blobs: a hole's left
  // neighbour is a hole far more often than the 5 % a salt-and-pepper model would give.
  EXPECT_LT(double(grey_invalid) / grey, 0.1);
  EXPECT_GT(double(both) / pairs, 0.5);
}

TEST(DepthModel, SpecularHotspotWhereTheNormalFacesTheCamera) {
  const Scene s = analytic();
  Renderer r(s);
  RenderOptions o = only_occlusion();
  o.sensor.specular_hole = 0.5;
  const auto out = r.render(kDown, s.intrinsics, o);
  // Straight down at a plane: the normal lies within acos(0.995) = 5.7 deg of the ray out to
  // 0.1 f = 62 px around the principal point.
  long in = 0, in_bad = 0, out_bad = 0, outside = 0;
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) {
      const double rr = std::hypot(x - 320.0, y - 240.0);
      const bool bad = out.depth.at(x, y) == 0.f;
      if (rr < 55) ++in, in_bad += bad;
      else if (rr > 70) ++outside, out_bad += bad;
    }
  EXPECT_NEAR(double(in_bad) / in, 0.5, 0.15);
  EXPECT_EQ(out_bad, 0);
}

TEST(DepthModel, FlyingPixelsLieBetweenTheSurfacesOnlyAtEdges) {
  const Scene s = boxes();
  Renderer r(s);
  RenderOptions o;
  o.seed = 5;
  o.sensor.flying = 1.0;
  o.sensor.edge_invalid = 0;
  const auto out = r.render(kAbove, s.intrinsics, o);
  int flying = 0;
  for (int y = 1; y + 1 < 480; ++y)
    for (int x = 1; x + 1 < 640; ++x) {
      const float z = out.depth.at(x, y);
      if (z > 0.62f && z < 0.78f) {
        ++flying;
        // Next to the tall box's outline in the true mask.
        bool near_edge = false;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) near_edge |= out.instance.at(x + dx, y + dy) != out.instance.at(x, y);
        EXPECT_TRUE(near_edge) << x << "," << y;
      }
    }
  EXPECT_GT(flying, 100);
  o.ideal = true;
  for (float z : r.render(kAbove, s.intrinsics, o).depth.data) ASSERT_TRUE(z < 0.62f || z > 0.78f || z == 0.f);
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
  EXPECT_EQ(count(filled, false), 0);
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
  EXPECT_NEAR(K.min_depth, 0.17, 1e-12);  // the D435i's minimum range at 640x480
  const bcse::Pose close = look_at(Vec3(0.2, -0.4, 0.15), Vec3(0.2, -0.4, 0.0), Vec3::UnitX());
  for (bool ideal : {false, true}) {
    o.ideal = ideal;
    const auto out = r.render(close, K, o);
    for (std::size_t i = 0; i < out.depth.data.size(); ++i) {
      ASSERT_EQ(out.depth.data[i], 0.f);   // 15 cm is below the 0.17 m minimum
      ASSERT_NE(out.instance.data[i], 0);  // but colour and masks still see the table
    }
  }
}

TEST(DepthModel, ColourNoiseHasTheModelledSpreadAndIdealIsExact) {
  const Scene s = analytic();
  Renderer r(s);
  RenderOptions o;
  o.seed = 2;
  o.shadows = false;
  const auto noisy = r.render(kDown, s.intrinsics, o);
  o.ideal = true;
  const auto exact = r.render(kDown, s.intrinsics, o);
  double sum = 0, sq = 0;
  for (std::size_t i = 0; i < exact.color.data.size(); ++i) {
    const double d = double(noisy.color.data[i]) - exact.color.data[i];
    sum += d, sq += d * d;
  }
  const double n = static_cast<double>(exact.color.data.size());
  EXPECT_NEAR(sum / n, 0.0, 0.05);
  // 2 levels plus rounding to integers (+1/12 variance).
  EXPECT_NEAR(std::sqrt(sq / n), std::sqrt(4.0 + 1.0 / 12), 0.1);
  // Ideal depth is the plane itself, unquantised, and every pixel is valid.
  for (float z : exact.depth.data) ASSERT_NEAR(z, 0.8, 1e-5);
}
