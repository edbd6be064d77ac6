// Where a body rests: support height under a footprint, found with downward physics rays.
#pragma once

#include <bcse/world/physics.hpp>
#include <bcse/world/scene.hpp>

#include <algorithm>
#include <vector>

namespace bcse::world::detail {

/// The resting rule shared by the loader and the scene checks: of the up-facing surface
/// heights `up` at one (x, y) (the table top, 0, among them) and the down-facing ones `down`,
/// the lowest up surface that leaves `clearance_h` free above it (within 3 mm), else the highest.
inline double lowest_free_surface(std::vector<double> up, const std::vector<double>& down, double clearance_h) {
  std::sort(up.begin(), up.end());
  for (double u : up) {
    if (u < -0.003) continue;
    if (std::none_of(down.begin(), down.end(), [&](double d) { return d > u - 0.003 && d < u + clearance_h; }))
      return u;
  }
  return up.back();
}

/// Axis-aligned bounds of a body's primitives at pose T.
Eigen::AlignedBox3d world_bounds(const Body& b, const Pose& T);

enum class Footprint { Centre, Corners, CentreAndCorners };

/// Highest surface below the footprint of bounds `box` (xy only), 0 (table top) when nothing is hit.
double support_height(const PhysicsWorld& physics, const Eigen::AlignedBox3d& box, Footprint f);

/// Pose with rotation R whose lowest point sits `clearance` above the support under (x, y).
Pose resting_pose(const PhysicsWorld& physics, const Body& b, const Mat3& R, double x, double y, Footprint f,
                  double clearance);

}  // namespace bcse::world::detail
