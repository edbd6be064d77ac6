// Plain collision geometry shared by the robot's own links, the world's true
// scene and (later) a map's occupied/unknown voxels. std + Eigen only, so any
// library can fill it without seeing Bullet.
#pragma once

#include <bcse/types.hpp>

#include <string>
#include <vector>

namespace bcse::robot {

/// One primitive or mesh, in its own local frame.
struct CollisionShape {
  enum class Type { Box, Sphere, Cylinder, Capsule, ConvexMesh, TriangleMesh, Voxels };
  Type type = Type::Box;
  /// Box: full side lengths. Unused otherwise.
  Vec3 size = Vec3::Zero();
  /// Sphere, cylinder, capsule radius.
  double radius = 0;
  /// Cylinder: full length along local z. Capsule: length of the cylindrical
  /// part between the two hemisphere centres, along local z.
  double length = 0;
  /// ConvexMesh / TriangleMesh vertices (local frame, metres), and for
  /// TriangleMesh the triangles as vertex indices. Voxels: voxel centres.
  std::vector<Vec3> vertices;
  std::vector<Eigen::Vector3i> triangles;
  /// Voxels: edge length of every (cubic) voxel.
  double voxel_size = 0;

  static CollisionShape box(const Vec3& full_size);
  static CollisionShape sphere(double radius);
  static CollisionShape cylinder(double radius, double length);
  static CollisionShape capsule(double radius, double length);
  static CollisionShape convex_mesh(std::vector<Vec3> vertices);
  static CollisionShape triangle_mesh(std::vector<Vec3> vertices, std::vector<Eigen::Vector3i> triangles);
  static CollisionShape voxels(std::vector<Vec3> centres, double voxel_size);

  /// Human-readable type name ("box", "cylinder", ...).
  std::string type_name() const;
  /// Solid volume (m^3); meshes use their bounding box, voxels their count.
  double volume() const;
};

/// A named shape placed in some frame (the robot base frame for scene objects,
/// the link frame for robot geometry, the body frame for physics parts).
struct CollisionObject {
  std::string name;
  Pose pose = Pose::Identity();
  CollisionShape shape;
};

using CollisionScene = std::vector<CollisionObject>;

/// A Voxels shape as few boxes (greedy merge along x, then y, then z of the
/// lattice the centres lie on), in the shape's frame: what Bullet checks, so a
/// 1 cm map costs thousands of boxes rather than hundreds of thousands of cubes.
std::vector<CollisionObject> merge_voxels(const CollisionShape& voxels);

}  // namespace bcse::robot
