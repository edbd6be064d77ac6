#include "sampler.hpp"

#include "search_map_clearance.hpp"

#include <bcse/robot/observation_pose.hpp>

#include <pcl/features/normal_3d.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <map>
#include <cmath>
#include <numbers>

namespace bcse::grasp {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// m: a part thinner than this across the closing direction is pinched whatever its faces.
constexpr double kThinPart = 0.02;

// splitmix64: bit-exact across platforms, unlike std distributions.
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
};

}  // namespace

namespace {

Vec3 any_perpendicular(const Vec3& a) {
  const Vec3 h = std::abs(a.z()) < 0.9 ? Vec3(0, 0, 1) : Vec3(1, 0, 0);
  return a.cross(h).normalized();
}

double angle_between(const Mat3& A, const Mat3& B) {
  const double c = std::clamp(((A.transpose() * B).trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c);
}

enum Label : std::uint8_t { Plane, TargetObject, Other };

}  // namespace

Cell LocalGeometry::state(const Vec3& p) const {
  if (fine)
    if (const auto i = fine->lattice().locate(p)) {
      const Cell c = fine->state_at(static_cast<std::size_t>(*i));
      if (c != Cell::Unknown) return c;
    }
  return map.state(p);
}

std::optional<double> LocalGeometry::sdf(const Vec3& p) const {
  if (fine && fine->contains(p)) {
    if (auto s = fine->sdf_smooth(p)) return s;
    if (auto s = fine->sdf(p)) return s;
  }
  return map.tsdf(p);
}

bool LocalGeometry::blocks(const Vec3& p) const {
  // The fine map's observed cells answer alone (the policy: occupied always
  // blocks, free never), one look-up; the rest falls to the search map.
  if (fine)
    if (const auto i = fine->lattice().locate(p)) {
      const Cell c = fine->state_at(static_cast<std::size_t>(*i));
      if (c != Cell::Unknown) return c == Cell::Occupied;
    }
  const Cell c = map.state(p);
  if (c == Cell::Unknown && !resting.empty()) {
    const auto i = rest_lattice.locate(p);
    if (i && !resting[static_cast<std::size_t>(*i)]) return false;  // nothing resting can reach it
  }
  return policy.blocks(c, p, BodyKind::Gripper);
}

namespace {

// A box's sample points: a lattice of at most `spacing`, faces included,
// index (i, j, k) in [0, n]^3. Every order of visiting them computes the same
// points, so a check's yes or no does not depend on the order.
struct BoxSamples {
  Pose T;
  Vec3 size;
  Eigen::Vector3i n;
  BoxSamples(const Pose& T_box, const Vec3& box_size, double spacing)
      : T(T_box), size(box_size), n((box_size / spacing).array().ceil().cast<int>().max(1).matrix()) {}
  Vec3 point(int i, int j, int k) const {
    const Vec3 l(size.x() * (double(i) / n.x() - 0.5), size.y() * (double(j) / n.y() - 0.5),
                 size.z() * (double(k) / n.z() - 0.5));
    return T * l;
  }
};

// Calls f(p) on the sample points in x, y, z order until it returns false;
// whether it never did.
template <class F>
bool each_point(const BoxSamples& b, F&& f) {
  for (int i = 0; i <= b.n.x(); ++i)
    for (int j = 0; j <= b.n.y(); ++j)
      for (int k = 0; k <= b.n.z(); ++k)
        if (!f(b.point(i, j, k))) return false;
  return true;
}

template <class F>
bool each_point(const Pose& T_box, const Vec3& size, double spacing, F&& f) {
  return each_point(BoxSamples(T_box, size, spacing), f);
}

// The fingers' boxes at g, open to g.width (left, then right).
std::array<Pose, 2> finger_poses(const GripperGeometry& gr, const Grasp& g) {
  const Pose& T = g.T_base_grasp;
  std::array<Pose, 2> out{T, T};
  for (int s = 0; s < 2; ++s) {
    const double side = s ? 1.0 : -1.0;
    out[std::size_t(s)].translation() = T * Vec3(0, side * (0.5 * g.width + 0.5 * gr.finger_size.y()), gr.finger_centre_z);
  }
  return out;
}

// Left finger, right finger, palm: the boxes gripper_clear samples.
std::array<BoxSamples, 3> gripper_samples(const GripperGeometry& gr, const Grasp& g) {
  const auto F = finger_poses(gr, g);
  return {BoxSamples(F[0], gr.finger_size, 0.004), BoxSamples(F[1], gr.finger_size, 0.004),
          BoxSamples(g.T_base_grasp * gr.T_grasp_palm, gr.palm_size, 0.008)};
}

}  // namespace

bool gripper_clear(const LocalGeometry& geo, const GripperGeometry& gr, const Grasp& g, double* clearance, std::string* why) {
  // Every sample point against the maps, the fingers' then the palm's (the
  // first blocking one names the reason); only a clear pose is measured.
  const auto boxes = gripper_samples(gr, g);
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const bool finger = b < 2;
    const bool ok = each_point(boxes[b], [&](const Vec3& p) {
      if (!geo.blocks(p)) return true;
      if (why) *why = (geo.state(p) == Cell::Occupied ? "occupied" : "unknown") +
                      std::string(geo.fine && geo.fine->contains(p) && geo.fine->state(p) != Cell::Unknown ? " (fine)" : " (map)") +
                      (finger ? " finger" : " palm");
      return false;
    });
    if (!ok) return false;
  }
  if (clearance) *clearance = finger_clearance(geo, gr, g);
  return true;
}

