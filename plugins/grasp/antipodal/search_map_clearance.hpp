// The search map as the robot driver plans the grasp's motion against it: each
// blocking cell a full voxel cube, and a contact closer than the planning
// padding refused. The fine local map clears the fingers on 3 mm geometry; the
// driver sees 1 cm cubes whose faces reach up to 1.5 voxels beyond the surface,
// so a grasp the fine map clears may still be refused. This checks the same
// cells the driver's planning scene holds (robot::map_obstacles: occupied, and
// unknown that may hold a resting object inside the workspace), leaving out
// what it leaves out (the cells between the fingers during approach and lift).
#pragma once

#include "sampler.hpp"

#include <bcse/roles/mapping.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace bcse::grasp {

struct SearchMapClearance {
  VoxelLattice lattice;
  std::vector<char> blocking;  ///< per cell: an obstacle in the driver's planning scene
  /// Per cell, the x of the first blocking cell at or after it in its row (nx
  /// where none): box_blocked steps from one to the next. Empty: every cell is visited.
  std::vector<std::int32_t> next_blocking;
  double padding = 0.005;      ///< the driver's safety distance (robot_driver.sim's scene_padding)
  double approach_distance = 0.08;  ///< the driver's pre-grasp offset back along the approach

  /// Blocking cells of the search map's `grid` under `policy` (unknown cells only where `resting`
  /// flags them, when it is not empty), as robot::map_obstacles selects them.
  static SearchMapClearance of(const VoxelGrid& grid, const CollisionPolicy& policy, const std::vector<char>& resting,
                               double padding, double approach_distance);
  bool empty() const { return blocking.empty(); }
  /// Fills next_blocking from blocking (of() does).
  void index_rows();

  /// Whether the box comes within `padding` of a blocking cell's cube whose
  /// centre is not inside `ignore` (conservative: the box is grown by the padding).
  bool box_blocked(const OrientedBox3& box, const OrientedBox3* ignore) const;

  /// The region the driver leaves out of the approach and lift (its between_fingers):
  /// the fingers' span, the opening plus a voxel each side.
  OrientedBox3 between_fingers(const GripperGeometry& gripper, const Grasp& g) const;

  /// Whether the fingers (open to g.width) and the palm clear the search map at
  /// the pre-grasp (the whole map) and swept along the approach to the grasp
  /// (between the fingers left out). `why` names the first blocked part.
  bool gripper_clear(const GripperGeometry& gripper, const Grasp& g, std::string* why = nullptr) const;
};

}  // namespace bcse::grasp
