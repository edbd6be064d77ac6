#include "scene_conversion.hpp"

#include <bcse/world/geometry.hpp>

#include <cmath>
#include <limits>
#include <numbers>

namespace bcse::robot_sim {

using robot::CollisionObject;
using robot::CollisionShape;

namespace {

constexpr int kTubeSlabs = 16;

Pose shifted(const Pose& base, const Vec3& offset) {
  Pose p = base;
  p.translation() += base.linear() * offset;
  return p;
}

}  // namespace

std::vector<CollisionObject> to_shapes(const world::Primitive& p, const std::string& name, bool movable) {
  using K = world::PrimitiveKind;
  std::vector<CollisionObject> out;
  switch (p.kind) {
    case K::Box: out.push_back({name, p.local, CollisionShape::box(p.extents)}); break;
    case K::Cylinder: out.push_back({name, p.local, CollisionShape::cylinder(p.radius, p.height)}); break;
    case K::Sphere: out.push_back({name, p.local, CollisionShape::sphere(p.radius)}); break;
    case K::Capsule:
      out.push_back({name, p.local, CollisionShape::capsule(p.radius, std::max(1e-4, p.height - 2 * p.radius))});
      break;
    case K::Tube: {
      const double h = p.height, t = std::max(1e-3, p.thickness), r_mid = p.radius - 0.5 * t;
      out.push_back({name, shifted(p.local, Vec3(0, 0, -0.5 * h + 0.5 * t)), CollisionShape::cylinder(p.radius, t)});
      // Slabs a little wider than the chord so that the ring has no gaps.
      const double chord = 2.0 * p.radius * std::tan(std::numbers::pi / kTubeSlabs) * 1.05;
      for (int k = 0; k < kTubeSlabs; ++k) {
        const double a = 2.0 * std::numbers::pi * k / kTubeSlabs;
        Pose slab = p.local;
        slab.linear() = p.local.linear() * Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix();
        slab.translation() += slab.linear() * Vec3(r_mid, 0, 0);
        out.push_back({name, slab, CollisionShape::box({t, chord, h})});
      }
      break;
    }
    case K::Mesh: {
      if (!p.mesh || p.mesh->vertices.size() < 4) break;
      std::vector<Vec3> v;
      v.reserve(p.mesh->vertices.size());
      for (const auto& x : p.mesh->vertices) v.push_back(x.cast<double>());
      if (movable) {
        out.push_back({name, p.local, CollisionShape::convex_mesh(std::move(v))});
      } else {
        out.push_back({name, p.local, CollisionShape::triangle_mesh(std::move(v), p.mesh->triangles)});
      }
      break;
    }
  }
  return out;
}

namespace {
std::vector<CollisionObject> body_shapes(const world::Body& b, bool movable) {
  std::vector<CollisionObject> out;
  for (const auto& part : b.parts) {
    for (const auto& prim : part.primitives) {
      auto s = to_shapes(prim, b.name + (part.name.empty() ? "" : "." + part.name), movable);
      out.insert(out.end(), s.begin(), s.end());
    }
  }
  return out;
}
}  // namespace

robot::CollisionScene collision_scene(const world::Scene& scene, const std::vector<Pose>& poses,
                                      const std::vector<bool>& skip) {
  robot::CollisionScene out;
  for (size_t i = 0; i < scene.bodies.size(); ++i) {
    if (i < skip.size() && skip[i]) continue;
    const world::Body& b = scene.bodies[i];
    // Every primitive is its own object carrying the body's name, so reasons name the body.
    for (auto& s : body_shapes(b, false)) {
      s.pose = poses.at(i) * s.pose;
      s.name = b.name;
      out.push_back(std::move(s));
    }
  }
  return out;
}

std::vector<robot::PhysicsBody> physics_bodies(const world::Scene& scene, const std::vector<Pose>& poses,
                                               const std::vector<bool>& skip) {
  std::vector<robot::PhysicsBody> out;
  for (size_t i = 0; i < scene.bodies.size(); ++i) {
    if (i < skip.size() && skip[i]) continue;
    const world::Body& b = scene.bodies[i];
    const bool dynamic = b.kind == world::BodyKind::Object;
    robot::PhysicsBody pb;
    pb.name = b.name;
    pb.pose = poses.at(i);
    pb.parts = body_shapes(b, dynamic);
    if (pb.parts.empty()) continue;
    pb.mass = dynamic ? b.mass : 0.0;
    pb.friction = b.friction;
    pb.rolling_friction = dynamic ? 0.0005 : 0.0;  // keeps round objects from rolling forever
    out.push_back(std::move(pb));
  }
  return out;
}

std::string nearest_part(const world::Body& body, const Vec3& p_body) {
  if (body.parts.size() <= 1) return "";
  double best = std::numeric_limits<double>::infinity();
  std::string name;
  for (const auto& part : body.parts) {
    for (const auto& prim : part.primitives) {
      const double d = world::bounds(prim).exteriorDistance(p_body);
      if (d < best) {
        best = d;
        name = part.name;
      }
    }
  }
  return name;
}

}  // namespace bcse::robot_sim
