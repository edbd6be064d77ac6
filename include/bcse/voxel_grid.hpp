// A dense voxel lattice: the common currency between a map backend and the
// stages that reason over it (belief, view scoring, collision checks, grasps).
// Backends keep whatever structure they like inside; they hand out this view.
#pragma once

#include "bcse/types.hpp"

#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace bcse {

/// State of a map cell: never observed, observed empty, observed surface.
enum class Cell : std::uint8_t { Unknown = 0, Free = 1, Occupied = 2 };

/// Axis-aligned lattice in the robot base frame. Voxel (x, y, z) spans
/// origin + voxel * [x, x+1) x [y, y+1) x [z, z+1); linear index (z * ny + y) * nx + x.
struct VoxelLattice {
  Vec3 origin = Vec3::Zero();  ///< min corner of voxel (0, 0, 0)
  double voxel = 0.01;         ///< edge length, metres
  int nx = 0, ny = 0, nz = 0;

  std::size_t size() const { return static_cast<std::size_t>(nx) * ny * nz; }
  std::int64_t index(int x, int y, int z) const { return (static_cast<std::int64_t>(z) * ny + y) * nx + x; }
  Vec3 center(int x, int y, int z) const {
    return origin + voxel * Vec3(x + 0.5, y + 0.5, z + 0.5);
  }
  Vec3 center(std::int64_t i) const {
    const std::int64_t x = i % nx, y = (i / nx) % ny, z = i / (static_cast<std::int64_t>(nx) * ny);
    return center(int(x), int(y), int(z));
  }
  /// Linear index of the voxel holding p, or nullopt outside the lattice.
  std::optional<std::int64_t> locate(const Vec3& p) const {
    const Vec3 g = (p - origin) / voxel;
    const double fx = std::floor(g.x()), fy = std::floor(g.y()), fz = std::floor(g.z());
    if (!(fx >= 0 && fy >= 0 && fz >= 0 && fx < nx && fy < ny && fz < nz)) return std::nullopt;  // NaN-safe
    return index(int(fx), int(fy), int(fz));
  }
  OrientedBox3 box() const {
    OrientedBox3 b;
    b.extents = voxel * Vec3(nx, ny, nz);
    b.center = origin + 0.5 * b.extents;
    return b;
  }
};

/// Cell states on a lattice, and signed distances where the backend has them.
struct VoxelGrid {
  VoxelLattice lattice;
  std::vector<Cell> cells;  ///< lattice.size() entries
  std::vector<float> sdf;   ///< metres, NaN where unobserved; empty when the backend has no signed distance

  Cell at(const Vec3& p) const {
    const auto i = lattice.locate(p);
    return i ? cells[static_cast<std::size_t>(*i)] : Cell::Unknown;
  }
};

/// Points on the observed surface with outward unit normals (normals may be empty).
struct SurfaceCloud {
  std::vector<Vec3> points;
  std::vector<Vec3> normals;
};

}  // namespace bcse
