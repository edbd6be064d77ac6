// Tessellation of primitives. Round shapes are lathed from a (radius, z) profile.
#include <bcse/world/geometry.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace bcse::world {

void TriangleMesh::append(const TriangleMesh& other, const Pose& T) {
  const int base = static_cast<int>(vertices.size());
  const Eigen::Isometry3f Tf = T.cast<float>();
  for (const auto& v : other.vertices) vertices.push_back(Tf * v);
  for (const auto& t : other.triangles) triangles.push_back(t + Eigen::Vector3i::Constant(base));
}

namespace {

using Profile = std::vector<std::pair<double, double>>;  // (radius, z), bottom to top

TriangleMesh lathe(const Profile& profile, int segments) {
  TriangleMesh m;
  std::vector<int> ring_start;  // first vertex of each ring; a ring at radius 0 is one vertex
  for (const auto& [r, z] : profile) {
    ring_start.push_back(static_cast<int>(m.vertices.size()));
    if (r <= 0) {
      m.vertices.emplace_back(0.f, 0.f, static_cast<float>(z));
      continue;
    }
    for (int j = 0; j < segments; ++j) {
      const double a = 2 * std::numbers::pi * j / segments;
      m.vertices.emplace_back(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)),
                              static_cast<float>(z));
    }
  }
  for (std::size_t i = 0; i + 1 < profile.size(); ++i) {
    const bool a0 = profile[i].first <= 0, b0 = profile[i + 1].first <= 0;
    if (a0 && b0) continue;
    const int a = ring_start[i], b = ring_start[i + 1];
    for (int j = 0; j < segments; ++j) {
      const int j1 = (j + 1) % segments;
      if (a0) {
        m.triangles.emplace_back(a, b + j, b + j1);
      } else if (b0) {
        m.triangles.emplace_back(a + j, a + j1, b);
      } else {
        m.triangles.emplace_back(a + j, a + j1, b + j1);
        m.triangles.emplace_back(a + j, b + j1, b + j);
      }
    }
  }
  return m;
}

TriangleMesh box_mesh(const Vec3& e) {
  TriangleMesh m;
  const Eigen::Vector3f h = (0.5 * e).cast<float>();
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangles.emplace_back(f[0], f[1], f[2]);
    m.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return m;
}

Profile arc(double r, double zc, double a0, double a1, int n) {  // from angle a0 to a1 (radians from +z down)
  Profile p;
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    p.emplace_back(r * std::sin(a), zc - r * std::cos(a));
  }
  return p;
}

}  // namespace

TriangleMesh tessellate(const Primitive& p, int segments) {
  TriangleMesh local;
  int n = segments;
  if (n <= 0) {
    const double r = std::max(p.radius, 1e-4), tol = 1.5e-4;
    n = tol >= r ? 8 : static_cast<int>(std::ceil(std::numbers::pi / std::acos(1.0 - tol / r)));
    n = std::clamp(n + (n & 1), 8, 64);
  }
  n = std::max(n, 6);
  switch (p.kind) {
    case PrimitiveKind::Box:
      local = box_mesh(p.extents);
      break;
    case PrimitiveKind::Cylinder: {
      const double h = 0.5 * p.height;
      local = lathe({{0, -h}, {p.radius, -h}, {p.radius, h}, {0, h}}, n);
      break;
    }
    case PrimitiveKind::Sphere:
      local = lathe(arc(p.radius, 0, 0, std::numbers::pi, n), n);
      break;
    case PrimitiveKind::Capsule: {
      const double half = std::max(0.0, 0.5 * p.height - p.radius);
      Profile prof = arc(p.radius, -half, 0, std::numbers::pi / 2, n / 2);
      Profile top = arc(p.radius, half, std::numbers::pi / 2, std::numbers::pi, n / 2);
      prof.insert(prof.end(), top.begin(), top.end());
      local = lathe(prof, n);
      break;
    }
    case PrimitiveKind::Tube: {
      const double h = 0.5 * p.height, ri = p.radius - p.thickness;
      local = lathe({{0, -h}, {p.radius, -h}, {p.radius, h}, {ri, h}, {ri, -h + p.thickness}, {0, -h + p.thickness}},
                    n);
      break;
    }
    case PrimitiveKind::Mesh:
      if (p.mesh) local = *p.mesh;
      break;
  }
  TriangleMesh out;
  out.append(local, p.local);
  return out;
}

