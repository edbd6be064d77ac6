#include "scene_conversion.hpp"

#include <bcse/world/geometry.hpp>

#include <limits>

namespace bcse::robot_sim {

using robot::CollisionObject;
using robot::CollisionShape;

std::vector<CollisionObject> to_shapes(const world::Primitive& p, const std::string& name, bool movable) {
  using K = world::Solid::Kind;
  std::vector<CollisionObject> out;
  for (const world::Solid& s : world::solids(p)) {
    switch (s.kind) {
      case K::Box: out.push_back({name, s.local, CollisionShape::box(s.size)}); break;
      case K::Cylinder: out.push_back({name, s.local, CollisionShape::cylinder(s.radius, s.length)}); break;
      case K::Sphere: out.push_back({name, s.local, CollisionShape::sphere(s.radius)}); break;
      case K::Capsule: out.push_back({name, s.local, CollisionShape::capsule(s.radius, s.length)}); break;
      case K::Mesh: {
        std::vector<Vec3> v;
        v.reserve(s.mesh->vertices.size());
        for (const auto& x : s.mesh->vertices) v.push_back(x.cast<double>());
        out.push_back({name, s.local,
                       movable ? CollisionShape::convex_mesh(std::move(v))
                               : CollisionShape::triangle_mesh(std::move(v), s.mesh->triangles)});
        break;
      }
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
