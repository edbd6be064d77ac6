// Where simulated depth loses pixels, against the 50 real Kinect v1 frames in
// ../shared/data/rgbd-7scenes-50. Kinect v1 (structured light, 75 mm baseline, 1-3 m here) and the
// D435i (stereo, 50 mm, ~0.5 m on the table) differ in noise, so only where holes fall is compared:
// the invalid share, the holes on surfaces away from depth edges, the share of invalid pixels in
// bands at depth edges, and how many depth edges carry such a band.
#include "depth_stats.hpp"
#include "shared_data.hpp"

#include <bcse/world/image_io.hpp>
#include <bcse/world/world.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

using namespace bcse::world;

namespace {

const std::filesystem::path kDir = std::filesystem::path(BCSE_SHARED_DIR) / "data" / "rgbd-7scenes-50";

struct Mean {
  double invalid = 0, surface_holes = 0, edge_share = 0, banded_edges = 0, far_side_left = 0, median_band = 0;
  int n = 0;
  void add(const test::DepthStats& s) {
    invalid += s.invalid, surface_holes += s.surface_holes, edge_share += s.edge_share;
    banded_edges += s.banded_edges, far_side_left += s.far_side_left, median_band += s.median_band, ++n;
  }
  Mean done() const {
    Mean m = *this;
    for (double* v : {&m.invalid, &m.surface_holes, &m.edge_share, &m.banded_edges, &m.far_side_left, &m.median_band}) *v /= n;
    return m;
  }
};

std::ostream& operator<<(std::ostream& o, const Mean& m) {
  char b[256];
  std::snprintf(b, sizeof b, "invalid %.3f, surface holes %.3f, edge share %.2f, banded edges %.2f, far side left %.2f, median band %.1f px",
                m.invalid, m.surface_holes, m.edge_share, m.banded_edges, m.far_side_left, m.median_band);
  return o << b;
}

Mean real_frames() {
  Mean m;
  for (int i = 150; i < 200; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "frame-%06d.depth.png", i);
    m.add(test::depth_stats(read_depth_png(kDir / name)));
  }
  return m.done();
}

// The default scene and the first two of each shipped set (by name).
std::vector<std::filesystem::path> shipped_scenes() {
  const std::filesystem::path root(BCSE_SCENES_DIR);
  std::vector<std::filesystem::path> out{root / "default.yaml"};
  for (const char* set : {"visible", "occluded", "heavy_occlusion"}) {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(root / set))
      if (e.path().extension() == ".yaml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (std::size_t i = 0; i < files.size() && i < 2; ++i) out.push_back(files[i]);
  }
  return out;
}

// Their initial views, rendered as the sim driver does (default sensor model).
Mean simulated() {
  Mean m;
  for (const auto& file : shipped_scenes()) {
    World w(load_scene(file));  // bodies rest where physics puts them
    RenderOptions o;
    o.seed = 1;
    m.add(test::depth_stats(w.render(w.scene().T_base_camera, o).depth));
  }
  return m.done();
}

}  // namespace

TEST(SensorModelShared, HolesFallWhereTheyFallInTheRealFrames) {
  BCSE_REQUIRE_SHARED(kDir);
  const Mean real = real_frames(), sim = simulated();
  std::cout << "real: " << real << "\nsim:  " << sim << "\n";
  // What the real frames show (measured: see world/README.md, "Sensor model").
  EXPECT_GT(real.invalid, 0.05);
  EXPECT_LT(real.invalid, 0.2);
  // The simulated sensor within stated ranges around them.
  EXPECT_GT(sim.invalid, 0.5 * real.invalid);
  EXPECT_LT(sim.invalid, 1.5 * real.invalid);
  EXPECT_GT(sim.surface_holes, 0.5 * real.surface_holes);
  EXPECT_LT(sim.surface_holes, 2.0 * real.surface_holes);
  EXPECT_GT(sim.edge_share, real.edge_share - 0.15);
  EXPECT_LT(sim.edge_share, real.edge_share + 0.15);
  EXPECT_GT(sim.banded_edges, 0.5 * real.banded_edges);
  EXPECT_LT(sim.banded_edges, 1.5 * real.banded_edges + 0.05);
}

TEST(SensorModel, ModelledBandsLieLeftOfNearSurfaces) {
  // The D435i's right imager is the second view: bands on the far side's left, the opposite of
  // what a projector to the camera's left would cast.
  Mean m;
  for (const auto& file : shipped_scenes()) {
    World w(load_scene(file));
    RenderOptions o;
    o.depth_noise = false;
    o.sensor.dropout = o.sensor.edge_invalid = o.sensor.dark_hole = o.sensor.specular_hole = 0;
    o.sensor.grazing_cos = o.sensor.grazing_soft_cos = 0;  // occlusion only
    m.add(test::depth_stats(w.render(w.scene().T_base_camera, o).depth));
  }
  EXPECT_GT(m.done().far_side_left, 0.8) << m.done();
}
