// mapping.tsdf on hand-made depth: a fronto-parallel plane at a known distance.
#include "../common/ply.hpp"
#include "tsdf_map.hpp"

#include <bcse/testing.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace bcse;
using namespace bcse::mapping;

namespace {
// A 0.4 m cube of 1 cm voxels at the origin; the camera 0.5 m below its bottom
// face looks up +z at a plane 0.7 m away, i.e. at base z = 0.2.
constexpr double kVoxel = 0.01;
const std::vector<double> kBounds{0, 0, 0, 0.4, 0.4, 0.4};

CameraIntrinsics intrinsics() {
  CameraIntrinsics k;
  k.width = k.height = 64;
  k.fx = k.fy = 40;
  k.cx = k.cy = 32;
  k.min_depth = 0.1;
  k.max_depth = 3.0;
  return k;
}
Pose camera_at(const Vec3& p, const Mat3& R = Mat3::Identity()) {
  Pose T = Pose::Identity();
  T.linear() = R;
  T.translation() = p;
  return T;
}
RgbdFrame plane_frame(double depth = 0.7, const Pose& T = camera_at({0.2, 0.2, -0.5})) {
  RgbdFrame f;
  f.intrinsics = intrinsics();
  f.depth = DepthImage(64, 64, 1, static_cast<float>(depth));
  f.T_base_camera = T;
  return f;
}
TsdfConfig config(double keyframe_translation = 0.0, double keyframe_rotation = 0.0) {
  TsdfConfig c;
  c.lattice = lattice_over(kBounds, kVoxel);
  c.truncation = 0.03;
  c.keyframes = {keyframe_translation, keyframe_rotation};
  return c;
}
// Centre of voxel (x, y, z) of the test lattice.
Vec3 at(int x, int y, int z) { return kVoxel * Vec3(x + 0.5, y + 0.5, z + 0.5); }
}  // namespace

TEST(TsdfMap, PlaneCellsAreFreeBeforeOccupiedAtAndUnknownBehind) {
  TsdfMap map(config());
  ASSERT_TRUE(map.integrate(plane_frame(), nullptr));
  for (int x : {0, 7, 20, 39})
    for (int y : {0, 13, 20, 39}) {
      // sdf of voxel z is 0.2 - (z + 0.5) cm: > 1 cm up to z = 18, within 1 cm at 19 and 20.
      for (int z = 0; z <= 18; ++z) EXPECT_EQ(map.state(at(x, y, z)), Cell::Free) << x << " " << y << " " << z;
      EXPECT_EQ(map.state(at(x, y, 19)), Cell::Occupied);
      EXPECT_EQ(map.state(at(x, y, 20)), Cell::Occupied);
      for (int z = 21; z < 40; ++z) EXPECT_EQ(map.state(at(x, y, z)), Cell::Unknown) << z;
    }
  // Inside the truncation band behind the surface the sdf is observed; beyond it, not.
  ASSERT_TRUE(map.tsdf(at(20, 20, 21)).has_value());
  EXPECT_NEAR(*map.tsdf(at(20, 20, 21)), -0.015, 1e-5);
  EXPECT_FALSE(map.tsdf(at(20, 20, 30)).has_value());
  EXPECT_NEAR(*map.tsdf(at(20, 20, 5)), 0.03, 1e-6);  // truncated
  EXPECT_EQ(map.state(Vec3(-0.1, 0.2, 0.1)), Cell::Unknown);  // outside the bounds
  EXPECT_TRUE(map.has_signed_distance());
  EXPECT_EQ(map.revision(), 1u);
}

TEST(TsdfMap, GridMatchesCellQueriesAndMarksUnobservedSdfNaN) {
  TsdfMap map(config());
  map.integrate(plane_frame(), nullptr);
  const VoxelGrid g = map.grid();
  ASSERT_EQ(g.cells.size(), 40u * 40 * 40);
  ASSERT_EQ(g.sdf.size(), g.cells.size());
  EXPECT_NEAR(g.lattice.box().extents.x(), 0.4, 1e-12);
  for (int z = 0; z < 40; ++z) {
    const auto i = static_cast<std::size_t>(g.lattice.index(3, 4, z));
    EXPECT_EQ(g.cells[i], map.state(at(3, 4, z)));
    EXPECT_EQ(std::isnan(g.sdf[i]), z >= 23) << z;  // sdf below -3 cm: never observed
  }
}

TEST(TsdfMap, InitialOccupiedFractionIsTheOccupiedShareOfResolvedCells) {
  TsdfMap map(config());
  EXPECT_FALSE(map.initial_occupied_fraction().has_value());
  map.integrate(plane_frame(), nullptr);
  // Every column: 19 free cells, 2 occupied.
  ASSERT_TRUE(map.initial_occupied_fraction().has_value());
  EXPECT_NEAR(*map.initial_occupied_fraction(), 2.0 / 21.0, 1e-12);
  // A second frame does not change what the first one resolved.
  map.integrate(plane_frame(0.65, camera_at({0.2, 0.2, -0.45})), nullptr);
  EXPECT_NEAR(*map.initial_occupied_fraction(), 2.0 / 21.0, 1e-12);
}