Eigen::AlignedBox3d bounds(const Primitive& p) {
  Eigen::AlignedBox3d local;
  switch (p.kind) {
    case PrimitiveKind::Box:
      local = Eigen::AlignedBox3d(-0.5 * p.extents, 0.5 * p.extents);
      break;
    case PrimitiveKind::Cylinder:
    case PrimitiveKind::Capsule:
    case PrimitiveKind::Tube:
      local = Eigen::AlignedBox3d(Vec3(-p.radius, -p.radius, -0.5 * p.height), Vec3(p.radius, p.radius, 0.5 * p.height));
      break;
    case PrimitiveKind::Sphere:
      local = Eigen::AlignedBox3d(Vec3::Constant(-p.radius), Vec3::Constant(p.radius));
      break;
    case PrimitiveKind::Mesh: {
      Eigen::AlignedBox3d out;
      if (p.mesh)
        for (const auto& v : p.mesh->vertices) out.extend(p.local * v.cast<double>());
      return out;
    }
  }
  Eigen::AlignedBox3d out;
  for (int i = 0; i < 8; ++i) out.extend(p.local * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  return out;
}

std::vector<Solid> solids(const Primitive& p) {
  using K = Solid::Kind;
  std::vector<Solid> out;
  auto piece = [&](K kind, const Pose& local) -> Solid& {
    out.push_back({});
    out.back().kind = kind;
    out.back().local = local;
    return out.back();
  };
  switch (p.kind) {
    case PrimitiveKind::Box: piece(K::Box, p.local).size = p.extents; break;
    case PrimitiveKind::Cylinder: {
      Solid& s = piece(K::Cylinder, p.local);
      s.radius = p.radius;
      s.length = p.height;
      break;
    }
    case PrimitiveKind::Sphere: piece(K::Sphere, p.local).radius = p.radius; break;
    case PrimitiveKind::Capsule: {
      Solid& s = piece(K::Capsule, p.local);
      s.radius = p.radius;
      s.length = std::max(1e-4, p.height - 2 * p.radius);
      break;
    }
    case PrimitiveKind::Tube: {
      constexpr int kStaves = 16;
      const double h = p.height, t = std::max(1e-3, p.thickness), r_mid = p.radius - 0.5 * t;
      Pose floor = p.local;
      floor.translation() += p.local.linear() * Vec3(0, 0, -0.5 * h + 0.5 * t);
      Solid& f = piece(K::Cylinder, floor);
      f.radius = p.radius;
      f.length = t;
      f.margin = 0.001;
      const double chord = 2.0 * p.radius * std::tan(std::numbers::pi / kStaves) * 1.05;
      for (int k = 0; k < kStaves; ++k) {
        const double a = 2.0 * std::numbers::pi * k / kStaves;
        Pose stave = p.local;
        stave.linear() = p.local.linear() * Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix();
        stave.translation() += stave.linear() * Vec3(r_mid, 0, 0);
        Solid& s = piece(K::Box, stave);
        s.size = Vec3(t, chord, h);
        s.margin = 0.001;
      }
      break;
    }
    case PrimitiveKind::Mesh: {
      const auto& mesh = p.collision_mesh ? p.collision_mesh : p.mesh;
      if (!mesh || mesh->vertices.size() < 4) break;
      Solid& s = piece(K::Mesh, p.local);
      s.mesh = mesh;
      s.margin = 0.001;
      break;
    }
  }
  return out;
}

}  // namespace bcse::world
