#include "bcse/robot/collision_object.hpp"

#include <numbers>

namespace bcse::robot {

CollisionShape CollisionShape::box(const Vec3& full_size) {
  CollisionShape s;
  s.type = Type::Box;
  s.size = full_size;
  return s;
}
CollisionShape CollisionShape::sphere(double radius) {
  CollisionShape s;
  s.type = Type::Sphere;
  s.radius = radius;
  return s;
}
CollisionShape CollisionShape::cylinder(double radius, double length) {
  CollisionShape s;
  s.type = Type::Cylinder;
  s.radius = radius;
  s.length = length;
  return s;
}
CollisionShape CollisionShape::capsule(double radius, double length) {
  CollisionShape s;
  s.type = Type::Capsule;
  s.radius = radius;
  s.length = length;
  return s;
}
CollisionShape CollisionShape::convex_mesh(std::vector<Vec3> vertices) {
  CollisionShape s;
  s.type = Type::ConvexMesh;
  s.vertices = std::move(vertices);
  return s;
}
CollisionShape CollisionShape::triangle_mesh(std::vector<Vec3> vertices, std::vector<Eigen::Vector3i> triangles) {
  CollisionShape s;
  s.type = Type::TriangleMesh;
  s.vertices = std::move(vertices);
  s.triangles = std::move(triangles);
  return s;
}
CollisionShape CollisionShape::voxels(std::vector<Vec3> centres, double voxel_size) {
  CollisionShape s;
  s.type = Type::Voxels;
  s.vertices = std::move(centres);
  s.voxel_size = voxel_size;
  return s;
}

std::string CollisionShape::type_name() const {
  switch (type) {
    case Type::Box: return "box";
    case Type::Sphere: return "sphere";
    case Type::Cylinder: return "cylinder";
    case Type::Capsule: return "capsule";
    case Type::ConvexMesh: return "convex mesh";
    case Type::TriangleMesh: return "triangle mesh";
    case Type::Voxels: return "voxels";
  }
  return "unknown";
}

double CollisionShape::volume() const {
  constexpr double pi = std::numbers::pi;
  switch (type) {
    case Type::Box: return size.prod();
    case Type::Sphere: return 4.0 / 3.0 * pi * radius * radius * radius;
    case Type::Cylinder: return pi * radius * radius * length;
    case Type::Capsule: return pi * radius * radius * (length + 4.0 / 3.0 * radius);
    case Type::Voxels: return static_cast<double>(vertices.size()) * voxel_size * voxel_size * voxel_size;
    case Type::ConvexMesh:
    case Type::TriangleMesh: {
      if (vertices.empty()) return 0;
      Vec3 lo = vertices.front(), hi = vertices.front();
      for (const auto& v : vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
      return (hi - lo).prod();
    }
  }
  return 0;
}

}  // namespace bcse::robot

namespace bcse::robot {

std::vector<CollisionObject> merge_voxels(const CollisionShape& s) {
  std::vector<CollisionObject> out;
  if (s.type != CollisionShape::Type::Voxels || s.vertices.empty() || !(s.voxel_size > 0)) return out;
  const double v = s.voxel_size;
  Vec3 lo = s.vertices.front();
  for (const auto& c : s.vertices) lo = lo.cwiseMin(c);
  std::vector<Eigen::Vector3i> ijk;
  ijk.reserve(s.vertices.size());
  Eigen::Vector3i n(1, 1, 1);
  for (const auto& c : s.vertices) {
    const Eigen::Vector3i k = ((c - lo) / v).array().round().cast<int>();
    ijk.push_back(k);
    n = n.cwiseMax(k + Eigen::Vector3i::Ones());
  }
  const std::size_t nx = std::size_t(n.x()), ny = std::size_t(n.y()), nz = std::size_t(n.z());
  std::vector<char> cell(nx * ny * nz, 0);  // 1: to cover, 2: covered
  auto at = [&](std::size_t x, std::size_t y, std::size_t z) -> char& { return cell[(z * ny + y) * nx + x]; };
  for (const auto& k : ijk) at(std::size_t(k.x()), std::size_t(k.y()), std::size_t(k.z())) = 1;
  for (std::size_t z = 0; z < nz; ++z)
    for (std::size_t y = 0; y < ny; ++y)
      for (std::size_t x = 0; x < nx; ++x) {
        if (at(x, y, z) != 1) continue;
        std::size_t x1 = x + 1, y1 = y + 1, z1 = z + 1;
        while (x1 < nx && at(x1, y, z) == 1) ++x1;
        auto row_free = [&](std::size_t yy, std::size_t zz) {
          for (std::size_t xx = x; xx < x1; ++xx)
            if (at(xx, yy, zz) != 1) return false;
          return true;
        };
        while (y1 < ny && row_free(y1, z)) ++y1;
        auto slab_free = [&](std::size_t zz) {
          for (std::size_t yy = y; yy < y1; ++yy)
            if (!row_free(yy, zz)) return false;
          return true;
        };
        while (z1 < nz && slab_free(z1)) ++z1;
        for (std::size_t zz = z; zz < z1; ++zz)
          for (std::size_t yy = y; yy < y1; ++yy)
            for (std::size_t xx = x; xx < x1; ++xx) at(xx, yy, zz) = 2;
        const Vec3 size = v * Vec3(double(x1 - x), double(y1 - y), double(z1 - z));
        Pose p = Pose::Identity();
        // lo is the centre of voxel (0,0,0): its min corner is lo - v/2.
        p.translation() = lo - Vec3::Constant(0.5 * v) + v * Vec3(double(x), double(y), double(z)) + 0.5 * size;
        out.push_back({"", p, CollisionShape::box(size)});
      }
  return out;
}

}  // namespace bcse::robot
