// A map's cells as collision objects for the arm, through the one shared
// CollisionPolicy: what a MoveIt planning scene built from an octomap is.
#pragma once

#include <bcse/collision_policy.hpp>
#include <bcse/robot/collision_object.hpp>
#include <bcse/voxel_grid.hpp>

#include <string>
#include <vector>

namespace bcse::robot {

/// Object names (refusals read "link5 collides with occupied map space ...").
inline constexpr const char* kOccupiedMapSpace = "occupied map space";
inline constexpr const char* kUnknownMapSpace = "unknown map space";

struct MapObstacles {
  /// At most two Voxels objects in the base frame: occupied cells (block every
  /// body) and unknown cells that block the gripper (kUnknownMapSpace).
  CollisionScene objects;
  /// Whether the unknown object blocks the arm's links too (the policy's
  /// unknown_blocks_arm); when false the caller allows arm links to touch it.
  bool unknown_blocks_arm = false;
  std::size_t occupied_cells = 0, unknown_cells = 0;
};

struct MapObstacleOptions {
  /// Cells inside these boxes are free, unknown or occupied: space the arm's own
  /// body has occupied without contact holds nothing (the self-filter of a real
  /// arm's map, and its body carving a path through unobserved space).
  std::vector<OrientedBox3> known_free;
  /// Cells inside these boxes are left out whatever their state (the object
  /// between the fingers while grasping and lifting it).
  std::vector<OrientedBox3> ignore;
  /// >= 0: unknown cells that no resting object can reach (resting_unknown with
  /// this overhang) are free; negative: every unknown cell counts.
  double rest_overhang = -1;
};

/// The unknown cells that can hold part of an object at rest: objects stand on
/// a support (the table, a shelf, another object), so in each column an unknown
/// cell can hold one only if the nearest observed cell below it is occupied, or
/// nothing below it was observed. Unknown space above observed free space (the
/// room over a table seen from a low camera) holds nothing, except within
/// `overhang` (m) sideways of such a column (a handle, a lying stem). One flag
/// per lattice cell: 1 where an unknown cell may hold something.
std::vector<char> resting_unknown(const VoxelGrid& grid, double overhang);

MapObstacles map_obstacles(const VoxelGrid& grid, const CollisionPolicy& policy, const MapObstacleOptions& options = {});

}  // namespace bcse::robot
