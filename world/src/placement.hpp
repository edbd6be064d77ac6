// Where a body rests: support height under a footprint, found with downward physics rays.
#pragma once

#include <bcse/world/physics.hpp>
#include <bcse/world/scene.hpp>

#include <vector>

namespace bcse::world::detail {

/// Axis-aligned bounds of a body's primitives at pose T.
Eigen::AlignedBox3d world_bounds(const Body& b, const Pose& T);

enum class Footprint { Centre, Corners, CentreAndCorners };

/// Highest surface below the footprint of bounds `box` (xy only), 0 (table top) when nothing is hit.
double support_height(const PhysicsWorld& physics, const Eigen::AlignedBox3d& box, Footprint f);

/// Pose with rotation R whose lowest point sits `clearance` above the support under (x, y).
Pose resting_pose(const PhysicsWorld& physics, const Body& b, const Mat3& R, double x, double y, Footprint f,
                  double clearance);

}  // namespace bcse::world::detail
