#include "bcse/robot/map_obstacles.hpp"

#include <algorithm>
#include <cmath>

namespace bcse::robot {

namespace {

// Marks the lattice cells whose centres lie inside the box.
void mark(const VoxelLattice& L, const OrientedBox3& b, std::vector<char>& flag) {
  const Vec3 half = 0.5 * b.extents;
  const Vec3 reach = b.rotation.cwiseAbs() * half;  // axis-aligned half size
  const Vec3 lo = (b.center - reach - L.origin) / L.voxel, hi = (b.center + reach - L.origin) / L.voxel;
  const int x0 = std::max(0, int(std::floor(lo.x()))), x1 = std::min(L.nx - 1, int(std::floor(hi.x())));
  const int y0 = std::max(0, int(std::floor(lo.y()))), y1 = std::min(L.ny - 1, int(std::floor(hi.y())));
  const int z0 = std::max(0, int(std::floor(lo.z()))), z1 = std::min(L.nz - 1, int(std::floor(hi.z())));
  for (int z = z0; z <= z1; ++z)
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        if (b.contains(L.center(x, y, z))) flag[std::size_t(L.index(x, y, z))] = 1;
}

}  // namespace

MapObstacleCells map_obstacle_cells(const VoxelGrid& grid, const CollisionPolicy& policy,
                                    const MapObstacleOptions& options) {
  MapObstacleCells out;
  out.unknown_blocks_arm = policy.unknown_blocks_arm;
  const VoxelLattice& L = grid.lattice;
  if (L.size() == 0 || grid.cells.size() != L.size()) return out;
  out.lattice = L;
  std::vector<char> free(L.size(), 0);
  for (const auto& b : options.known_free) mark(L, b, free);
  const std::vector<char> resting =
      options.rest_overhang >= 0 ? bcse::resting_unknown(grid, options.rest_overhang) : std::vector<char>{};
  for (std::size_t i = 0; i < L.size(); ++i) {
    const Cell c = grid.cells[i];
    if (c == Cell::Free || free[i]) continue;
    const Vec3 p = L.center(std::int64_t(i));
    // Occupied blocks everything; unknown is tested as the gripper sees it.
    if (c == Cell::Occupied) {
      if (policy.blocks(c, p, BodyKind::ArmLink)) out.occupied.push_back(std::int64_t(i));
    } else if ((resting.empty() || resting[i]) && policy.blocks(c, p, BodyKind::Gripper)) {
      out.unknown.push_back(std::int64_t(i));
    }
  }
  return out;
}

MapObstacles map_obstacles(const MapObstacleCells& cells, const std::vector<OrientedBox3>& ignore) {
  MapObstacles out;
  out.unknown_blocks_arm = cells.unknown_blocks_arm;
  const VoxelLattice& L = cells.lattice;
  if (L.size() == 0) return out;
  std::vector<char> ignored;
  if (!ignore.empty()) {
    ignored.assign(L.size(), 0);
    for (const auto& b : ignore) mark(L, b, ignored);
  }
  const auto centres = [&](const std::vector<std::int64_t>& in) {
    std::vector<Vec3> pts;
    pts.reserve(in.size());
    for (const std::int64_t i : in)
      if (ignored.empty() || !ignored[std::size_t(i)]) pts.push_back(L.center(i));
    return pts;
  };
  std::vector<Vec3> occupied = centres(cells.occupied), unknown = centres(cells.unknown);
  out.occupied_cells = occupied.size();
  out.unknown_cells = unknown.size();
  if (!occupied.empty())
    out.objects.push_back({kOccupiedMapSpace, Pose::Identity(), CollisionShape::voxels(std::move(occupied), L.voxel)});
  if (!unknown.empty())
    out.objects.push_back({kUnknownMapSpace, Pose::Identity(), CollisionShape::voxels(std::move(unknown), L.voxel)});
  return out;
}

MapObstacles map_obstacles(const VoxelGrid& grid, const CollisionPolicy& policy, const MapObstacleOptions& options) {
  return map_obstacles(map_obstacle_cells(grid, policy, options), options.ignore);
}

}  // namespace bcse::robot
