#include "scene_checks.hpp"

#include "placement.hpp"

#include <algorithm>
#include <optional>
#include <sstream>

namespace bcse::world::detail {

namespace {

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(3);
  os << v;
  return os.str();
}

std::string cm(double metres) { return fmt(100.0 * metres) + " cm"; }

// World-frame bounds of one collision solid of a body at pose T.
Eigen::AlignedBox3d solid_bounds(const Solid& s, const Pose& T) {
  Eigen::AlignedBox3d local;
  switch (s.kind) {
    case Solid::Kind::Box: local = {-0.5 * s.size, 0.5 * s.size}; break;
    case Solid::Kind::Cylinder:
      local = {Vec3(-s.radius, -s.radius, -0.5 * s.length), Vec3(s.radius, s.radius, 0.5 * s.length)};
      break;
    case Solid::Kind::Sphere: local = {Vec3::Constant(-s.radius), Vec3::Constant(s.radius)}; break;
    case Solid::Kind::Capsule:
      local = {Vec3(-s.radius, -s.radius, -0.5 * s.length - s.radius), Vec3(s.radius, s.radius, 0.5 * s.length + s.radius)};
      break;
    case Solid::Kind::Mesh:
      for (const auto& v : s.mesh->vertices) local.extend(v.cast<double>());
      break;
  }
  Eigen::AlignedBox3d out;
  const Pose P = T * s.local;
  for (int i = 0; i < 8; ++i) out.extend(P * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  return out;
}

std::vector<Eigen::AlignedBox3d> body_solids(const Body& b, const Pose& T) {
  std::vector<Eigen::AlignedBox3d> out;
  for (const auto& part : b.parts)
    for (const auto& p : part.primitives)
      for (const Solid& s : solids(p)) out.push_back(solid_bounds(s, T));
  return out;
}

// Inside width and depth of a container's opening (cup, mug, basket), from its first primitives.
struct Opening {
  double width = 0, depth = 0;
};
std::optional<Opening> opening(const Body& b) {
  if (!b.container || b.parts.empty() || b.parts[0].primitives.empty()) return std::nullopt;
  const auto& prims = b.parts[0].primitives;
  if (prims[0].kind == PrimitiveKind::Tube)
    return Opening{2 * (prims[0].radius - prims[0].thickness), prims[0].height - prims[0].thickness};
  if (b.type == "basket" && prims.size() >= 2) {
    const Vec3 e = prims[0].extents;  // the floor: full footprint, wall thickness high
    const double t = prims[1].extents.x();
    return Opening{std::min(e.x(), e.y()) - 2 * t, prims[1].extents.z() - t};
  }
  return std::nullopt;
}

// The loader's rule for a body written without z (World: in file order, each dropped onto the
// lowest surface under its footprint point that leaves room for its height), on the bounds of
// the other bodies' solids where they stand at that moment.
double free_support(const std::vector<std::vector<Eigen::AlignedBox3d>>& at, std::size_t self, const Eigen::Vector2d& p,
                    double clearance_h) {
  std::vector<double> up{0.0}, down;  // the table top is always a candidate
  for (std::size_t j = 0; j < at.size(); ++j) {
    if (j == self) continue;
    for (const auto& s : at[j])
      if (p.x() >= s.min().x() && p.x() <= s.max().x() && p.y() >= s.min().y() && p.y() <= s.max().y()) {
        up.push_back(s.max().z());
        down.push_back(s.min().z());
      }
  }
  return lowest_free_surface(std::move(up), down, clearance_h);
}

// Where the loader puts body i (written without z): its pose at x, y with the resting height.
Pose resting_pose(const Body& b, std::size_t i, const std::vector<std::vector<Eigen::AlignedBox3d>>& at) {
  Pose T = b.pose;
  T.translation().z() = 0;
  Eigen::AlignedBox3d box;
  const Eigen::AlignedBox3d local = b.local_bounds();
  for (int k = 0; k < 8; ++k) box.extend(T * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
  const Eigen::Vector2d c = box.center().head<2>();
  const Eigen::Vector2d h = 0.45 * (box.max() - box.min()).head<2>();  // just inside the corners
  const double height = box.max().z() - box.min().z();
  double z = free_support(at, i, c, height + 0.005);
  for (int sx : {-1, 1})
    for (int sy : {-1, 1}) z = std::max(z, free_support(at, i, c + Eigen::Vector2d(sx * h.x(), sy * h.y()), height + 0.005));
  T.translation().z() = z - box.min().z() + (b.kind == BodyKind::Object ? 0.002 : 0.0);
  return T;
}

}  // namespace

std::vector<ScenePlacementProblem> placement_problems(const Scene& scene) {
  std::vector<ScenePlacementProblem> out;
  const int ti = scene.find("table");
  if (ti < 0) return out;
  const Body& table = scene.bodies[ti];
  const Eigen::AlignedBox3d top = table.local_bounds().transformed(table.pose);
  std::vector<std::vector<Eigen::AlignedBox3d>> solids_of(scene.bodies.size());
  for (std::size_t i = 0; i < scene.bodies.size(); ++i)
    if (scene.bodies[i].kind != BodyKind::Table) solids_of[i] = body_solids(scene.bodies[i], scene.bodies[i].pose);
  // Bodies without z where the loader rests them, so that they are checked like the others.
  for (std::size_t i = 0; i < scene.bodies.size(); ++i)
    if (scene.bodies[i].kind != BodyKind::Table && scene.bodies[i].rest_on_support && !scene.bodies[i].parts.empty())
      solids_of[i] = body_solids(scene.bodies[i], resting_pose(scene.bodies[i], i, solids_of));
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const Body& b = scene.bodies[i];
    if (b.kind == BodyKind::Table || b.parts.empty()) continue;
    const std::string ctx = std::string(b.kind == BodyKind::Object ? "object" : "occluder") + " '" + b.name + "'";
    Eigen::AlignedBox3d all;
    for (const auto& s : solids_of[i]) all.extend(s);
    const Eigen::Vector2d c = all.center().head<2>();
    if (c.x() < top.min().x() || c.x() > top.max().x() || c.y() < top.min().y() || c.y() > top.max().y()) {
      out.push_back({b.where, ctx + " at (" + fmt(c.x()) + ", " + fmt(c.y()) + ") is off the table",
                     "expected its centre on the table top, x " + fmt(top.min().x()) + ".." + fmt(top.max().x()) +
                         ", y " + fmt(top.min().y()) + ".." + fmt(top.max().y())});
      solids_of[i].clear();  // one problem per body
      continue;
    }
    if (!b.rest_on_support && all.min().z() < -kMaxInterpenetration) {
      out.push_back({b.where, ctx + " reaches " + cm(-all.min().z()) + " under the table top",
                     "expected a z that puts its lowest point at or above 0 (or no z: it then rests on what is below)"});
      solids_of[i].clear();
    }
  }
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const Body& a = scene.bodies[i];
    if (solids_of[i].empty()) continue;
    for (std::size_t j = i + 1; j < scene.bodies.size(); ++j) {
      const Body& b = scene.bodies[j];
      if (solids_of[j].empty()) continue;
      double depth = 0;
      for (const auto& sa : solids_of[i])
        for (const auto& sb : solids_of[j]) {
          // The shortest move that separates the two boxes (a ball through a thin wall: the way out).
          double sep = 1e9;
          for (int k = 0; k < 3; ++k)
            sep = std::min({sep, sa.max()[k] - sb.min()[k], sb.max()[k] - sa.min()[k]});
          depth = std::max(depth, sep);
        }
      if (depth > kMaxInterpenetration) {
        const Body& later = a.where.line > b.where.line ? a : b;
        const Body& other = &later == &a ? b : a;
        const bool rests = later.rest_on_support || other.rest_on_support;
        out.push_back({later.where, "'" + later.name + "' is inside '" + other.name + "' by " + cm(depth) + (rests ? " at rest" : ""),
                       std::string("expected bodies apart or touching (containment in a basket, cup or shelf is fine)") +
                           (rests ? "; without z, a body rests on the lowest free surface under its centre and corners" : "")});
      }
    }
  }
  return out;
}

