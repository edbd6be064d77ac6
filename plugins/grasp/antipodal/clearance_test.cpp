// The gripper's clearance checks give the answers of their plain point-by-point
// form on a real episode's maps: the same verdict, the same first blocking
// point's reason and the same clearance (the sampler's candidates, counts and
// abstention reasons depend on all three).
#include "search_map_clearance.hpp"
#include "test_episode.hpp"

#include <bcse/robot/observation_pose.hpp>

#include <gtest/gtest.h>

#include <random>

using namespace bcse;

namespace {

using namespace bcse::grasp::testing_support;

// The geometry's cell state as the sampler first asked it: the fine map's
// nearest voxel where observed, else the search map.
Cell reference_state(const grasp::LocalGeometry& geo, const Vec3& p) {
  if (geo.fine)
    if (const auto s = geo.fine->sdf(p)) return *s < geo.fine->lattice().voxel ? Cell::Occupied : Cell::Free;
  return geo.map.state(p);
}

bool reference_blocks(const grasp::LocalGeometry& geo, const Vec3& p) {
  const Cell c = reference_state(geo, p);
  if (c == Cell::Unknown && !geo.resting.empty()) {
    const auto i = geo.rest_lattice.locate(p);
    if (i && !geo.resting[std::size_t(*i)]) return false;
  }
  return geo.policy.blocks(c, p, BodyKind::Gripper);
}

// Every sample point in turn, each blocking test followed by its signed distance.
bool reference_clear(const grasp::LocalGeometry& geo, const grasp::GripperGeometry& gr, const Grasp& g,
                     double* clearance, std::string* why) {
  const Pose& T = g.T_base_grasp;
  double min_sdf = 0.01;
  const auto box_clear = [&](const Pose& T_box, const Vec3& size, double spacing, bool measure) {
    const Eigen::Vector3i n = (size / spacing).array().ceil().cast<int>().max(1).matrix();
    for (int i = 0; i <= n.x(); ++i)
      for (int j = 0; j <= n.y(); ++j)
        for (int k = 0; k <= n.z(); ++k) {
          const Vec3 l(size.x() * (double(i) / n.x() - 0.5), size.y() * (double(j) / n.y() - 0.5),
                       size.z() * (double(k) / n.z() - 0.5));
          const Vec3 p = T_box * l;
          if (reference_blocks(geo, p)) {
            const bool fine = geo.fine && geo.fine->sdf(p).has_value();
            *why = (reference_state(geo, p) == Cell::Occupied ? "occupied" : "unknown") +
                   std::string(fine ? " (fine)" : " (map)") + (measure ? " finger" : " palm");
            return false;
          }
          if (measure)
            if (auto s = geo.sdf(p)) min_sdf = std::min(min_sdf, std::max(0.0, *s));
        }
    return true;
  };
  for (const double side : {-1.0, 1.0}) {
    Pose F = T;
    F.translation() = T * Vec3(0, side * (0.5 * g.width + 0.5 * gr.finger_size.y()), gr.finger_centre_z);
    if (!box_clear(F, gr.finger_size, 0.004, true)) return false;
  }
  if (!box_clear(T * gr.T_grasp_palm, gr.palm_size, 0.008, false)) return false;
  *clearance = min_sdf / 0.01;
  return true;
}

// Poses around p*: any orientation, up to 5 cm off, any opening of the stroke.
std::vector<Grasp> random_grasps(const Vec3& centre, double max_opening, int n) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> off(-0.05, 0.05), width(0.01, max_opening);
  std::vector<Grasp> out;
  for (int k = 0; k < n; ++k) {
    Grasp g;
    const Eigen::Quaterniond q = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
    g.T_base_grasp.linear() = q.toRotationMatrix();
    g.T_base_grasp.translation() = centre + Vec3(off(rng), off(rng), off(rng));
    g.width = width(rng);
    out.push_back(g);
  }
  return out;
}

