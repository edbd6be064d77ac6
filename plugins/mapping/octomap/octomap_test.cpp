// mapping.octomap on hand-made depth, and cell by cell against mapping.tsdf.
#include "../tsdf/tsdf_map.hpp"
#include "octomap_map.hpp"

#include <bcse/testing.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace bcse;
using namespace bcse::mapping;

namespace {
// A 0.4 m cube of 1 cm voxels; the camera 0.5 m below it looks up +z at a plane
// at base z = 0.198, inside voxel layer 19.
constexpr double kVoxel = 0.01;
// 256 pixels over a 77 degree field: 0.44 cm between rays at the plane, under a
// voxel, so every voxel of the plane's layer ends a ray. (With 64 pixels the rays
// lie 1.7 cm apart there: OctoMap, which only updates the voxels rays cross,
// leaves holes that the TSDF, projecting every voxel into the image, does not.)
constexpr int kPx = 256;
constexpr double kF = 160, kC = 128;
const std::vector<double> kBounds{0, 0, 0, 0.4, 0.4, 0.4};

Pose camera_at(const Vec3& p, const Mat3& R = Mat3::Identity()) {
  Pose T = Pose::Identity();
  T.linear() = R;
  T.translation() = p;
  return T;
}
RgbdFrame plane_frame(double depth = 0.698, const Pose& T = camera_at({0.2, 0.2, -0.5})) {
  RgbdFrame f;
  f.intrinsics.width = f.intrinsics.height = kPx;
  f.intrinsics.fx = f.intrinsics.fy = kF;
  f.intrinsics.cx = f.intrinsics.cy = kC;
  f.depth = DepthImage(kPx, kPx, 1, static_cast<float>(depth));
  f.T_base_camera = T;
  return f;
}
OctomapConfig config() {
  OctomapConfig c;
  c.bounds = kBounds;
  c.resolution = kVoxel;
  c.keyframes = {0.0, 0.0};
  return c;
}
Vec3 at(int x, int y, int z) { return kVoxel * Vec3(x + 0.5, y + 0.5, z + 0.5); }
}  // namespace

TEST(OctomapMap, PlaneCellsAreFreeBeforeOccupiedAtAndUnknownBehind) {
  OctomapMap map(config());
  ASSERT_TRUE(map.integrate(plane_frame(), nullptr));
  for (int x : {5, 9, 20, 34})
    for (int y : {5, 21, 34}) {
      for (int z = 0; z < 19; ++z) EXPECT_EQ(map.state(at(x, y, z)), Cell::Free) << x << " " << y << " " << z;
      EXPECT_EQ(map.state(at(x, y, 19)), Cell::Occupied) << x << " " << y;
      for (int z = 20; z < 40; ++z) EXPECT_EQ(map.state(at(x, y, z)), Cell::Unknown) << z;
    }
  EXPECT_FALSE(map.has_signed_distance());
  EXPECT_FALSE(map.tsdf(at(20, 20, 10)).has_value());
  EXPECT_NEAR(*map.initial_occupied_fraction(), 1.0 / 20.0, 1e-12);  // per column: 19 free, 1 occupied
  const VoxelGrid g = map.grid();
  EXPECT_TRUE(g.sdf.empty());
  EXPECT_EQ(g.cells.size(), 40u * 40u * 40u);
  EXPECT_EQ(g.cells[static_cast<std::size_t>(g.lattice.index(5, 6, 19))], Cell::Occupied);
}

TEST(OctomapMap, UnknownLengthFromComputeRayKeysMatchesTheGeometry) {
  OctomapMap map(config());
  map.integrate(plane_frame(), nullptr);
  auto r = map.cast(Vec3(0.205, 0.205, -0.1), Vec3(0, 0, 1), 2.0);
  ASSERT_TRUE(r.hit.has_value());
  EXPECT_NEAR(*r.hit, 0.29, 1e-6);
  EXPECT_NEAR(r.unknown_length, 0.0, 1e-9);
  // From above: unknown from z = 0.4 down to z = 0.2, then layer 19 is occupied.
  r = map.cast(Vec3(0.205, 0.205, 0.5), Vec3(0, 0, -1), 2.0);
  ASSERT_TRUE(r.hit.has_value());
  EXPECT_NEAR(*r.hit, 0.3, 1e-6);
  EXPECT_NEAR(r.unknown_length, 0.2, 1e-6);
  r = map.cast(Vec3(0.05, 0.205, 0.45), Vec3(1, 0, -1), 2.0);
  ASSERT_TRUE(r.hit.has_value());
  EXPECT_NEAR(*r.hit, 0.25 * std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(r.unknown_length, 0.2 * std::sqrt(2.0), 1e-6);
}

TEST(OctomapMap, RenderedDepthAndSurfaceFindThePlane) {
  OctomapMap map(config());
  map.integrate(plane_frame(), nullptr);
  const DepthImage d = map.render_depth(plane_frame().intrinsics, camera_at({0.2, 0.2, -0.3}));
  for (int v = kPx / 4; v < 3 * kPx / 4; v += kPx / 12)
    for (int u = kPx / 4; u < 3 * kPx / 4; u += kPx / 12) EXPECT_NEAR(d.at(u, v), 0.49, 1e-4) << u << "," << v;  // entry of layer 19
  const SurfaceCloud s = map.surface();
  ASSERT_EQ(s.points.size(), 1600u);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    EXPECT_NEAR(s.points[i].z(), 0.195, 1e-9);
    EXPECT_NEAR(s.normals[i].z(), -1.0, 1e-9);
  }
}