std::vector<ScenePlacementProblem> event_fit_problems(const Scene& scene) {
  std::vector<ScenePlacementProblem> out;
  for (const auto& ev : scene.events) {
    const int o = scene.find(ev.object), t = scene.find(ev.other);
    if (o < 0 || t < 0) continue;  // reported where the event was read
    const Body& obj = scene.bodies[o];
    const Body& other = scene.bodies[t];
    if (ev.action == "put_into") {
      const auto in = opening(other);
      const Vec3 e = obj.local_bounds().sizes();
      const double narrow = std::min(e.x(), e.y());
      if (in && narrow > in->width)
        out.push_back({ev.where, "'" + obj.name + "' (" + cm(narrow) + " across at its narrowest) cannot go into '" +
                                     other.name + "' (opening " + cm(in->width) + ")",
                       "expected an object narrower than the container's opening"});
    } else if (ev.action == "cover") {
      const auto in = opening(obj);
      const Vec3 e = other.local_bounds().sizes();
      const double narrow = std::min(e.x(), e.y());
      if (in && (narrow > in->width || e.z() > in->depth))
        out.push_back({ev.where, "'" + obj.name + "' (inside " + cm(in->width) + " wide, " + cm(in->depth) +
                                     " deep) cannot cover '" + other.name + "' (" + cm(narrow) + " across, " +
                                     cm(e.z()) + " high)",
                       "expected a cup or mug larger inside than the covered object"});
    }
  }
  return out;
}

}  // namespace bcse::world::detail