bool gripper_clear_fast(const LocalGeometry& geo, const GripperGeometry& gr, const Grasp& g, BlockingProbe& probe) {
  // Most variants are blocked, and by a region several samples wide: ask the
  // point that blocked the last variant, then a lattice of every third sample,
  // then all of them (a few asked twice; each answer is the same every time).
  const auto boxes = gripper_samples(gr, g);
  if (probe.box >= 0 && geo.blocks(boxes[std::size_t(probe.box)].point(probe.i, probe.j, probe.k))) return false;
  for (const int stride : {3, 1})
    for (std::size_t b = 0; b < boxes.size(); ++b) {
      const BoxSamples& s = boxes[b];
      for (int i = 0; i <= s.n.x(); i += stride)
        for (int j = 0; j <= s.n.y(); j += stride)
          for (int k = 0; k <= s.n.z(); k += stride)
            if (geo.blocks(s.point(i, j, k))) {
              probe = {int(b), i, j, k};
              return false;
            }
    }
  return true;
}

double finger_clearance(const LocalGeometry& geo, const GripperGeometry& gr, const Grasp& g) {
  double min_sdf = 0.01;
  for (const Pose& F : finger_poses(gr, g))
    each_point(F, gr.finger_size, 0.004, [&](const Vec3& p) {
      if (auto s = geo.sdf(p)) min_sdf = std::min(min_sdf, std::max(0.0, *s));
      return true;
    });
  return min_sdf / 0.01;
}

