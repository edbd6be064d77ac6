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

#include <algorithm>
#include <cmath>
#include <vector>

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

/// The unknown cells that can hold part of an object at rest: objects stand on
/// a support (the table, a shelf, another object), so in each column an unknown
/// cell can hold one only if the nearest observed cell below it is occupied, or
/// nothing below it was observed. Unknown space above observed free space (the
/// room over a table seen from a low camera) holds nothing, except within
/// `overhang` (m) sideways of such a column (a handle, a lying stem). One flag
/// per lattice cell: 1 where an unknown cell may hold something.
inline std::vector<char> resting_unknown(const VoxelGrid& grid, double overhang) {
  const VoxelLattice& L = grid.lattice;
  std::vector<char> rest(L.size(), 0);
  if (L.size() == 0 || grid.cells.size() != L.size()) return rest;
  // Up each column: below the first observed cell the support is the map's floor.
  for (int y = 0; y < L.ny; ++y)
    for (int x = 0; x < L.nx; ++x) {
      bool supported = true;
      for (int z = 0; z < L.nz; ++z) {
        const auto i = std::size_t(L.index(x, y, z));
        const Cell c = grid.cells[i];
        if (c == Cell::Free) supported = false;
        else if (c == Cell::Occupied) supported = true;
        else rest[i] = supported ? 1 : 0;
      }
    }
  // Sideways by the overhang, layer by layer (a separable square max filter),
  // into unknown cells only.
  const int r = overhang > 0 ? int(std::ceil(overhang / L.voxel - 1e-9)) : 0;
  if (r == 0) return rest;
  std::vector<char> row(std::size_t(std::max(L.nx, L.ny)));
  std::vector<char> grown = rest;
  for (int z = 0; z < L.nz; ++z) {
    for (int y = 0; y < L.ny; ++y) {  // along x
      for (int x = 0; x < L.nx; ++x) row[std::size_t(x)] = rest[std::size_t(L.index(x, y, z))];
      for (int x = 0, last = -1 - r; x < L.nx; ++x) {  // nearest set cell to the left
        if (row[std::size_t(x)]) last = x;
        if (x - last <= r) grown[std::size_t(L.index(x, y, z))] = 1;
      }
      for (int x = L.nx - 1, next = L.nx + r; x >= 0; --x) {  // and to the right
        if (row[std::size_t(x)]) next = x;
        if (next - x <= r) grown[std::size_t(L.index(x, y, z))] = 1;
      }
    }
    for (int x = 0; x < L.nx; ++x) {  // then along y, from the x-grown layer
      for (int y = 0; y < L.ny; ++y) row[std::size_t(y)] = grown[std::size_t(L.index(x, y, z))];
      for (int y = 0, last = -1 - r; y < L.ny; ++y) {
        if (row[std::size_t(y)]) last = y;
        if (y - last <= r) rest[std::size_t(L.index(x, y, z))] = 1;
      }
      for (int y = L.ny - 1, next = L.ny + r; y >= 0; --y) {
        if (row[std::size_t(y)]) next = y;
        if (next - y <= r) rest[std::size_t(L.index(x, y, z))] = 1;
      }
    }
  }
  for (std::size_t i = 0; i < L.size(); ++i)
    if (grid.cells[i] != Cell::Unknown) rest[i] = 0;
  return rest;
}

}  // namespace bcse
