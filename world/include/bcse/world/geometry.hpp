// Shapes of the simulated world: primitives (render and collision) and triangle meshes.
#pragma once

#include <bcse/types.hpp>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace bcse::world {

/// Indexed triangle mesh in some local frame (metres).
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;

  void append(const TriangleMesh& other, const Pose& T = Pose::Identity());
  std::size_t size() const { return triangles.size(); }
};

/// Kinds of primitive. Cylinders, capsules and tubes have their axis along local z.
enum class PrimitiveKind { Box, Cylinder, Sphere, Capsule, Tube, Mesh };

/// One solid piece of a part, placed in its body's frame.
struct Primitive {
  PrimitiveKind kind = PrimitiveKind::Box;
  Vec3 extents = Vec3::Zero();  ///< Box: full side lengths
  double radius = 0;            ///< Cylinder, Sphere, Capsule; Tube: outer radius
  double height = 0;            ///< Cylinder, Tube: full height; Capsule: total length incl. caps
  double thickness = 0;         ///< Tube: wall thickness (open at +z, closed at -z by a floor of this thickness)
  std::shared_ptr<const TriangleMesh> mesh;  ///< Mesh: vertices already scaled
  /// Mesh: what physics and collision use when `mesh` is over their triangle budget
  /// (vertex-clustered, docs/scenes.md); null: `mesh` itself.
  std::shared_ptr<const TriangleMesh> collision_mesh;
  Pose local = Pose::Identity();             ///< primitive frame in the body frame
};

/// Triangles of a primitive, in the body frame. `segments` sets the tessellation of round shapes;
/// 0 picks it from the radius so the surface stays within 0.15 mm of the true shape.
TriangleMesh tessellate(const Primitive& p, int segments = 0);

/// Axis-aligned bounds of a primitive's corners in the body frame (exact for meshes).
Eigen::AlignedBox3d bounds(const Primitive& p);

/// A convex piece (or static triangle mesh) of a primitive, for collision.
struct Solid {
  enum class Kind { Box, Cylinder, Sphere, Capsule, Mesh };
  Kind kind = Kind::Box;
  Pose local = Pose::Identity();  ///< in the body frame
  Vec3 size = Vec3::Zero();       ///< Box: full side lengths
  double radius = 0;              ///< Cylinder, Sphere, Capsule
  double length = 0;              ///< Cylinder: full length; Capsule: the part between the cap centres
  std::shared_ptr<const TriangleMesh> mesh;  ///< Mesh (a convex hull when the body moves)
  double margin = 0.002;          ///< collision margin that fits the piece (thin walls get less)
};

/// The one decomposition of a primitive into collision solids, shared by the
/// world's physics and the robot's collision scenes: a tube (cup, mug body,
/// basket post) becomes a floor disc and 16 wall staves a little wider than
/// their chord (no gaps, room inside for a finger); the rest map one to one.
std::vector<Solid> solids(const Primitive& p);

}  // namespace bcse::world
