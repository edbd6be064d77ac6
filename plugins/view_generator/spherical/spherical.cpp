#include "spherical.hpp"

#include <bcse/roles/robot_driver.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

namespace bcse::views {

Pose look_at(const Vec3& eye, const Vec3& target) {
  const Vec3 z = (target - eye).normalized();
  Vec3 x = z.cross(Vec3::UnitZ());
  if (x.norm() < 1e-6) x = Vec3::UnitX();  // straight down or up: any right vector
  x.normalize();
  Pose T = Pose::Identity();
  T.linear() << x, z.cross(x), z;
  T.translation() = eye;
  return T;
}

Vec3 on_sphere(const Vec3& c, double r, double el, double az) {
  return c + r * Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
}

std::vector<Vec3> belief_regions(const Belief& b, double block, int count) {
  struct Acc {
    double m = 0;
    Vec3 s = Vec3::Zero();
  };
  using Key = std::array<int, 3>;
  std::map<Key, Acc> blocks;  // ordered: deterministic ties
  Acc all;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Vec3 p = b.point(i);
    const Key key{int(std::floor(p.x() / block)), int(std::floor(p.y() / block)), int(std::floor(p.z() / block))};
    Acc& a = blocks[key];
    a.m += b.weights[i];
    a.s += b.weights[i] * p;
    all.m += b.weights[i];
    all.s += b.weights[i] * p;
  }
  if (!(all.m > 0)) return {};
  const Vec3 centroid = all.s / all.m;
  // Blocks ranked by their mass, at their mass centroid. Near-equal masses (2% bins
  // of the heaviest) are common: a flat belief (no event prior, or a long update
  // history) weighs every full block the same, and block order then put the first
  // region in the corner nearest the origin, on the rim of the unresolved volume.
  // They go to the heavier 3x3x3 neighbourhood (the middle of large unresolved
  // volumes, not the rims of small ones), then to the block nearest the belief's
  // centroid. A peaked belief keeps its heaviest block first.
  struct Region {
    Vec3 c;
    double m, n;
    int bin = 0, nbin = 0;
    double d = 0;
  };
  std::vector<Region> ranked;
  double best = 0, best_n = 0;
  for (const auto& [k, a] : blocks) {
    if (!(a.m > 0)) continue;
    double n = 0;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
          if (const auto it = blocks.find(Key{k[0] + dx, k[1] + dy, k[2] + dz}); it != blocks.end()) n += it->second.m;
    const Vec3 c = a.s / a.m;
    ranked.push_back({c, a.m, n, 0, 0, (c - centroid).norm()});
    best = std::max(best, a.m);
    best_n = std::max(best_n, n);
  }
  for (Region& r : ranked) {
    r.bin = int(std::floor(50.0 * (1.0 - r.m / best)));
    r.nbin = int(std::floor(50.0 * (1.0 - r.n / best_n)));
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const Region& x, const Region& y) {
    if (x.bin != y.bin) return x.bin < y.bin;
    if (x.nbin != y.nbin) return x.nbin < y.nbin;
    return x.d < y.d;
  });
  std::vector<Vec3> out;
  for (const Region& r : ranked) {
    if (int(out.size()) >= count) break;
    if (std::all_of(out.begin(), out.end(), [&](const Vec3& o) { return (o - r.c).norm() >= block; })) out.push_back(r.c);
  }
  return out;
}