struct Maps {
  Episode e{"clutter.yaml", 1};
  VoxelGrid grid;
  grasp::LocalGeometry geo{*e.map, nullptr, CollisionPolicy{e.map->bounds(), false}};
  grasp::SearchMapClearance search;
  Maps() {
    WithRobot ctx(e.grasp_h.context(), &e.driver);
    e.grasps.generate({*e.map, e.p_star, nullptr, &e.frame, false}, ctx);  // fuses the view into the fine map
    geo.fine = e.grasps.fine_map();
    grid = e.map->grid();
    geo.rest_lattice = grid.lattice;
    geo.resting = resting_unknown(grid, 0.03);
    search = grasp::SearchMapClearance::of(grid, geo.policy, geo.resting, 0.005, 0.08);
  }
};

}  // namespace

TEST(AntipodalClearance, GripperClearAnswersAsEveryPointInTurn) {
  Maps m;
  ASSERT_NE(m.geo.fine, nullptr);
  const grasp::GripperGeometry& gr = m.e.grasps.gripper();
  std::map<std::string, int> reasons;
  int clear = 0;
  for (const Grasp& g : random_grasps(m.e.p_star, gr.max_opening, 3000)) {
    double c = -1, c_ref = -1;
    std::string why, why_ref;
    const bool ok = grasp::gripper_clear(m.geo, gr, g, &c, &why);
    ASSERT_EQ(ok, reference_clear(m.geo, gr, g, &c_ref, &why_ref));
    ASSERT_EQ(why, why_ref);
    ASSERT_EQ(c, c_ref);  // bit for bit
    for (const auto& p : {Vec3(g.T_base_grasp.translation()), Vec3(g.T_base_grasp * Vec3(0.01, -0.02, 0.03))}) {
      ASSERT_EQ(m.geo.blocks(p), reference_blocks(m.geo, p));
      ASSERT_EQ(m.geo.state(p), reference_state(m.geo, p));
    }
    clear += ok;
    if (!ok) ++reasons[why];
  }
  // Both verdicts, and blocking points in both maps, were exercised.
  EXPECT_GT(clear, 30);
  EXPECT_GT(3000 - clear, 300);
  int fine = 0, map = 0;
  for (const auto& [why, n] : reasons) (why.find("(fine)") != std::string::npos ? fine : map) += n;
  EXPECT_GT(fine, 30);
  EXPECT_GT(map, 30);
}

TEST(AntipodalClearance, TheFastCheckAnswersAsEveryPointInTurnWhateverItsProbe) {
  // The sampler asks it for every variant after a pose's first: a wrong "clear"
  // would put fingers into the map, a wrong "blocked" would lose grasps.
  Maps m;
  const grasp::GripperGeometry& gr = m.e.grasps.gripper();
  grasp::BlockingProbe carried;  // as the sampler carries it from variant to variant
  int clear = 0, from_probe = 0;
  const auto grasps = random_grasps(m.e.p_star, gr.max_opening, 3000);
  for (std::size_t n = 0; n < grasps.size(); ++n) {
    const Grasp& g = grasps[n];
    double c = -1;
    std::string why;
    const bool ok = reference_clear(m.geo, gr, g, &c, &why);
    const grasp::BlockingProbe before = carried;
    ASSERT_EQ(grasp::gripper_clear_fast(m.geo, gr, g, carried), ok) << "grasp " << n;
    grasp::BlockingProbe none;
    ASSERT_EQ(grasp::gripper_clear_fast(m.geo, gr, g, none), ok) << "grasp " << n;
    if (ok) {
      EXPECT_EQ(carried.box, before.box);  // a clear pose leaves the probe as it was
    } else {
      ASSERT_GE(carried.box, 0);
      from_probe += before.box == carried.box && before.i == carried.i && before.j == carried.j && before.k == carried.k;
    }
    clear += ok;
  }
  EXPECT_GT(clear, 30);
  EXPECT_GT(3000 - clear, 300);
  EXPECT_GT(from_probe, 0);  // the carried probe answered some poses by itself
}

