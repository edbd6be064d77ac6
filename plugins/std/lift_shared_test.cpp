// std.lift on real Kinect frames (7-Scenes, ../shared): pixel -> 3D -> pixel
// round trip with the recorded pose, and real depth holes lifted from valid
// neighbours.
#include "stages.hpp"
#include "shared_data.hpp"

#include <bcse/testing.hpp>

#include <gtest/gtest.h>

#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace bcse;
namespace fs = std::filesystem;

namespace {

fs::path data_dir() {
  const char* env = std::getenv("BCSE_SHARED_DIR");
  return (env ? fs::path(env) : fs::path(BCSE_SHARED_DIR)) / "data" / "rgbd-7scenes-50";
}

RgbdFrame load_frame(int index) {
  char stem[32];
  std::snprintf(stem, sizeof stem, "frame-%06d", index);
  const fs::path dir = data_dir();
  int w = 0, h = 0, c = 0;
  stbi_us* d = stbi_load_16((dir / (std::string(stem) + ".depth.png")).c_str(), &w, &h, &c, 1);
  if (!d) throw std::runtime_error("cannot read depth of " + std::string(stem));
  RgbdFrame f;
  f.intrinsics = {w, h, 585.0, 585.0, 320.0, 240.0, 0.1, 6.0};
  f.depth = DepthImage(w, h, 1);
  for (int i = 0; i < w * h; ++i) f.depth.data[i] = (d[i] == 0 || d[i] == 65535) ? 0.0f : d[i] / 1000.0f;
  stbi_image_free(d);
  std::ifstream pose(dir / (std::string(stem) + ".pose.txt"));
  Eigen::Matrix4d T;
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) pose >> T(r, k);
  f.T_base_camera.matrix() = T;
  return f;
}

}  // namespace

TEST(StdLiftShared, PixelTo3DToPixelRoundTripsOnRealFrames) {
  BCSE_REQUIRE_SHARED(data_dir());
  auto h = bcse::testing::StageHarness::of<std_stages::Lift>();
  int checked = 0, holes = 0;
  for (int index : {150, 175, 199}) {
    const RgbdFrame f = load_frame(index);
    const Value fv = Value::make(f);
    for (int v = 20; v < f.depth.height; v += 37)
      for (int u = 20; u < f.depth.width; u += 41) {
        const Pixel px{u + 0.5, v + 0.5};
        const auto out = h.run("lift", {{"pixel", Value::make(px)}, {"frame", fv}});
        const bool hole = !(f.depth.at(u, v) > 0);
        if (!out.at("valid").as<bool>()) {
          EXPECT_TRUE(hole) << "a pixel with valid depth was refused at " << u << "," << v;
          continue;
        }
        // 7-Scenes poses are not exactly orthonormal: invert the matrix, not the isometry.
        const Vec3 p_cam = (f.T_base_camera.matrix().inverse() * out.at("point").as<Vec3>().homogeneous()).head<3>();
        const auto back = f.intrinsics.project(p_cam);
        ASSERT_TRUE(back.has_value());
        EXPECT_NEAR(back->x(), px.u, 1e-6);
        EXPECT_NEAR(back->y(), px.v, 1e-6);
        if (!hole) {
          EXPECT_NEAR(p_cam.z(), f.depth.at(u, v), 0.05);  // the median of a 5x5 window of a smooth surface
        }
        holes += hole;
        ++checked;
      }
  }
  EXPECT_GT(checked, 300);
  std::cout << checked << " pixels round-tripped, " << holes << " of them on depth holes lifted from neighbours\n";
}

TEST(StdLiftShared, ARealDepthHoleIsLiftedFromValidNeighbours) {
  BCSE_REQUIRE_SHARED(data_dir());
  const RgbdFrame f = load_frame(150);
  auto h = bcse::testing::StageHarness::of<std_stages::Lift>({{"window", "0"}, {"max_radius", "8"}});
  auto strict = bcse::testing::StageHarness::of<std_stages::Lift>({{"window", "0"}, {"max_radius", "0"}});
  int found = 0;
  for (int v = 10; v < f.depth.height - 10 && found < 20; ++v)
    for (int u = 10; u < f.depth.width - 10 && found < 20; ++u) {
      if (f.depth.at(u, v) > 0) continue;
      const Value px = Value::make(Pixel{u + 0.5, v + 0.5}), fv = Value::make(f);
      EXPECT_FALSE(strict.run("lift", {{"pixel", px}, {"frame", fv}}).at("valid").as<bool>());
      const auto out = h.run("lift", {{"pixel", px}, {"frame", fv}});
      if (!out.at("valid").as<bool>()) continue;
      // The depth used is one of the nearest valid neighbours' depths.
      const double z = (f.T_base_camera.matrix().inverse() * out.at("point").as<Vec3>().homogeneous()).z();
      double lo = 1e9, hi = 0;
      for (int r = 1; r <= 8 && hi == 0; ++r)
        for (int y = v - r; y <= v + r; ++y)
          for (int x = u - r; x <= u + r; ++x)
            if (f.depth.at(x, y) > 0) lo = std::min<double>(lo, f.depth.at(x, y)), hi = std::max<double>(hi, f.depth.at(x, y));
      EXPECT_GE(z, lo - 1e-6);
      EXPECT_LE(z, hi + 1e-6);
      ++found;
    }
  EXPECT_EQ(found, 20) << "frame 150 has holes with valid depth within 8 px";
}