ViewList keep_feasible(const std::vector<Pose>& candidates, const Map& map, const Feasibility& f, Context& ctx,
                       const std::string& who) {
  RobotDriver* robot = ctx.robot();
  if (!robot) throw std::runtime_error(who + " needs a robot driver in the pipeline to check reachability");
  const CollisionPolicy policy{map.bounds(), false};
  // Unknown space no resting object can reach holds nothing (the driver's rule).
  VoxelLattice rest_lattice;
  std::vector<char> resting;
  if (f.rest_overhang >= 0) {
    const VoxelGrid grid = map.grid();
    rest_lattice = grid.lattice;
    resting = resting_unknown(grid, f.rest_overhang);
  }
  const auto camera_blocked = [&](const Vec3& p) {
    const Cell c = map.state(p);
    if (c == Cell::Unknown && !resting.empty())
      if (const auto i = rest_lattice.locate(p); i && !resting[static_cast<std::size_t>(*i)]) return false;
    return policy.blocks(c, p, BodyKind::Gripper);
  };
  ViewList out;
  int checks = 0, blocked = 0, far = 0, unreachable = 0;
  for (const Pose& T : candidates) {
    if (int(out.size()) >= f.max_views || checks >= f.max_checks) break;
    const Vec3 p = T.translation();
    if (p.norm() > f.max_reach || p.z() < f.min_height) {
      ++far;
      continue;
    }
    // The camera body is gripper-like: unknown space inside the workspace blocks it.
    if (camera_blocked(p)) {
      ++blocked;
      continue;
    }
    ++checks;
    auto q = robot->reach_camera(T, &map, ctx);
    if (!q) {
      ++unreachable;
      continue;
    }
    ViewCandidate v;
    v.T_base_camera = T;
    v.joints = std::move(*q);
    out.push_back(std::move(v));
  }
  std::ostringstream s;
  s << out.size() << " feasible views of " << candidates.size() << " candidates (" << far << " out of reach, "
    << blocked << " in blocked cells, " << unreachable << " without a collision-free IK solution, " << checks
    << " driver checks)";
  ctx.log(LogLevel::Info, s.str());
  return out;
}

namespace {
std::vector<ParamSpec> feasibility_params(int max_views, int max_checks) {
  return {param_double("max_reach", 0.85, 0.1, 5.0, "farthest camera position from the arm's base (m), checked first"),
          param_double("min_height", 0.05, -1.0, 5.0, "lowest camera height above the table (base z = 0) (m)"),
          param_int("max_checks", max_checks, 1, 10000, "driver reachability checks per call at most"),
          param_int("max_views", max_views, 1, 10000, "feasible views returned at most"),
          param_double("rest_overhang", 0.03, -1.0, 0.2,
                       "the camera is blocked by unknown map space only where a resting object could reach (within "
                       "this sideways of unknown space standing on a support, m; the driver's rule); negative: by all")};
}
Feasibility read_feasibility(const Params& p) {
  return {p.get_double("max_reach"), p.get_double("min_height"), int(p.get_int("max_checks")),
          int(p.get_int("max_views")), p.get_double("rest_overhang")};
}
}  // namespace

StageSpec BeliefGuided::spec() {
  auto p = feasibility_params(16, 48);
  p.push_back(param_double("region_size", 0.06, 0.005, 1.0, "block size (m) over which belief mass is pooled into regions"));
  p.push_back(param_int("regions", 3, 1, 64, "high-mass regions looked at"));
  p.push_back(param_list("radii", {0.4, 0.5}, "camera distances from a region's centre (m)"));
  p.push_back(param_list("elevations", {35, 50, 65, 80}, "camera elevations above the horizontal (deg)"));
  p.push_back(param_int("azimuths", 12, 1, 72, "azimuths per elevation"));
  return {.type = "view_generator.belief_guided",
          .description = "feasible views looking at the belief's high-mass regions from reachable distances",
          .params = p};
}

void BeliefGuided::configure(const Params& p, Context&) {
  f_ = read_feasibility(p);
  block_ = p.get_double("region_size");
  regions_ = int(p.get_int("regions"));
  radii_ = p.get_list("radii");
  elevations_ = p.get_list("elevations");
  azimuths_ = int(p.get_int("azimuths"));
  if (radii_.empty() || elevations_.empty()) throw std::invalid_argument("radii and elevations must not be empty");
}

