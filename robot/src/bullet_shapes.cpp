#include "bullet_shapes.hpp"

#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <LinearMath/btConvexHullComputer.h>

#include <stdexcept>

namespace bcse::robot::detail {

btTransform to_bt(const Pose& p) {
  const Mat3& R = p.linear();
  btMatrix3x3 m(btScalar(R(0, 0)), btScalar(R(0, 1)), btScalar(R(0, 2)), btScalar(R(1, 0)), btScalar(R(1, 1)),
                btScalar(R(1, 2)), btScalar(R(2, 0)), btScalar(R(2, 1)), btScalar(R(2, 2)));
  return btTransform(m, to_bt(Vec3(p.translation())));
}

Pose from_bt(const btTransform& t) {
  Pose p = Pose::Identity();
  const btMatrix3x3& m = t.getBasis();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) p.linear()(r, c) = m[r][c];
    p.translation()(r) = t.getOrigin()[r];
  }
  // Single-precision Bullet: re-orthonormalise so that callers get a rotation.
  Eigen::Quaterniond q(p.linear());
  p.linear() = q.normalized().toRotationMatrix();
  return p;
}

btCollisionShape* ShapeStore::keep(std::unique_ptr<btCollisionShape> s) {
  shapes_.push_back(std::move(s));
  return shapes_.back().get();
}

btConvexHullShape* ShapeStore::hull(const std::vector<Vec3>& points) {
  if (points.size() < 4) throw std::runtime_error("a convex mesh needs at least 4 vertices");
  std::vector<double> flat;
  flat.reserve(points.size() * 3);
  for (const auto& p : points) flat.insert(flat.end(), {p.x(), p.y(), p.z()});
  btConvexHullComputer computer;
  computer.compute(flat.data(), 3 * sizeof(double), static_cast<int>(points.size()), 0, 0);
  auto shape = std::make_unique<btConvexHullShape>();
  for (int i = 0; i < computer.vertices.size(); ++i) shape->addPoint(computer.vertices[i], false);
  shape->recalcLocalAabb();
  shape->setMargin(kShapeMargin);
  // Many hull vertices make GJK slow; btShapeHull keeps a bounded, evenly spread set.
  if (shape->getNumPoints() > 64) {
    btShapeHull reducer(shape.get());
    reducer.buildHull(kShapeMargin);
    auto reduced = std::make_unique<btConvexHullShape>();
    for (int i = 0; i < reducer.numVertices(); ++i) reduced->addPoint(reducer.getVertexPointer()[i], false);
    reduced->recalcLocalAabb();
    reduced->setMargin(kShapeMargin);
    shape = std::move(reduced);
  }
  return static_cast<btConvexHullShape*>(keep(std::move(shape)));
}

btCollisionShape* ShapeStore::make(const CollisionShape& s, bool movable) {
  using T = CollisionShape::Type;
  switch (s.type) {
    case T::Box: {
      auto b = std::make_unique<btBoxShape>(to_bt(Vec3(0.5 * s.size)));
      b->setMargin(kShapeMargin);
      return keep(std::move(b));
    }
    case T::Sphere: return keep(std::make_unique<btSphereShape>(btScalar(s.radius)));
    case T::Cylinder: {
      auto c = std::make_unique<btCylinderShapeZ>(btVector3(btScalar(s.radius), btScalar(s.radius), btScalar(0.5 * s.length)));
      c->setMargin(kShapeMargin);
      return keep(std::move(c));
    }
    case T::Capsule: return keep(std::make_unique<btCapsuleShapeZ>(btScalar(s.radius), btScalar(s.length)));
    case T::ConvexMesh: return hull(s.vertices);
    case T::TriangleMesh: {
      if (movable) return hull(s.vertices);
      if (s.triangles.empty()) throw std::runtime_error("a triangle mesh needs triangles");
      // The shape's vertices are already shared by index: handed over as they
      // are (Bullet's own vertex welding is quadratic in the vertex count).
      auto mesh = std::make_unique<btTriangleMesh>();
      mesh->preallocateVertices(static_cast<int>(s.vertices.size()));
      mesh->preallocateIndices(static_cast<int>(3 * s.triangles.size()));
      for (const auto& v : s.vertices) mesh->findOrAddVertex(to_bt(v), false);
      const int nv = static_cast<int>(s.vertices.size());
      for (const auto& t : s.triangles) {
        if (t.minCoeff() < 0 || t.maxCoeff() >= nv) throw std::runtime_error("a triangle refers to a missing vertex");
        mesh->addTriangleIndices(t.x(), t.y(), t.z());
      }
      auto shape = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
      meshes_.push_back(std::move(mesh));
      return keep(std::move(shape));
    }
    case T::Voxels: {
      if (s.vertices.empty() || s.voxel_size <= 0) throw std::runtime_error("voxels need centres and a size");
      // Merged into boxes: a dense map has far fewer boxes than cells.
      const auto boxes = merge_voxels(s);
      auto compound = std::make_unique<btCompoundShape>(true, static_cast<int>(boxes.size()));
      for (const auto& b : boxes) compound->addChildShape(to_bt(b.pose), make(b.shape, movable));
      return keep(std::move(compound));
    }
  }
  throw std::runtime_error("unknown collision shape type");
}

btCompoundShape* ShapeStore::make_compound(const std::vector<CollisionObject>& parts, bool movable) {
  auto compound = std::make_unique<btCompoundShape>(true, static_cast<int>(parts.size()));
  for (const auto& p : parts) compound->addChildShape(to_bt(p.pose), make(p.shape, movable));
  return static_cast<btCompoundShape*>(keep(std::move(compound)));
}

}  // namespace bcse::robot::detail
