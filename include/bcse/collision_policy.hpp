// The one collision policy shared by the view generators, the grasp generator
// and the robot driver: how a map's cells count as obstacles.
//
// Observed-occupied cells always block. Unknown cells block the gripper and a
// held object inside the workspace, and the arm's links only when asked (they
// sweep large volumes a single view rarely clears). Outside the workspace
// unknown is free: nothing there is ever observed, and the table edge, the
// floor and the robot's own base are known to the driver without a map.
#pragma once

#include "bcse/voxel_grid.hpp"

namespace bcse {

enum class BodyKind : std::uint8_t { ArmLink, Gripper, HeldObject };

struct CollisionPolicy {
  OrientedBox3 workspace;           ///< where unknown space may hide something (usually the map's bounds)
  bool unknown_blocks_arm = false;  ///< param of the stages that use the policy

  bool blocks(Cell c, const Vec3& p, BodyKind body) const {
    if (c == Cell::Occupied) return true;
    if (c != Cell::Unknown) return false;
    if (!workspace.contains(p)) return false;
    return body != BodyKind::ArmLink || unknown_blocks_arm;
  }
};

}  // namespace bcse