std::vector<Pose> BeliefGuided::candidates(const Belief& b, const Map* map) const {
  const auto centres = belief_regions(b, block_, regions_);
  // Per region (heaviest first): every elevation, azimuth and radius, the azimuths
  // starting from the side facing the robot base (the arm reaches it best), then
  // (with a map) ordered by tier.
  struct Cand {
    Pose T;
    int order;          // generation order: elevation, azimuth, radius
    int tier;           // 0 first: see the function's comment
  };
  std::vector<std::vector<Cand>> per(centres.size());
  for (std::size_t r = 0; r < centres.size(); ++r) {
    const Vec3& c = centres[r];
    const double az0 = std::atan2(-c.y(), -c.x());
    int order = 0;
    for (double el : elevations_)
      for (int a = 0; a < azimuths_; ++a)
        for (double rad : radii_) {
          const double az = az0 + 2 * M_PI * ((a % 2 ? -1 : 1) * ((a + 1) / 2)) / azimuths_;
          const Vec3 eye = on_sphere(c, rad, el * M_PI / 180, az);
          Cand k{look_at(eye, c), order++, 0};
          if (map) {
            // Driver checks are costly (a failed IK takes ~0.1 s), so the likely
            // useful views go first. A wrist camera reaches views that look away
            // from the base (or steeply down) far more often than views looking
            // back at it; a view whose line of sight to the region ends on an
            // observed surface mostly sees the occluder. Tiers: outward and clear,
            // outward and blocked, inward and clear, inward and blocked.
            const Vec3 axis = c - eye;
            const Eigen::Vector2d h(axis.x(), axis.y()), radial(eye.x(), eye.y());
            const bool outward = h.norm() < 0.5 * axis.norm() ||  // steeper than 60 deg
                                 (radial.norm() > 1e-6 && h.normalized().dot(radial.normalized()) > 0.3);
            const bool blocked = map->cast(eye, axis, axis.norm() - 0.5 * block_).hit.has_value();
            k.tier = (outward ? 0 : 2) + (blocked ? 1 : 0);
          }
          per[r].push_back(std::move(k));
        }
    std::stable_sort(per[r].begin(), per[r].end(), [](const Cand& x, const Cand& y) { return x.tier < y.tier; });
  }
  // Round robin over regions, so a limited number of checks spreads over them.
  std::vector<Pose> out;
  for (std::size_t i = 0;; ++i) {
    bool any = false;
    for (auto& v : per)
      if (i < v.size()) out.push_back(v[i].T), any = true;
    if (!any) break;
  }
  return out;
}

ViewList BeliefGuided::generate(const ViewRequest& req, Context& ctx) {
  if (!req.belief) throw std::runtime_error("view_generator.belief_guided needs the belief (bind its 'belief' input)");
  return keep_feasible(candidates(*req.belief, &req.map), req.map, f_, ctx, "view_generator.belief_guided");
}

StageSpec TargetSphere::spec() {
  return {.type = "view_generator.target_sphere",
          .description = "Breyer et al.: 16 feasible views on a half sphere around the target box",
          .params = feasibility_params(16, 16)};
}

void TargetSphere::configure(const Params& p, Context&) { f_ = read_feasibility(p); }

std::vector<Pose> TargetSphere::candidates(const OrientedBox3& box) {
  // Height of the box along the base z axis.
  const double h = (box.rotation.row(2).cwiseAbs() * box.extents)(0);
  const double r = 0.5 * h + 0.3;
  std::vector<Pose> out;
  for (double theta : {15.0, 30.0})
    for (int a = 0; a < 8; ++a)
      out.push_back(look_at(on_sphere(box.center, r, M_PI / 2 - theta * M_PI / 180, a * 2 * M_PI / 8), box.center));
  return out;
}

ViewList TargetSphere::generate(const ViewRequest& req, Context& ctx) {
  if (!req.box) throw std::runtime_error("view_generator.target_sphere needs the target box (bind its 'box' input)");
  return keep_feasible(candidates(*req.box), req.map, f_, ctx, "view_generator.target_sphere");
}

}  // namespace bcse::views
