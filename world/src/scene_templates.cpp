// Expansion of body types (mug, flower, basket, shelf, ...) into parts and primitives.
#include "templates.hpp"

#include "mesh_simplify.hpp"

#include <cmath>
#include <numbers>

namespace bcse::world::detail {

namespace {

Primitive box(const Vec3& e, const Vec3& at) {
  Primitive p;
  p.kind = PrimitiveKind::Box;
  p.extents = e;
  p.local.translation() = at;
  return p;
}

// A capsule from a to b.
Primitive capsule_between(const Vec3& a, const Vec3& b, double r) {
  Primitive p;
  p.kind = PrimitiveKind::Capsule;
  p.radius = r;
  p.height = (b - a).norm() + 2 * r;
  p.local.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), (b - a).normalized()).toRotationMatrix();
  p.local.translation() = 0.5 * (a + b);
  return p;
}

Material tinted(const Material& m, double k) {
  Material out = m;
  for (int i = 0; i < 3; ++i) out.color[i] = static_cast<std::uint8_t>(std::min(255.0, m.color[i] * k));
  return out;
}

}  // namespace

const std::vector<std::string>& object_types() {
  static const std::vector<std::string> t{"box", "cylinder", "sphere", "capsule", "mesh", "composite", "cup", "mug",
                                          "flower"};
  return t;
}

const std::vector<std::string>& occluder_types() {
  static const std::vector<std::string> t{"wall", "box", "basket", "shelf"};
  return t;
}

std::vector<std::string> required_params(const std::string& type) {
  if (type == "box" || type == "wall") return {"size"};
  if (type == "basket") return {"size", "thickness"};
  if (type == "shelf") return {"size", "thickness"};
  if (type == "cylinder" || type == "capsule") return {"radius", "height"};
  if (type == "sphere") return {"radius"};
  if (type == "cup" || type == "mug") return {"radius", "height", "thickness"};
  if (type == "flower") return {"length", "radius"};
  if (type == "mesh") return {"file"};
  if (type == "composite") return {"parts"};
  return {};
}

Primitive make_primitive(const std::string& shape, const ShapeSpec& s) {
  Primitive p;
  p.radius = s.radius;
  p.height = s.height;
  p.thickness = s.thickness;
  p.extents = s.size;
  p.mesh = s.mesh;
  if (s.mesh && s.mesh->size() > kMaxCollisionTriangles)
    p.collision_mesh = std::make_shared<const TriangleMesh>(cluster_vertices(*s.mesh, kMaxCollisionTriangles).mesh);
  if (shape == "box") p.kind = PrimitiveKind::Box;
  else if (shape == "cylinder") p.kind = PrimitiveKind::Cylinder;
  else if (shape == "sphere") p.kind = PrimitiveKind::Sphere;
  else if (shape == "capsule") p.kind = PrimitiveKind::Capsule;
  else if (shape == "tube") p.kind = PrimitiveKind::Tube;
  else p.kind = PrimitiveKind::Mesh;
  return p;
}

std::vector<Part> build_parts(const std::string& type, const ShapeSpec& s, const Material& m, bool& container) {
  container = false;
  std::vector<Part> parts;
  auto single = [&](const std::string& shape) { parts.push_back({"body", m, {make_primitive(shape, s)}}); };
  if (type == "box" || type == "wall") {
    single("box");
  } else if (type == "cylinder" || type == "sphere" || type == "capsule" || type == "mesh") {
    single(type);
  } else if (type == "cup" || type == "mug") {
    container = true;
    single("tube");
    if (type == "mug") {
      // A C-shaped handle of capsules on the +x side, in the xz-plane.
      const double a = 0.3 * s.height, r = std::max(0.004, 0.35 * s.thickness + 0.003);
      Part handle{"handle", tinted(m, 0.85), {}};
      const int n = 5;
      for (int i = 0; i < n; ++i) {
        auto at = [&](int k) {
          const double t = -std::numbers::pi / 2 + std::numbers::pi * k / n;
          return Vec3(s.radius - 0.5 * s.thickness + a * std::cos(t), 0, a * std::sin(t));
        };
        handle.primitives.push_back(capsule_between(at(i), at(i + 1), r));
      }
      parts.push_back(handle);
    }
  } else if (type == "flower") {
    // Lies on the table: stem along x, blossom at +x, a leaf halfway.
    Material green = m;
    green.color = {60, 140, 50};
    green.color2 = {30, 90, 30};
    green.texture = TextureKind::Stripes;
    green.scale = 0.01;
    const double sr = std::max(0.004, 0.12 * s.radius);
    parts.push_back({"stem", green, {capsule_between(Vec3(-0.5 * s.length + sr, 0, 0), Vec3(0.5 * s.length, 0, 0), sr)}});
    Primitive bloom;
    bloom.kind = PrimitiveKind::Sphere;
    bloom.radius = s.radius;
    bloom.local.translation() = Vec3(0.5 * s.length + 0.7 * s.radius, 0, 0);
    parts.push_back({"blossom", m, {bloom}});
    parts.push_back({"leaf", green, {box(Vec3(0.25 * s.length, 2.5 * s.radius, 0.003), Vec3(0, 1.3 * s.radius, 0))}});
  } else if (type == "basket") {
    container = true;
    const Vec3 e = s.size;
    const double t = s.thickness;
    Part p{"body", m, {}};
    p.primitives.push_back(box(Vec3(e.x(), e.y(), t), Vec3(0, 0, -0.5 * e.z() + 0.5 * t)));
    p.primitives.push_back(box(Vec3(t, e.y(), e.z()), Vec3(0.5 * (e.x() - t), 0, 0)));
    p.primitives.push_back(box(Vec3(t, e.y(), e.z()), Vec3(-0.5 * (e.x() - t), 0, 0)));
    p.primitives.push_back(box(Vec3(e.x() - 2 * t, t, e.z()), Vec3(0, 0.5 * (e.y() - t), 0)));
    p.primitives.push_back(box(Vec3(e.x() - 2 * t, t, e.z()), Vec3(0, -0.5 * (e.y() - t), 0)));
    parts.push_back(p);
  } else if (type == "shelf") {
    // Side boards at +-y, `levels` horizontal boards (the top one included), optional back at +x.
    const Vec3 e = s.size;
    const double t = s.thickness;
    Part p{"body", m, {}};
    p.primitives.push_back(box(Vec3(e.x(), t, e.z()), Vec3(0, 0.5 * (e.y() - t), 0)));
    p.primitives.push_back(box(Vec3(e.x(), t, e.z()), Vec3(0, -0.5 * (e.y() - t), 0)));
    const int n = std::max(1, s.levels);
    for (int k = 1; k <= n; ++k) {
      const double z = -0.5 * e.z() + e.z() * k / n - 0.5 * t;
      p.primitives.push_back(box(Vec3(e.x(), e.y() - 2 * t, t), Vec3(0, 0, z)));
    }
    if (s.back) p.primitives.push_back(box(Vec3(t, e.y() - 2 * t, e.z() - t), Vec3(0.5 * (e.x() - t), 0, -0.5 * t)));
    parts.push_back(p);
  }
  return parts;
}

}  // namespace bcse::world::detail
