// mapping.tsdf on an analytic scene (a ball resting above a floor, seen from
// above): the extracted surface against the true one, and the fast depth ray
// cast against a fine-step march of what it is documented to return.
#include "../common/nearest.hpp"
#include "tsdf_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <optional>

using namespace bcse;
using namespace bcse::mapping;

namespace {
constexpr double kVoxel = 0.005;
const Vec3 kCentre(0.2, 0.2, 0.15);
constexpr double kRadius = 0.08, kFloor = 0.03;

CameraIntrinsics intrinsics() {
  CameraIntrinsics k;
  k.width = 120;
  k.height = 100;
  k.fx = k.fy = 110;
  k.cx = 59.5;
  k.cy = 49.5;
  k.min_depth = 0.05;
  k.max_depth = 3.0;
  return k;
}
// A camera at p looking at the ball's centre.
Pose look_at(const Vec3& p) {
  const Vec3 z = (kCentre - p).normalized();
  const Vec3 side = z.cross(Vec3::UnitZ());
  const Vec3 x = side.norm() > 1e-6 ? side.normalized() : Vec3::UnitX();
  Pose T = Pose::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = z.cross(x);
  T.linear().col(2) = z;
  T.translation() = p;
  return T;
}
Pose view(double tilt_deg, double azimuth_deg, double dist = 0.45) {
  const double t = tilt_deg * M_PI / 180, a = azimuth_deg * M_PI / 180;
  return look_at(kCentre + dist * Vec3(std::sin(t) * std::cos(a), std::sin(t) * std::sin(a), std::cos(t)));
}
// Distance along the unit ray to the ball or the floor, whichever comes first.
std::optional<double> true_hit(const Vec3& o, const Vec3& d) {
  std::optional<double> best;
  const Vec3 oc = o - kCentre;
  const double b = oc.dot(d), disc = b * b - (oc.squaredNorm() - kRadius * kRadius);
  if (disc >= 0 && -b - std::sqrt(disc) > 0) best = -b - std::sqrt(disc);
  if (d.z() < 0) {
    const double t = (kFloor - o.z()) / d.z();
    if (t > 0 && (!best || t < *best)) best = t;
  }
  return best;
}
Vec3 pixel_dir(const CameraIntrinsics& k, int u, int v) { return Vec3((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0); }
RgbdFrame frame_from(const Pose& T) {
  RgbdFrame f;
  f.intrinsics = intrinsics();
  f.T_base_camera = T;
  f.depth = DepthImage(f.intrinsics.width, f.intrinsics.height, 1, 0.0f);
  for (int v = 0; v < f.intrinsics.height; ++v)
    for (int u = 0; u < f.intrinsics.width; ++u) {
      const Vec3 dc = pixel_dir(f.intrinsics, u, v);
      const auto t = true_hit(T.translation(), T.linear() * dc.normalized());
      if (t) f.depth.at(u, v) = static_cast<float>(*t * dc.normalized().z());
    }
  return f;
}
TsdfMap& scene() {
  static TsdfMap map = [] {
    TsdfConfig c;
    c.lattice = lattice_over({0, 0, 0, 0.4, 0.4, 0.3}, kVoxel);
    c.truncation = 4 * kVoxel;
    c.keyframes = {0, 0};
    TsdfMap m(c);
    m.integrate(frame_from(view(0, 0)), nullptr);
    for (double az = 0; az < 360; az += 45) m.integrate(frame_from(view(40, az)), nullptr);
    return m;
  }();
  return map;
}
}  // namespace

TEST(TsdfRender, SurfaceOfAnAnalyticSceneLiesOnItWithinAFractionOfAVoxel) {
  const SurfaceCloud s = scene().surface();
  ASSERT_GT(s.points.size(), 1000u);
  // Accuracy: every extracted point against the true ball or floor.
  double sum = 0, worst = 0;
  std::vector<Vec3> ball;
  for (const Vec3& p : s.points) {
    const double e = std::min(std::abs((p - kCentre).norm() - kRadius), std::abs(p.z() - kFloor));
    sum += e;
    worst = std::max(worst, e);
  }
  EXPECT_LT(sum / double(s.points.size()), 0.2 * kVoxel);
  EXPECT_LT(worst, 1.0 * kVoxel);
  // Completeness: the upper half of the ball (every view sees it) is covered.
  const PointHash h(s.points, 2 * kVoxel);
  std::vector<Vec3> truth;
  for (int i = 0; i < 400; ++i) {  // Fibonacci points on the upper hemisphere, above the 30 deg line
    const double z = 0.5 + 0.5 * (i + 0.5) / 400.0, phi = i * M_PI * (3 - std::sqrt(5.0));
    const double r = std::sqrt(1 - z * z);
    truth.push_back(kCentre + kRadius * Vec3(r * std::cos(phi), r * std::sin(phi), z));
  }
  EXPECT_LT(mean_nearest(truth, h, 10 * kVoxel), 0.5 * kVoxel);
  for (const Vec3& p : truth) EXPECT_LT(h.nearest(p), 1.5 * kVoxel) << p.transpose();
}

// The documented semantics, marched in steps of 1/50 voxel: the first + to -
// sign change between observed voxels (its root found on the fine steps of the
// interpolated tsdf()), or the entry into an occupied cell not reached from the
// positive side.
std::optional<double> fine_march(const TsdfMap& map, const VoxelGrid& g, const Vec3& o, const Vec3& d) {
  std::int64_t cur = -1;
  float prev_sdf = std::nanf("");  // of the last voxel, NaN when unobserved or none
  double prev_enter = 0;
  for (double t = 0; t < 1.0; t += kVoxel / 50) {
    const auto j = g.lattice.locate(o + t * d);
    const std::int64_t idx = j ? std::int64_t(*j) : -1;
    if (idx == cur) continue;
    const float sd = j ? g.sdf[*j] : std::nanf("");
    if (prev_sdf > 0 && sd <= 0) {
      // Root of the interpolated field between the two voxels.
      std::optional<double> fp;
      for (double s = prev_enter; s <= t + kVoxel; s += kVoxel / 50) {
        const auto f = map.tsdf(o + s * d);
        if (fp && *fp > 0 && f && *f <= 0) return s;
        fp = f;
      }
      return t;
    }
    if (!(prev_sdf > 0) && std::abs(sd) <= kVoxel) return t;
    cur = idx;
    prev_sdf = sd;
    prev_enter = t;
  }
  return std::nullopt;
}

TEST(TsdfRender, FastRayCastMatchesAFineStepMarch) {
  const TsdfMap& map = scene();
  const VoxelGrid g = map.grid();
  const auto k = intrinsics();
  const Pose T = view(25, 70, 0.5);  // a pose none of the frames took
  const DepthImage d = map.render_depth(k, T);
  int compared = 0, agree = 0;
  for (int v = 0; v < k.height; v += 2)
    for (int u = 0; u < k.width; u += 2) {
      const Vec3 dc = pixel_dir(k, u, v).normalized();
      const auto ref = fine_march(map, g, T.translation(), T.linear() * dc);
      if (!ref) {
        EXPECT_EQ(d.at(u, v), 0.0f) << u << "," << v;
        continue;
      }
      ++compared;
      // The cast refines with one secant step on the interpolated field, falling back
      // to the voxel values next to unobserved ones: close to the root, not on it.
      EXPECT_NEAR(d.at(u, v), *ref * dc.z(), 1.5 * kVoxel) << u << "," << v;
      agree += std::abs(d.at(u, v) - *ref * dc.z()) < 0.2 * kVoxel;
    }
  EXPECT_GT(compared, 1000);
  EXPECT_GT(agree, 0.9 * compared);
}

TEST(TsdfRender, SkippingToTheSurfaceBricksChangesNoPixel) {
  const TsdfMap& map = scene();
  const auto k = intrinsics();
  for (const Pose& T : {view(0, 0), view(25, 70, 0.5), view(60, 200, 0.3), look_at(Vec3(0.2, 0.1, 0.2))}) {
    const DepthImage d = map.render_depth(k, T);
    int hits = 0, ties = 0;
    for (int v = 0; v < k.height; ++v)
      for (int u = 0; u < k.width; ++u) {
        const Vec3 dc = pixel_dir(k, u, v).normalized();
        const auto t = map.volume().surface_distance(T.translation(), T.linear() * dc, k.max_depth / dc.z());
        ASSERT_EQ(d.at(u, v) > 0, t.has_value()) << u << "," << v;
        if (!t) continue;
        ++hits;
        // Equal, but where a ray crosses a voxel edge exactly: starting the walk elsewhere
        // may round that tie the other way and read the other voxel.
        const double e = std::abs(d.at(u, v) - *t * dc.z());
        EXPECT_LT(e, 1.5 * kVoxel) << u << "," << v;
        ties += e > 1e-6;
      }
    EXPECT_GT(hits, 1000);
    EXPECT_LE(ties, 2) << "pose " << T.translation().transpose();
  }
}

// render_depth's fast walk against the plain per-voxel walk from the same start,
// bit for bit: views from outside and inside the volume, grazing the floor, and
// axis-aligned ones whose centre rays have zero direction components (a principal
// point on a pixel centre, camera axes along the lattice's).
TEST(TsdfRender, FastWalkIsBitIdenticalToThePlainWalk) {
  const TsdfMap& map = scene();
  CameraIntrinsics k = intrinsics();
  std::vector<Pose> poses = {view(0, 0), view(25, 70, 0.5), view(60, 200, 0.3), view(85, 30, 0.4), view(40, 135, 0.12),
                             look_at(Vec3(0.2, 0.1, 0.2)), look_at(Vec3(0.6, 0.6, 0.5))};
  Pose down = Pose::Identity();  // looking straight down (camera z = -base z)
  down.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  down.translation() = Vec3(0.2, 0.2, 0.5);
  poses.push_back(down);
  Pose side = Pose::Identity();  // looking along +x, level with the ball's centre
  side.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  side.translation() = Vec3(-0.1, 0.2, 0.15);
  poses.push_back(side);
  for (const bool on_pixel : {false, true}) {
    if (on_pixel) k.cx = 60, k.cy = 50;
    for (std::size_t p = 0; p < poses.size(); ++p) {
      const DepthImage fast = map.render_depth(k, poses[p]);
      const DepthImage ref = map.volume().render_depth_reference(k, poses[p]);
      ASSERT_EQ(fast.data.size(), ref.data.size());
      int hits = 0, differ = 0;
      for (std::size_t i = 0; i < ref.data.size(); ++i) {
        hits += ref.data[i] > 0;
        differ += std::memcmp(&fast.data[i], &ref.data[i], sizeof(float)) != 0;
      }
      EXPECT_GT(hits, 500) << "pose " << p;
      EXPECT_EQ(differ, 0) << "pose " << p << (on_pixel ? " (principal point on a pixel)" : "");
    }
  }
}
