// mapping.tsdf on the 50 real Kinect frames of ../shared/data/rgbd-7scenes-50
// at 6 mm: the surface against Open3D's, and ray-cast depth against the sensor.
#include "../common/nearest.hpp"
#include "../common/ply.hpp"
#include "../common/seven_scenes.hpp"
#include "shared_data.hpp"
#include "tsdf_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>

using namespace bcse;
using namespace bcse::mapping;

namespace {
const std::filesystem::path kData = std::filesystem::path(BCSE_SHARED_DIR) / "data/rgbd-7scenes-50";
// The region of the reference surface (its .json bounds), in the world frame of pose.txt.
const std::vector<double> kBounds{-2.65, -1.65, 1.23, 0.2, 0.52, 3.68};

struct Fused {
  std::vector<RgbdFrame> frames;
  std::unique_ptr<TsdfMap> map;
};
const Fused& fused() {
  static const Fused f = [] {
    Fused out;
    out.frames = load_seven_scenes(kData);
    TsdfConfig c;
    c.lattice = lattice_over(kBounds, 0.006);
    c.truncation = 0.03;  // 5 voxels, as the reference
    c.max_weight = 1e6;
    c.surface_min_weight = 3.0;  // the reference's extract_point_cloud weight_threshold
    c.keyframes = {0.0, 0.0};    // every frame, as the reference
    out.map = std::make_unique<TsdfMap>(c);
    for (const auto& fr : out.frames) out.map->integrate(fr, nullptr);
    return out;
  }();
  return f;
}
}  // namespace

TEST(TsdfShared, SurfaceOfFiftyRealFramesMatchesOpen3dWithinOneVoxel) {
  BCSE_REQUIRE_SHARED(kData);
  const auto& f = fused();
  const OrientedBox3 box = f.map->bounds();
  std::vector<Vec3> ours = f.map->surface().points, ref;
  for (const auto& p : read_ply(kData / "reference/open3d_vbg_6mm_surface.ply").points)
    if (box.contains(p)) ref.push_back(p);
  ours.erase(std::remove_if(ours.begin(), ours.end(), [&](const Vec3& p) { return !box.contains(p); }), ours.end());
  ASSERT_GT(ref.size(), 300000u);
  ASSERT_GT(ours.size(), 0.8 * ref.size());
  const PointHash h_ref(ref, 0.012), h_ours(ours, 0.012);
  // Distances capped at 3 cm (the truncation): a stray point counts, but not without bound.
  const double acc = mean_nearest(ours, h_ref, 0.03), comp = mean_nearest(ref, h_ours, 0.03);
  const double chamfer = 0.5 * (acc + comp);
  std::printf("ours %zu points, reference %zu; accuracy %.2f mm, completeness %.2f mm, Chamfer %.2f mm\n",
              ours.size(), ref.size(), 1e3 * acc, 1e3 * comp, 1e3 * chamfer);
  EXPECT_LT(chamfer, 0.006);
}

TEST(TsdfShared, RayCastDepthMatchesTheSensorWithinOneCentimetre) {
  BCSE_REQUIRE_SHARED(kData);
  const auto& f = fused();
  for (std::size_t idx : {0u, 25u, 49u}) {
    const RgbdFrame& fr = f.frames[idx];
    const DepthImage d = f.map->render_depth(fr.intrinsics, fr.T_base_camera);
    std::vector<double> err;
    std::size_t valid = 0;
    for (std::size_t i = 0; i < d.data.size(); ++i) {
      if (fr.depth.data[i] <= 0) continue;
      ++valid;
      if (d.data[i] > 0) err.push_back(std::abs(double(d.data[i]) - fr.depth.data[i]));
    }
    ASSERT_GT(err.size(), valid * 8 / 10) << "frame " << idx << ": too few pixels hit";
    std::nth_element(err.begin(), err.begin() + err.size() / 2, err.end());
    const double median = err[err.size() / 2];
    std::printf("frame %zu: %zu of %zu valid pixels hit, median error %.2f mm\n", idx, err.size(), valid, 1e3 * median);
    EXPECT_LT(median, 0.01) << "frame " << idx;
  }
}

// The bytes of render_depth on frames 0, 25 and 49, pinned: the view scorer and the
// grasp sampler read these depths, so a change of any pixel changes run records.
// Recorded from main at ca532f6 (x86-64, no FMA contraction); a speed-up of the walk
// must keep them, `tsdf_render_compare` (bench) says which pixels moved and by how much.
TEST(TsdfShared, RenderedDepthBytesArePinned) {
  BCSE_REQUIRE_SHARED(kData);
  const auto& f = fused();
  const std::pair<std::size_t, std::uint64_t> pinned[] = {
      {0, 0x42533c6b38f67485ull}, {25, 0x6ed10a54e86dc932ull}, {49, 0x140878b5a6b1249eull}};
  for (const auto& [idx, hash] : pinned) {
    const DepthImage d = f.map->render_depth(f.frames[idx].intrinsics, f.frames[idx].T_base_camera);
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the image's bytes
    const auto* p = reinterpret_cast<const unsigned char*>(d.data.data());
    for (std::size_t i = 0; i < d.data.size() * sizeof(float); ++i) h = (h ^ p[i]) * 1099511628211ull;
    EXPECT_EQ(h, hash) << "frame " << idx;
  }
}

// The fast walk of render_depth against the plain per-voxel walk, pixel by pixel and
// bit for bit, on the real map: from frames' own poses, a pose moved back out of the
// volume, and one turned away from the camera path.
TEST(TsdfShared, FastRenderIsBitIdenticalToThePlainWalkOnTheRealMap) {
  BCSE_REQUIRE_SHARED(kData);
  const auto& f = fused();
  std::vector<Pose> poses = {f.frames[0].T_base_camera, f.frames[25].T_base_camera, f.frames[49].T_base_camera};
  Pose back = f.frames[25].T_base_camera;
  back.translation() = back * Vec3(0.1, -0.05, -0.6);
  poses.push_back(back);
  Pose turned = f.frames[10].T_base_camera;
  turned.linear() = turned.linear() * Eigen::AngleAxisd(0.5, Vec3(0.3, 1, 0.2).normalized()).toRotationMatrix();
  poses.push_back(turned);
  const CameraIntrinsics& k = f.frames[0].intrinsics;
  for (std::size_t p = 0; p < poses.size(); ++p) {
    const DepthImage fast = f.map->render_depth(k, poses[p]);
    const DepthImage ref = f.map->volume().render_depth_reference(k, poses[p]);
    ASSERT_EQ(fast.data.size(), ref.data.size());
    std::size_t hit = 0, differ = 0;
    for (std::size_t i = 0; i < ref.data.size(); ++i) {
      hit += ref.data[i] > 0;
      differ += std::memcmp(&fast.data[i], &ref.data[i], sizeof(float)) != 0;
    }
    EXPECT_GT(hit, 5000u) << "pose " << p;
    EXPECT_EQ(differ, 0u) << "pose " << p << ": " << differ << " of " << hit << " pixels differ";
  }
}