SampleResult sample_grasps(const LocalGeometry& geo, const Vec3& p_star, const OrientedBox3* box,
                           const GripperGeometry& gr, const SamplerOptions& o, std::uint64_t seed,
                           const std::function<bool(const SampleResult&)>& surface_only) {
  SampleResult out;
  using Cloud = pcl::PointCloud<pcl::PointNormal>;
  Cloud::Ptr pooled(new Cloud);
  std::vector<int> view_of;

  // 1. K virtual depth views around p*, each back-projected and given PCL normals
  //    oriented towards its virtual camera.
  CameraIntrinsics k;
  k.width = k.height = o.view_pixels;
  k.fx = k.fy = 0.5 * o.view_pixels * o.view_distance / o.crop_radius;
  k.cx = k.cy = 0.5 * o.view_pixels;
  k.min_depth = 0.01;
  k.max_depth = o.view_distance + 2 * o.crop_radius;
  const bool use_fine = geo.fine && geo.fine->frames() > 0 && geo.fine->contains(p_star);
  // The views' depth is rendered on both cores (pure ray marches, no shared
  // state); PCL's part stays on this thread, in view order (PCL enters OpenMP
  // regions, whose per-thread pools outlive TBB's workers).
  const std::size_t n_views = static_cast<std::size_t>(std::max(0, o.virtual_views));
  std::vector<Vec3> eyes(n_views);
  std::vector<Pose> poses(n_views);
  std::vector<DepthImage> depths(n_views);
  for (std::size_t v = 0; v < n_views; ++v) {
    Vec3 dir(0, 0, 1);
    if (v > 0) {
      const double az = 2 * std::numbers::pi * double(v - 1) / std::max(1, o.virtual_views - 1), el = 50 * kDeg;
      dir = Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    }
    eyes[v] = p_star + o.view_distance * dir;
    poses[v] = robot::camera_look_at(eyes[v], p_star);
  }
  tbb::parallel_for(std::size_t(0), n_views, [&](std::size_t v) {
    depths[v] = use_fine ? geo.fine->render_depth(k, poses[v]) : geo.map.render_depth(k, poses[v]);
  });
  for (std::size_t v = 0; v < n_views; ++v) {
    const Vec3& eye = eyes[v];
    const Pose& T = poses[v];
    const DepthImage& d = depths[v];
    pcl::PointCloud<pcl::PointXYZ>::Ptr pts(new pcl::PointCloud<pcl::PointXYZ>);
    for (int y = 0; y < d.height; ++y)
      for (int x = 0; x < d.width; ++x) {
        const float z = d.at(x, y);
        if (!(z > 0)) continue;
        const Vec3 p = T * k.unproject(x + 0.5, y + 0.5, z);
        if ((p - p_star).norm() > o.crop_radius) continue;
        pts->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
      }
    if (pts->size() < 3) continue;
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setInputCloud(pts);
    ne.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
    ne.setRadiusSearch(o.normal_radius);
    ne.setViewPoint(float(eye.x()), float(eye.y()), float(eye.z()));
    pcl::PointCloud<pcl::Normal> normals;
    ne.compute(normals);
    for (std::size_t i = 0; i < pts->size(); ++i) {
      const auto& n = normals[i];
      if (!std::isfinite(n.normal_x)) continue;
      pcl::PointNormal pn;
      pn.x = (*pts)[i].x, pn.y = (*pts)[i].y, pn.z = (*pts)[i].z;
      pn.normal_x = n.normal_x, pn.normal_y = n.normal_y, pn.normal_z = n.normal_z;
      pooled->push_back(pn);
      view_of.push_back(int(v));
    }
  }
  const auto P = [&](std::size_t i) { return Vec3((*pooled)[i].x, (*pooled)[i].y, (*pooled)[i].z); };
  const auto N = [&](std::size_t i) {
    return Vec3((*pooled)[i].normal_x, (*pooled)[i].normal_y, (*pooled)[i].normal_z).normalized();
  };
  out.cloud.reserve(pooled->size());
  for (std::size_t i = 0; i < pooled->size(); ++i) out.cloud.push_back(P(i));
  if (pooled->size() < 10) return out;

  // 2. The support plane: the lowest well-populated height of upward-facing
  //    points below p* (a deterministic histogram rather than RANSAC, whose
  //    PCL generator is seeded from the clock).
  constexpr double bin = 0.004;
  std::map<int, int> hist;
  for (std::size_t i = 0; i < pooled->size(); ++i)
    if (N(i).z() > std::cos(12 * kDeg) && P(i).z() < p_star.z() - 0.005) ++hist[int(std::floor(P(i).z() / bin))];
  out.support_height = -1e9;
  const int needed = std::max(20, int(pooled->size() / 50));
  for (const auto& [b, n] : hist)
    if (n >= needed) {
      out.support_height = (b + 1) * bin;
      break;
    }

  // 3. Connected components above the plane; the target is p*'s component
  //    within r of p* (or the given box).
  pcl::PointCloud<pcl::PointXYZ>::Ptr above(new pcl::PointCloud<pcl::PointXYZ>);
  std::vector<std::size_t> above_index;
  std::vector<Label> label(pooled->size(), Plane);
  // The plane keeps its noisy upward-facing points a little above it (depth
  // noise): they are not a neighbour standing between the fingers.
  const double cos_up = std::cos(25 * kDeg);
  for (std::size_t i = 0; i < pooled->size(); ++i)
    if (P(i).z() > out.support_height + 0.004 && !(P(i).z() < out.support_height + 0.012 && N(i).z() > cos_up)) {
      above->push_back(pcl::PointXYZ((*pooled)[i].x, (*pooled)[i].y, (*pooled)[i].z));
      above_index.push_back(i);
      label[i] = Other;
    }
  std::vector<bool> is_target(pooled->size(), false);
  if (!above->empty()) {
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    tree->setInputCloud(above);
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
    ec.setClusterTolerance(o.cluster_tolerance);
    ec.setMinClusterSize(1);
    ec.setSearchMethod(tree);
    ec.setInputCloud(above);
    std::vector<pcl::PointIndices> clusters;
    ec.extract(clusters);
    std::vector<int> cluster_of(above->size(), -1);
    for (std::size_t c = 0; c < clusters.size(); ++c)
      for (int i : clusters[c].indices) cluster_of[static_cast<std::size_t>(i)] = int(c);
    // A few points on their own are speckle of the map's surface, not an object
    // standing between the fingers: left out like the plane.
    for (std::size_t c = 0; c < clusters.size(); ++c)
      if (int(clusters[c].indices.size()) < o.min_cluster)
        for (int i : clusters[c].indices) label[above_index[static_cast<std::size_t>(i)]] = Plane;
    if (box) {
      // Target surface: inside the box. Its object: every component with surface
      // inside the box (its points just outside the box are not a neighbour).
      std::vector<char> boxed(clusters.size(), 0);
      for (std::size_t j = 0; j < above->size(); ++j)
        if (label[above_index[j]] != Plane && box->contains(P(above_index[j]))) boxed[std::size_t(cluster_of[j])] = 1;
      for (std::size_t j = 0; j < above->size(); ++j) {
        const std::size_t i = above_index[j];
        if (label[i] == Plane || !boxed[std::size_t(cluster_of[j])]) continue;
        label[i] = TargetObject;
        is_target[i] = box->contains(P(i));
      }
    }
    std::vector<int> nn;
    std::vector<float> d2;
    const pcl::PointXYZ q(float(p_star.x()), float(p_star.y()), float(p_star.z()));
    int tc = -1;  // p*'s component: that of its nearest point that is not speckle
    const int found = tree->nearestKSearch(q, 32, nn, d2);
    for (int k = 0; k < found && tc < 0 && d2[std::size_t(k)] < 0.02 * 0.02; ++k) {
      const int c = cluster_of[static_cast<std::size_t>(nn[std::size_t(k)])];
      if (int(clusters[std::size_t(c)].indices.size()) >= o.min_cluster) tc = c;
    }
    if (!box && tc >= 0) {
      // The target's own underside: a round object's lower half, seen past its
      // widest part, is rendered apart from its top (a sparse band at the
      // equator). A component below the target's, under its footprint and
      // within two tolerances of it, is the same object, not a neighbour
      // (a neighbour stands beside it, its middle outside the footprint).
      std::vector<char> joined(clusters.size(), 0);
      joined[std::size_t(tc)] = 1;
      {
        pcl::PointCloud<pcl::PointXYZ>::Ptr own(new pcl::PointCloud<pcl::PointXYZ>);
        Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
        double mean_z = 0;
        for (int i : clusters[std::size_t(tc)].indices) {
          const auto& a = (*above)[std::size_t(i)];
          own->push_back(a);
          lo = lo.cwiseMin(Vec3(a.x, a.y, a.z)), hi = hi.cwiseMax(Vec3(a.x, a.y, a.z));
          mean_z += a.z;
        }
        mean_z /= double(own->size());
        pcl::KdTreeFLANN<pcl::PointXYZ> own_tree;
        own_tree.setInputCloud(own);
        std::vector<int> k1(1);
        std::vector<float> k1d(1);
        for (std::size_t c = 0; c < clusters.size(); ++c) {
          if (joined[c] || int(clusters[c].indices.size()) < o.min_cluster) continue;
          Vec3 mean = Vec3::Zero();
          double top = -1e9, gap = 1e9;
          for (int i : clusters[c].indices) {
            const auto& a = (*above)[std::size_t(i)];
            mean += Vec3(a.x, a.y, a.z);
            top = std::max(top, double(a.z));
            if (own_tree.nearestKSearch(a, 1, k1, k1d) == 1) gap = std::min(gap, std::sqrt(double(k1d[0])));
          }
          mean /= double(clusters[c].indices.size());
          if (top < mean_z && gap < 2 * o.cluster_tolerance && mean.x() > lo.x() && mean.x() < hi.x() &&
              mean.y() > lo.y() && mean.y() < hi.y())
            joined[c] = 1;
        }
      }
      for (std::size_t j = 0; j < above->size(); ++j)
        if (joined[std::size_t(cluster_of[j])]) {
          const std::size_t i = above_index[j];
          label[i] = TargetObject;
          is_target[i] = (P(i) - p_star).norm() <= o.target_radius;
        }
    }
  }
  for (std::size_t i = 0; i < pooled->size(); ++i) {
    if (is_target[i]) out.target.push_back(P(i));
    else if (label[i] == TargetObject) out.object.push_back(P(i));
    else if (label[i] == Other) out.neighbours.push_back(P(i));
  }
  if (out.target.empty()) return out;
  if (surface_only && surface_only(out)) {
    out.surface_only = true;
    return out;
  }

  pcl::KdTreeFLANN<pcl::PointNormal> tree;
  tree.setInputCloud(pooled);

  // 4. Seeds per virtual view; antipodal partners along axes in the friction cone,
  //    found by marching the signed distance through the target to its far side.
  const double cone = o.friction_cone_deg * kDeg;
  const double step = geo.fine ? geo.fine->lattice().voxel / 3 : geo.map.voxel_size() / 3;
  const double max_span = gr.max_opening - 2 * 0.004;
  Rng rng{seed};
  // Checks and scores one pose: target support under each finger, a target point
  // and no neighbour between the fingers, fingers and palm clear of the local map
  // and of the search map as the driver sees it (its cells reach farther than
  // the local map's). A blocked pose is opened wider, up to the stroke, then
  // backed off along its approach, up to `max_retreat`, while the support
  // holds: the first clear variant is kept. Reads only, so the poses are
  // checked in parallel and their verdicts counted in the order they were made.
  struct Verdict {
    enum Kind : std::uint8_t { Kept, Neighbour, Support, Collision } kind = Kept;
    bool adjusted = false;
    std::string blocked_by;  ///< Collision: what blocked its first variant
    Candidate cand;
  };
  const auto consider = [&](Grasp g, double span, const std::vector<int>& near, int view, double weight) -> Verdict {
    const Vec3 centre = g.T_base_grasp * Vec3(0, 0, gr.finger_centre_z);
    const auto between = [&](const Vec3& l, double width) {
      return std::abs(l.x()) <= 0.5 * gr.finger_size.x() && std::abs(l.y()) <= 0.5 * width &&
             std::abs(l.z()) <= 0.5 * gr.finger_size.z();
    };
    std::vector<Vec3> local;  // the neighbourhood in the fingers' frame, the plane left out
    std::vector<std::size_t> which;
    for (int j : near) {
      const auto ju = static_cast<std::size_t>(j);
      if (label[ju] == Plane) continue;
      local.push_back(g.T_base_grasp.linear().transpose() * (P(ju) - centre));
      which.push_back(ju);
    }
    // 0: fine; 1: a neighbour between the fingers; 2: too little target under a finger.
    int left = 0, right = 0;
    Vec3 left_sum = Vec3::Zero(), right_sum = Vec3::Zero();  // contact points, fingers' frame
    const auto associate = [&](double width, double retreat) {
      left = right = 0;
      left_sum.setZero(), right_sum.setZero();
      bool near_target = false;
      for (std::size_t k = 0; k < local.size(); ++k) {
        const Vec3 l = local[k] + Vec3(0, 0, retreat);
        if (!between(l, width)) continue;
        if (label[which[k]] == Other) return 1;
        near_target = near_target || is_target[which[k]];
        if (std::abs(l.y()) > 0.5 * span - 0.01) {
          (l.y() < 0 ? left : right)++;
          (l.y() < 0 ? left_sum : right_sum) += l;
        }
      }
      return !near_target || std::min(left, right) < o.min_support ? 2 : 0;
    };
    if (const int a = associate(g.width, 0)) return {a == 1 ? Verdict::Neighbour : Verdict::Support, false, {}, {}};
    Candidate cand;
    cand.view = view;
    std::string why;
    const Grasp asked = g;
    bool clear = false;
    BlockingProbe probe;
    for (double retreat = 0; !clear && retreat <= o.max_retreat + 1e-9; retreat += o.retreat_step) {
      if (retreat > 0 && associate(asked.width, retreat)) break;  // backed off past the target
      g = asked;
      g.T_base_grasp.translation() -= retreat * asked.T_base_grasp.linear().col(2);
      while (true) {
        // The first variant names what blocks the pose (the local maps asked
        // first); the others only need a yes or no, the cheaper search map first.
        std::string blocked;
        const bool ok = why.empty() ? gripper_clear(geo, gr, g, nullptr, &blocked) &&
                                          (!geo.search || geo.search->gripper_clear(gr, g, &blocked))
                                    : (!geo.search || geo.search->gripper_clear(gr, g)) &&
                                          gripper_clear_fast(geo, gr, g, probe);
        if (ok) {
          cand.clearance = finger_clearance(geo, gr, g);  // measured on the kept variant only
          clear = true;
          break;
        }
        if (why.empty()) why = blocked;
        const double wider = std::min(gr.max_opening, g.width + o.opening_step);
        if (wider <= g.width + 1e-9 || associate(wider, retreat) == 1) break;  // no wider, or onto a neighbour
        g.width = wider;
      }
    }
    if (!clear) return {Verdict::Collision, false, why, {}};
    associate(g.width, (g.T_base_grasp.translation() - asked.T_base_grasp.translation()).norm());
    const bool adjusted =
        g.width > asked.width || !g.T_base_grasp.translation().isApprox(asked.T_base_grasp.translation());
    const Vec3 z = g.T_base_grasp.linear().col(2);
    cand.support = std::min(left, right);
    cand.approach = std::clamp(-z.z(), 0.0, 1.0);
    // Closeness to p* of what the fingers meet: the farther finger's contact
    // centroid (a pinch across a mug's handle at p* meets it within ~1 cm; a
    // closing from the handle across to the body's wall, whose middle may be
    // nearer p*, meets the wall 2.5-4 cm away and lifts the body).
    const double back = (g.T_base_grasp.translation() - asked.T_base_grasp.translation()).norm();
    const auto reach = [&](const Vec3& sum, int n) {
      return (centre + g.T_base_grasp.linear() * (sum / n - Vec3(0, 0, back)) - p_star).norm();
    };
    cand.contact_reach = std::max(reach(left_sum, left), reach(right_sum, right));
    cand.proximity = std::exp(-std::pow(cand.contact_reach / o.target_radius, 2));
    // The kind's weight (extent grasps below pairs) applies to the grasp's own
    // quality, not to where it holds the target.
    g.score = weight * (0.25 * std::min(1.0, cand.support / 40.0) + 0.125 * cand.clearance + 0.125 * cand.approach) +
              0.5 * cand.proximity;
    cand.grasp = g;
    return {Verdict::Kept, adjusted, {}, cand};
  };
  // The poses to check, in the order they are made; each names its neighbourhood.
  struct Pending {
    Grasp g;
    double span;
    std::size_t near;  ///< in `nears`
    int view;
    double weight;
  };
  std::vector<std::vector<int>> nears;
  std::vector<Pending> pending;
  std::vector<int> idx;
  std::vector<float> dist;
  for (int v = 0; v < o.virtual_views; ++v) {
    std::vector<std::size_t> seeds;
    for (std::size_t i = 0; i < pooled->size(); ++i)
      if (is_target[i] && view_of[i] == v) seeds.push_back(i);
    for (std::size_t s = seeds.size(); s > 1; --s) std::swap(seeds[s - 1], seeds[rng.next() % s]);  // Fisher-Yates
    if (int(seeds.size()) > o.seeds) seeds.resize(static_cast<std::size_t>(o.seeds));
    for (std::size_t si : seeds) {
      ++out.seeds;
      const Vec3 p1 = P(si), n1 = N(si);
      const Vec3 u = any_perpendicular(n1), w = n1.cross(u);
      bool one_sided = false;
      for (int a = 0; a < o.axes; ++a) {
        Vec3 axis = -n1;
        if (a > 0) {
          const double phi = 2 * std::numbers::pi * (a - 1) / std::max(1, o.axes - 1);
          axis = (-n1 * std::cos(0.5 * cone) + std::sin(0.5 * cone) * (std::cos(phi) * u + std::sin(phi) * w)).normalized();
        }
        // March: inside (negative or unobserved interior) until observed positive
        // space. Out of observed negative space the crossing is interpolated; out of
        // unobserved interior (a silhouette seen edge-on) the observed free space
        // bounds the far side, and an observed surface point must confirm it below.
        // A far side with no observed free space beyond it is never guessed.
        std::optional<double> prev;
        std::optional<Vec3> p2;
        bool from_unknown = false;
        for (double t = step; t <= max_span; t += step) {
          const auto sd = geo.sdf(p1 + t * axis);
          if (sd && *sd > 0 && t > 2 * step) {
            if (prev && *prev <= 0) {
              p2 = p1 + (t - step * (*sd / (*sd - *prev))) * axis;
            } else {
              p2 = p1 + t * axis;
              from_unknown = true;
            }
            break;
          }
          prev = sd;
        }
        if (!p2) {
          one_sided = true;  // the far side was never seen
          continue;
        }
        // The far contact's normal from the cloud (PCL neighbourhood), else none.
        const pcl::PointNormal q = [&] {
          pcl::PointNormal r;
          r.x = float(p2->x()), r.y = float(p2->y()), r.z = float(p2->z());
          return r;
        }();
        if (tree.nearestKSearch(q, 1, idx, dist) != 1 || dist[0] > 0.005 * 0.005) continue;
        const Vec3 n2 = N(static_cast<std::size_t>(idx[0]));
        if (from_unknown) *p2 = P(static_cast<std::size_t>(idx[0]));  // the observed far contact
        if (std::acos(std::clamp(n1.dot(-axis), -1.0, 1.0)) > cone) continue;
        if (std::acos(std::clamp(n2.dot(axis), -1.0, 1.0)) > cone) continue;
        ++out.pairs;
        const double span = (*p2 - p1).norm();
        const double width = std::min(gr.max_opening, span + 2 * o.finger_clearance);
        if (span > max_span) continue;
        const Vec3 c = 0.5 * (p1 + *p2), y = axis;
        const Vec3 e1 = any_perpendicular(y), e2 = y.cross(e1);
        // One neighbourhood per pair holds every pose's closing region.
        const Vec3 ext(gr.finger_size.x(), width, gr.finger_size.z());
        pcl::PointNormal qc;
        qc.x = float(c.x()), qc.y = float(c.y()), qc.z = float(c.z());
        std::vector<int> near;
        std::vector<float> near_d2;
        tree.radiusSearch(qc, 0.5 * ext.norm() + std::abs(gr.finger_centre_z) + 0.012, near, near_d2);
        nears.push_back(std::move(near));
        for (int r = 0; r < o.approaches; ++r) {
          const double th = 2 * std::numbers::pi * r / o.approaches;
          const Vec3 z = std::cos(th) * e1 + std::sin(th) * e2;
          if (z.z() > o.max_approach_up) continue;
          for (const double depth : {0.0, 0.012}) {
            Grasp g;
            g.width = width;
            g.T_base_grasp.linear().col(0) = y.cross(z);
            g.T_base_grasp.linear().col(1) = y;
            g.T_base_grasp.linear().col(2) = z;
            g.T_base_grasp.translation() = c + depth * z;
            pending.push_back({g, span, nears.size() - 1, v, 1.0});
          }
        }
      }
      if (one_sided) ++out.one_sided;
    }
  }
  // 5. Extent grasps: straight down over p*, opened to the target's observed
  //    extent across each closing direction at the fingers' height (its
  //    silhouettes seen on both sides). The same checks; ranked below pairs
  //    with observed antipodal normals.
  {
    std::vector<int> near;
    std::vector<float> d2;
    pcl::PointNormal qc;
    qc.x = float(p_star.x()), qc.y = float(p_star.y()), qc.z = float(p_star.z());
    tree.radiusSearch(qc, 0.5 * Vec3(gr.finger_size.x(), gr.max_opening, gr.finger_size.z()).norm() + 0.04, near, d2);
    nears.push_back(near);
    const double tip = gr.finger_centre_z + 0.5 * gr.finger_size.z();  // fingertips beyond the grasp origin
    // Closing directions: `approaches` evenly over a half turn, and the two most
    // common horizontal normal directions of the target's observed side faces
    // (a box's faces, whatever its yaw).
    std::vector<double> yaws;
    for (int r = 0; r < o.approaches; ++r) yaws.push_back(std::numbers::pi * r / o.approaches);
    {
      constexpr int kBins = 36;  // 5 degrees over a half turn
      std::array<int, kBins> hist{};
      for (int j : near) {
        const auto ju = static_cast<std::size_t>(j);
        const Vec3 n = N(ju);
        if (!is_target[ju] || std::abs(n.z()) > 0.5) continue;
        double a = std::atan2(n.y(), n.x());
        if (a < 0) a += std::numbers::pi;
        ++hist[std::size_t(std::min(kBins - 1, int(a / std::numbers::pi * kBins)))];
      }
      for (int peak = 0; peak < 2; ++peak) {
        const auto it = std::max_element(hist.begin(), hist.end());
        if (*it < 2 * o.min_support) break;
        const int b = int(it - hist.begin());
        yaws.push_back((b + 0.5) * std::numbers::pi / kBins);
        for (int k = -3; k <= 3; ++k) hist[std::size_t((b + k + kBins) % kBins)] = 0;  // the next peak is another face
      }
    }
    for (const double yaw : yaws) {
      const Vec3 y(std::cos(yaw), std::sin(yaw), 0), z(0, 0, -1), x = y.cross(z);
      for (const double depth : {0.02, 0.035}) {
        const double zc = std::max(p_star.z() - depth, out.support_height + tip + 0.006);
        // The target object's points in the fingers' strip at their height.
        std::vector<std::size_t> strip;
        for (int j : near) {
          const auto ju = static_cast<std::size_t>(j);
          if (label[ju] != TargetObject) continue;
          const Vec3 d = P(ju) - p_star;
          if (std::abs(d.dot(x)) <= 0.5 * gr.finger_size.x() && P(ju).z() >= zc - tip && P(ju).z() <= p_star.z() + 0.005)
            strip.push_back(ju);
        }
        double lo = 1e9, hi = -1e9;
        for (const std::size_t ju : strip) {
          const double t = (P(ju) - p_star).dot(y);
          lo = std::min(lo, t), hi = std::max(hi, t);
        }
        if (hi < lo || hi - lo > max_span) continue;
        // The faces the fingers meet must face them (inside the friction cone), as for
        // a pair: a box closed across its diagonal meets two edges and squirts out.
        // A side whose face was never observed (only the top's rim) is taken as
        // the rim shows it. A part thinner than `kThinPart` across (a handle's
        // bar, a stem) is exempt: its faces curve within the finger's pad (a
        // round bar's far side shows only slopes past its silhouette, its
        // normals outside the cone), and the fingers' clearance below proves
        // the space beside it free, unknown space blocking them.
        int lo_in = 0, lo_all = 0, hi_in = 0, hi_all = 0;
        const double cos_cone = std::cos(cone);
        for (const std::size_t ju : strip) {
          const Vec3 d = P(ju) - p_star;
          Vec3 n = N(ju);
          if (std::abs(n.z()) > 0.5) continue;  // a top or bottom face: the fingers slide along it
          n.z() = 0;                            // the vertical fingers meet the face's horizontal part
          n.normalize();
          if (d.dot(y) < lo + 0.005) ++lo_all, lo_in += -n.dot(y) >= cos_cone;
          if (d.dot(y) > hi - 0.005) ++hi_all, hi_in += n.dot(y) >= cos_cone;
        }
        if (hi - lo >= kThinPart && ((lo_all > 0 && lo_in < 0.6 * lo_all) || (hi_all > 0 && hi_in < 0.6 * hi_all))) {
          ++out.rejected_faces;
          continue;
        }
        Grasp g;
        g.width = std::min(gr.max_opening, hi - lo + 2 * o.finger_clearance);
        g.T_base_grasp.linear().col(0) = x;
        g.T_base_grasp.linear().col(1) = y;
        g.T_base_grasp.linear().col(2) = z;
        Vec3 c = p_star + 0.5 * (lo + hi) * y;
        c.z() = zc;
        g.T_base_grasp.translation() = c;
        pending.push_back({g, hi - lo, nears.size() - 1, 0, 0.8});
      }
    }
  }
  std::vector<Verdict> verdicts(pending.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pending.size()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const Pending& q = pending[i];
      verdicts[i] = consider(q.g, q.span, nears[q.near], q.view, q.weight);
    }
  });
  std::vector<Candidate> pool;
  for (Verdict& v : verdicts) switch (v.kind) {
      case Verdict::Neighbour: ++out.rejected_neighbour; break;
      case Verdict::Support: ++out.rejected_support; break;
      case Verdict::Collision:
        ++out.rejected_collision;
        ++out.blocked_by[v.blocked_by];
        break;
      case Verdict::Kept:
        out.adjusted += v.adjusted;
        pool.push_back(std::move(v.cand));
        break;
    }
  out.pooled_candidates = int(pool.size());

  // 5. Non-maximum suppression on pose (a half turn about the approach is the same grasp).
  std::stable_sort(pool.begin(), pool.end(), [](const Candidate& a, const Candidate& b) { return a.grasp.score > b.grasp.score; });
  const Mat3 flip = Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitZ()).toRotationMatrix();
  for (const Candidate& c : pool) {
    bool duplicate = false;
    for (const Candidate& k2 : out.ranked) {
      const Mat3& A = c.grasp.T_base_grasp.linear();
      const Mat3& B = k2.grasp.T_base_grasp.linear();
      const double ang = std::min(angle_between(A, B), angle_between(A, B * flip));
      if ((c.grasp.T_base_grasp.translation() - k2.grasp.T_base_grasp.translation()).norm() < o.nms_distance &&
          ang < o.nms_angle_deg * kDeg) {
        duplicate = true;
        break;
      }
    }
    if (!duplicate) out.ranked.push_back(c);
  }
  return out;
}

}  // namespace bcse::grasp
