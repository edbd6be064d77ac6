// CollisionShape -> Bullet shapes, and the small conversions both the collision
// checker and the grasp simulator need.
#pragma once

#include "bcse/robot/collision_object.hpp"

#include <btBulletCollisionCommon.h>

#include <memory>
#include <vector>

namespace bcse::robot::detail {

btTransform to_bt(const Pose& p);
Pose from_bt(const btTransform& t);
inline btVector3 to_bt(const Vec3& v) { return {btScalar(v.x()), btScalar(v.y()), btScalar(v.z())}; }

/// Owns every Bullet shape (and mesh data) it creates; shapes live as long as it.
class ShapeStore {
 public:
  /// `movable`: the shape belongs to a moving or dynamic body, so triangle
  /// meshes become convex hulls (Bullet's BVH meshes are static only).
  btCollisionShape* make(const CollisionShape& shape, bool movable);
  /// A compound of several posed shapes (poses in the compound's frame).
  btCompoundShape* make_compound(const std::vector<CollisionObject>& parts, bool movable);

 private:
  btCollisionShape* keep(std::unique_ptr<btCollisionShape> s);
  btConvexHullShape* hull(const std::vector<Vec3>& points);
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btTriangleMesh>> meshes_;
};

/// Margin Bullet keeps around convex shapes; small because objects are small.
constexpr btScalar kShapeMargin = btScalar(0.001);

}  // namespace bcse::robot::detail