TEST(AntipodalClearance, SearchMapRowsIndexLeaveTheAnswersAsEveryCell) {
  Maps m;
  grasp::SearchMapClearance plain = m.search;
  plain.next_blocking.clear();  // box_blocked visits every cell
  ASSERT_EQ(m.search.next_blocking.size(), m.search.blocking.size());
  const grasp::GripperGeometry& gr = m.e.grasps.gripper();
  // Poses from around p* to 15 cm above it, where the swept gripper may clear the map.
  int blocked = 0, boxes_blocked = 0, n = 0;
  for (const Grasp& g : random_grasps(m.e.p_star + Vec3(0, 0, 0.1), gr.max_opening, 2000)) {
    std::string why, why_plain;
    const bool ok = m.search.gripper_clear(gr, g, &why);
    ASSERT_EQ(ok, plain.gripper_clear(gr, g, &why_plain));
    ASSERT_EQ(why, why_plain);
    OrientedBox3 b;  // a box of its own, 2 to 10 cm a side
    b.rotation = g.T_base_grasp.linear();
    b.center = g.T_base_grasp.translation() - Vec3(0, 0, 0.05);
    b.extents = Vec3(0.01 + g.width, 0.02, 0.1 - g.width);
    const bool box = m.search.box_blocked(b, nullptr);
    ASSERT_EQ(box, plain.box_blocked(b, nullptr));
    blocked += !ok;
    boxes_blocked += box;
    ++n;
  }
  EXPECT_GT(blocked, 100);
  EXPECT_LT(blocked, n - 100);
  EXPECT_GT(boxes_blocked, 100);
  EXPECT_LT(boxes_blocked, n - 100);
}

namespace {

// The fine map's depth image as a march reading every sample (the plain form of FineMap::render_depth).
DepthImage reference_depth(const grasp::FineMap& f, const CameraIntrinsics& k, const Pose& T) {
  DepthImage out(k.width, k.height, 1, 0.f);
  const OrientedBox3 box = f.lattice().box();
  const Vec3 lo = box.center - 0.5 * box.extents, hi = box.center + 0.5 * box.extents;
  const Vec3 o = T.translation();
  const double step = 0.5 * f.lattice().voxel;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const Vec3 rc = k.unproject(u + 0.5, v + 0.5, 1.0);
      const Vec3 d = (T.linear() * rc).normalized();
      double t0 = 0, t1 = k.max_depth * rc.norm();
      for (int a = 0; a < 3; ++a) {
        const double inv = 1.0 / (std::abs(d[a]) < 1e-12 ? 1e-12 : d[a]);
        double ta = (lo[a] - o[a]) * inv, tb = (hi[a] - o[a]) * inv;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
      }
      std::optional<double> prev;
      double t_prev = t0;
      for (double t = t0; t <= t1; t += step) {
        const auto s = f.sdf(o + t * d);
        if (s && prev && *prev > 0 && *s <= 0) {
          out.at(u, v) = static_cast<float>((t_prev + step * (*prev / (*prev - *s))) / rc.norm());
          break;
        }
        prev = s;
        t_prev = t;
      }
    }
  return out;
}

}  // namespace

// The virtual views' depth images, the bricks with no surface passed over, are
// those of a march that reads every sample: bit for bit, from around the target.
TEST(AntipodalClearance, FineMapDepthPassesOverEmptyBricksExactly) {
  Maps m;
  ASSERT_NE(m.geo.fine, nullptr);
  CameraIntrinsics k;
  k.width = k.height = 64;
  k.fx = k.fy = 0.5 * 64 * 0.35 / 0.1;
  k.cx = k.cy = 32;
  k.min_depth = 0.01;
  k.max_depth = 0.35 + 0.2;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  int surface = 0;
  for (int view = 0; view < 24; ++view) {
    Vec3 dir(normal(rng), normal(rng), std::abs(normal(rng)) + 0.2);
    const Vec3 eye = m.e.p_star + (0.25 + 0.01 * view) * dir.normalized();
    const Pose T = robot::camera_look_at(eye, m.e.p_star);
    const DepthImage a = m.geo.fine->render_depth(k, T), b = reference_depth(*m.geo.fine, k, T);
    for (int y = 0; y < k.height; ++y)
      for (int x = 0; x < k.width; ++x) {
        ASSERT_EQ(a.at(x, y), b.at(x, y)) << "view " << view << " pixel " << x << ", " << y;
        surface += b.at(x, y) > 0;
      }
  }
  EXPECT_GT(surface, 24 * 64 * 64 / 10);  // the target and the table fill the views
}
