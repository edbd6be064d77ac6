// A map's cells as collision objects for the arm, through the one shared
// CollisionPolicy: what a MoveIt planning scene built from an octomap is.
#pragma once

#include <bcse/collision_policy.hpp>
#include <bcse/robot/collision_object.hpp>
#include <bcse/voxel_grid.hpp>

#include <cstdint>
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
  /// >= 0: unknown cells that no resting object can reach (bcse::resting_unknown with
  /// this overhang) are free; negative: every unknown cell counts.
  double rest_overhang = -1;
};

MapObstacles map_obstacles(const VoxelGrid& grid, const CollisionPolicy& policy, const MapObstacleOptions& options = {});

/// The cells `map_obstacles` keeps before it applies `options.ignore`, in lattice
/// order. A planner that checks many grasps against one map computes them once
/// per map revision and applies each grasp's `ignore` boxes to them: the result is
/// the same objects, cell for cell, as `map_obstacles` with those boxes.
struct MapObstacleCells {
  VoxelLattice lattice;
  bool unknown_blocks_arm = false;
  std::vector<std::int64_t> occupied, unknown;  ///< cell indices
};
MapObstacleCells map_obstacle_cells(const VoxelGrid& grid, const CollisionPolicy& policy,
                                    const MapObstacleOptions& options = {});  ///< `options.ignore` is not applied
MapObstacles map_obstacles(const MapObstacleCells& cells, const std::vector<OrientedBox3>& ignore = {});

}  // namespace bcse::robot
