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