TEST(OctomapMap, ExcludedPixelsLeaveCellsUnknown) {
  OctomapMap map(config());
  MaskImage exclude(kPx, kPx, 1, 0);
  for (int v = 0; v < kPx; ++v)
    for (int u = 0; u < kPx / 2; ++u) exclude.at(u, v) = 1;
  map.integrate(plane_frame(), &exclude);
  EXPECT_EQ(map.state(at(5, 25, 19)), Cell::Unknown);
  EXPECT_EQ(map.state(at(5, 25, 2)), Cell::Unknown);
  EXPECT_EQ(map.state(at(30, 25, 19)), Cell::Occupied);
  EXPECT_EQ(map.state(at(30, 25, 2)), Cell::Free);
}

TEST(OctomapMap, BothBackendsAgreeOnCellStatesForTheSameFrames) {
  OctomapMap oct(config());
  TsdfConfig tc;
  tc.lattice = lattice_over(kBounds, kVoxel);
  tc.truncation = 0.03;
  tc.keyframes = {0.0, 0.0};
  TsdfMap tsdf(tc);
  // The plane, then a tilted view of it from the side.
  const Pose oblique = camera_at({-0.15, 0.2, -0.3}, Eigen::AngleAxisd(0.5, Vec3::UnitY()).toRotationMatrix());
  RgbdFrame second = plane_frame();
  second.T_base_camera = oblique;
  for (int v = 0; v < kPx; ++v)
    for (int u = 0; u < kPx; ++u) {
      // Depth of the plane z = 0.198 along pixel (u, v) of the tilted camera.
      const Vec3 dir = oblique.linear() * Vec3((u - kC) / kF, (v - kC) / kF, 1.0);
      const double t = (0.198 - oblique.translation().z()) / dir.z();
      second.depth.at(u, v) = static_cast<float>(t);
    }
  for (const RgbdFrame& f : {plane_frame(), second}) {
    oct.integrate(f, nullptr);
    tsdf.integrate(f, nullptr);
  }
  const VoxelGrid a = oct.grid(), b = tsdf.grid();
  ASSERT_EQ(a.cells.size(), b.cells.size());
  std::size_t agree = 0, free_both = 0, free_either = 0, occ_oct = 0, occ_oct_in_tsdf = 0;
  for (std::size_t i = 0; i < a.cells.size(); ++i) {
    agree += a.cells[i] == b.cells[i];
    free_both += a.cells[i] == Cell::Free && b.cells[i] == Cell::Free;
    free_either += a.cells[i] == Cell::Free || b.cells[i] == Cell::Free;
    if (a.cells[i] == Cell::Occupied) {
      ++occ_oct;
      occ_oct_in_tsdf += b.cells[i] == Cell::Occupied;
    }
  }
  const double n = double(a.cells.size());
  std::printf("agree %.4f, free overlap %.4f, octomap occupied also TSDF-occupied %.4f\n", agree / n,
              double(free_both) / free_either, double(occ_oct_in_tsdf) / occ_oct);
  EXPECT_GT(agree / n, 0.97);
  EXPECT_GT(double(free_both) / free_either, 0.98);
  EXPECT_GT(double(occ_oct_in_tsdf) / occ_oct, 0.95);
}

TEST(OctomapBackend, HasNoSignedDistanceFeatureAndKeepsKeyframes) {
  const StageSpec spec = OctomapBackend::spec();
  EXPECT_EQ(std::count(spec.provides.begin(), spec.provides.end(), "signed_distance"), 0);
  const StageSpec tsdf_spec = TsdfBackend::spec();
  EXPECT_EQ(std::count(tsdf_spec.provides.begin(), tsdf_spec.provides.end(), "signed_distance"), 1);
  auto h = bcse::testing::StageHarness::of<OctomapBackend>({{"bounds", "[0, 0, 0, 0.4, 0.4, 0.4]"}});
  auto out = h.run("create", {{"frame", Value::make(plane_frame())}});
  const Map& map = out.at("map").as<Map>();
  EXPECT_EQ(map.state(at(20, 20, 19)), Cell::Occupied);
  auto step = h.run("integrate", {{"map", out.at("map")}, {"frame", Value::make(plane_frame())}});
  EXPECT_FALSE(step.at("keyframe").as<bool>());
  step = h.run("integrate", {{"map", out.at("map")}, {"frame", Value::make(plane_frame(0.578, camera_at({0.2, 0.2, -0.38})))}});
  EXPECT_TRUE(step.at("keyframe").as<bool>());
  EXPECT_EQ(map.revision(), 2u);
  EXPECT_THROW(bcse::testing::StageHarness::of<OctomapBackend>({{"bounds", "[0, 0, 0, 0.4, 0.4, -1]"}}), std::exception);
}
