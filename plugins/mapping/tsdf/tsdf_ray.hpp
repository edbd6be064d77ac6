// Internal: where a ray enters the lattice, shared by both walks of TsdfVolume
// (tsdf_render.cpp's plain walk and tsdf_walk.cpp's fast one), so that they start
// from the same voxel with the same face distances, expression for expression.
#pragma once

#include <bcse/voxel_grid.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace bcse::mapping {

struct RayStart {
  double s;  ///< voxel edge
  double inv[3], base[3];
  int i[3], step[3], up[3];
  double box0;  ///< where the ray (t >= 0) enters the lattice box
  double t0, t1;  ///< the walk's span: [t_begin, t_end] within the box
  /// Where a walk from the ray's origin would have entered voxel i: segment
  /// midpoints then do not depend on t_begin.
  double t_seg;
  /// Where the ray crosses face k of axis a (the plane origin + k s), computed afresh
  /// each time rather than accumulated: a walk, and how it breaks ties between axes,
  /// then depends on the ray only, not on where it started.
  double face(int a, int k) const {
    return step[a] ? (base[a] + k * s) * inv[a] : std::numeric_limits<double>::infinity();
  }
};

/// The start of a walk along the unit ray o + t dir over t in [t_begin, t_end];
/// false when that span misses the lattice box.
[[gnu::always_inline]] inline bool start_ray(const VoxelLattice& lat, const Vec3& o, const Vec3& dir, double t_begin, double t_end,
                      RayStart& r) {
  r.s = lat.voxel;
  const int n[3] = {lat.nx, lat.ny, lat.nz};
  r.box0 = 0;
  double box1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    r.step[a] = dir[a] > 0 ? 1 : dir[a] < 0 ? -1 : 0;
    r.up[a] = dir[a] > 0 ? 1 : 0;
    r.inv[a] = r.step[a] ? 1.0 / dir[a] : 0.0;
    r.base[a] = lat.origin[a] - o[a];
    if (!r.step[a]) {
      if (r.base[a] > 0 || r.base[a] + n[a] * r.s < 0) return false;
      continue;
    }
    double ta = r.base[a] * r.inv[a], tb = (r.base[a] + n[a] * r.s) * r.inv[a];
    if (ta > tb) std::swap(ta, tb);
    r.box0 = std::max(r.box0, ta), box1 = std::min(box1, tb);
  }
  r.t0 = std::max(t_begin, r.box0), r.t1 = std::min(t_end, box1);
  if (!(r.t0 <= r.t1)) return false;
  const double is = 1.0 / r.s;
  for (int a = 0; a < 3; ++a)
    r.i[a] = std::clamp(static_cast<int>(std::floor((o[a] + dir[a] * r.t0 - lat.origin[a]) * is)), 0, n[a] - 1);
  r.t_seg = r.t0;
  if (r.t0 > r.box0) {
    r.t_seg = r.box0;
    for (int a = 0; a < 3; ++a)
      if (r.step[a]) r.t_seg = std::max(r.t_seg, r.face(a, r.i[a] + 1 - r.up[a]));
    r.t_seg = std::min(r.t_seg, r.t0);
  }
  return true;
}

}  // namespace bcse::mapping