TEST(TsdfMap, UnknownLengthAlongRaysMatchesTheGeometry) {
  TsdfMap map(config());
  map.integrate(plane_frame(), nullptr);
  // From below: free space up to the first occupied cell (z = 0.19), nothing unknown.
  auto r = map.cast(Vec3(0.205, 0.205, -0.1), Vec3(0, 0, 1), 2.0);
  ASSERT_TRUE(r.hit.has_value());
  EXPECT_NEAR(*r.hit, 0.29, 1e-9);
  EXPECT_NEAR(r.unknown_length, 0.0, 1e-12);
  // From above: the box is entered at z = 0.4, unknown down to z = 0.21, then cell 20 is occupied.
  r = map.cast(Vec3(0.205, 0.205, 0.5), Vec3(0, 0, -1), 2.0);
  ASSERT_TRUE(r.hit.has_value());
  EXPECT_NEAR(*r.hit, 0.29, 1e-9);
  EXPECT_NEAR(r.unknown_length, 0.19, 1e-9);
  // Oblique, entering through the top face: 0.19 m of height at 45 degrees.
  r = map.cast(Vec3(0.05, 0.205, 0.45), Vec3(1, 0, -1), 2.0);  // direction need not be unit
  ASSERT_TRUE(r.hit.has_value());
  EXPECT_NEAR(*r.hit, 0.24 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(r.unknown_length, 0.19 * std::sqrt(2.0), 1e-9);
  // Stopping short of the surface: all of it unknown, no hit.
  r = map.cast(Vec3(0.205, 0.205, 0.5), Vec3(0, 0, -1), 0.2);
  EXPECT_FALSE(r.hit.has_value());
  EXPECT_NEAR(r.unknown_length, 0.1, 1e-9);
  EXPECT_THROW(map.cast(Vec3::Zero(), Vec3::Zero(), 1.0), std::invalid_argument);
}

TEST(TsdfMap, RenderedDepthFindsThePlaneFromBothSides) {
  TsdfMap map(config());
  map.integrate(plane_frame(), nullptr);
  const auto k = intrinsics();
  DepthImage d = map.render_depth(k, camera_at({0.2, 0.2, -0.3}));
  for (int v = 22; v <= 42; v += 5)
    for (int u = 22; u <= 42; u += 5) EXPECT_NEAR(d.at(u, v), 0.5, 2e-3) << u << "," << v;
  // Looking down from above, through unknown space: the first cell of the surface band.
  const Mat3 flip = Eigen::AngleAxisd(M_PI, Vec3::UnitX()).toRotationMatrix();
  d = map.render_depth(k, camera_at({0.2, 0.2, 0.9}, flip));
  for (int v = 24; v < 40; v += 5)
    for (int u = 24; u < 40; u += 5) EXPECT_NEAR(d.at(u, v), 0.69, kVoxel) << u << "," << v;
  // Looking away from the volume: nothing.
  d = map.render_depth(k, camera_at({0.2, 0.2, -0.5}, flip));
  for (float z : d.data) EXPECT_EQ(z, 0.0f);
}

TEST(TsdfMap, ExcludedPixelsAndInvalidDepthLeaveCellsUnknown) {
  TsdfMap map(config());
  RgbdFrame f = plane_frame();
  MaskImage exclude(64, 64, 1, 0);
  for (int v = 0; v < 64; ++v)
    for (int u = 0; u < 32; ++u) exclude.at(u, v) = 7;  // e.g. the arm's links on the left half
  for (int v = 0; v < 24; ++v)
    for (int u = 32; u < 64; ++u) f.depth.at(u, v) = 0.0f;  // and no return at the top right
  map.integrate(f, &exclude);
  // Voxel x < 20 lies left of the optical axis (u < 32); voxel (30, 1, 19) projects to row 21.
  EXPECT_EQ(map.state(at(5, 25, 10)), Cell::Unknown);
  EXPECT_EQ(map.state(at(5, 25, 19)), Cell::Unknown);
  EXPECT_EQ(map.state(at(30, 25, 10)), Cell::Free);
  EXPECT_EQ(map.state(at(30, 25, 19)), Cell::Occupied);
  EXPECT_EQ(map.state(at(30, 1, 19)), Cell::Unknown);
  MaskImage wrong(32, 32, 1, 0);
  EXPECT_THROW(map.integrate(f, &wrong), std::invalid_argument);
}

TEST(TsdfMap, KeyframesNeedTenCentimetresOrFifteenDegreesFromTheLastOne) {
  TsdfMap map(config(0.10, 15.0));
  const Vec3 p0(0.2, 0.2, -0.5);
  EXPECT_TRUE(map.integrate(plane_frame(0.7, camera_at(p0)), nullptr));
  EXPECT_FALSE(map.integrate(plane_frame(0.7, camera_at(p0 + Vec3(0.06, 0, 0))), nullptr));
  EXPECT_EQ(map.revision(), 1u);
  // Measured from the last keyframe, not the last frame: 0.06 + 0.06 > 0.10.
  EXPECT_TRUE(map.integrate(plane_frame(0.7, camera_at(p0 + Vec3(0.12, 0, 0))), nullptr));
  EXPECT_EQ(map.revision(), 2u);
  const Vec3 p1 = p0 + Vec3(0.12, 0, 0);
  auto yaw = [](double deg) { return Eigen::AngleAxisd(deg * M_PI / 180, Vec3::UnitY()).toRotationMatrix(); };
  EXPECT_FALSE(map.integrate(plane_frame(0.7, camera_at(p1, yaw(10))), nullptr));
  EXPECT_TRUE(map.integrate(plane_frame(0.7, camera_at(p1, yaw(16))), nullptr));
  EXPECT_EQ(map.revision(), 3u);
}

TEST(TsdfMap, SurfaceLiesOnThePlaneWithNormalsTowardsTheCamera) {
  TsdfMap map(config());
  map.integrate(plane_frame(), nullptr);
  const SurfaceCloud s = map.surface();
  ASSERT_EQ(s.points.size(), 40u * 40u);
  ASSERT_EQ(s.normals.size(), s.points.size());
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    EXPECT_NEAR(s.points[i].z(), 0.2, 1e-5);
    EXPECT_NEAR(s.normals[i].z(), -1.0, 1e-6);
  }
}

TEST(TsdfMap, PlyRoundTripKeepsPointsAndNormals) {
  TsdfMap map(config());
  map.integrate(plane_frame(), nullptr);
  const SurfaceCloud s = map.surface();
  const auto path = std::filesystem::temp_directory_path() / "bcse_tsdf_roundtrip.ply";
  write_ply(path, s);
  const SurfaceCloud r = read_ply(path);
  ASSERT_EQ(r.points.size(), s.points.size());
  ASSERT_EQ(r.normals.size(), s.normals.size());
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    EXPECT_LT((r.points[i] - s.points[i]).norm(), 1e-6);
    EXPECT_LT((r.normals[i] - s.normals[i]).norm(), 1e-6);
  }
  // A file cut short says so.
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 10);
  try {
    read_ply(path);
    FAIL() << "truncated file read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(TsdfBackend, StageCreatesIntegratesReportsKeyframesAndWritesPly) {
  auto h = bcse::testing::StageHarness::of<TsdfBackend>(
      {{"bounds", "[0, 0, 0, 0.4, 0.4, 0.4]"}, {"ply_file", "surface.ply"}});
  MaskImage exclude(64, 64, 1, 0);
  auto out = h.run("create", {{"frame", Value::make(plane_frame())}, {"exclude", Value::make(exclude)}});
  const Map& map = out.at("map").as<Map>();
  EXPECT_EQ(map.state(at(20, 20, 19)), Cell::Occupied);
  EXPECT_NEAR(map.voxel_size(), 0.01, 1e-12);
  const auto ply = h.context().output_dir() / "surface.ply";
  ASSERT_TRUE(std::filesystem::exists(ply));
  EXPECT_EQ(read_ply(ply).points.size(), 1600u);
  auto step = h.run("integrate", {{"map", out.at("map")}, {"frame", Value::make(plane_frame())}});
  EXPECT_FALSE(step.at("keyframe").as<bool>());  // same pose: not a new keyframe
  RgbdFrame moved = plane_frame(0.58, camera_at({0.2, 0.2, -0.38}));
  step = h.run("integrate", {{"map", out.at("map")}, {"frame", Value::make(moved)}});
  EXPECT_TRUE(step.at("keyframe").as<bool>());
  EXPECT_EQ(map.revision(), 2u);
}

TEST(TsdfBackend, RejectsTruncationWithinOneVoxelAndMalformedBounds) {
  try {
    bcse::testing::StageHarness::of<TsdfBackend>({{"voxel_size", "0.02"}, {"truncation", "0.015"}});
    FAIL() << "accepted truncation below the voxel size";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("must exceed voxel_size"), std::string::npos) << e.what();
  }
  EXPECT_THROW(bcse::testing::StageHarness::of<TsdfBackend>({{"bounds", "[0, 0, 0, 0.4, 0.4]"}}), std::exception);
  EXPECT_THROW(bcse::testing::StageHarness::of<TsdfBackend>({{"bounds", "[0, 0, 0.5, 0.4, 0.4, 0.4]"}}),
               std::exception);
}

TEST(TsdfBackend, DepthOfTheWrongSizeIsAClearError) {
  auto h = bcse::testing::StageHarness::of<TsdfBackend>({{"bounds", "[0, 0, 0, 0.4, 0.4, 0.4]"}});
  RgbdFrame f = plane_frame();
  f.depth = DepthImage(32, 64, 1, 0.7f);
  try {
    h.run("create", {{"frame", Value::make(f)}});
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("but the intrinsics say 64x64"), std::string::npos) << e.what();
  }
}
