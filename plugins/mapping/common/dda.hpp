// Ray traversal of a regular grid (Amanatides & Woo 1987), in metres: the one
// loop behind casts, depth rendering and unknown-length sums of both backends.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>

namespace bcse::mapping {

/// Clips o + t d, t in [t0, t1], to the box [lo, hi]; false when it misses.
inline bool clip_to_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& lo,
                        const Eigen::Vector3d& hi, double& t0, double& t1) {
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < lo[a] || o[a] > hi[a]) return false;
      continue;
    }
    const double inv = 1.0 / d[a];
    double ta = (lo[a] - o[a]) * inv, tb = (hi[a] - o[a]) * inv;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (!(t0 <= t1)) return false;
  }
  return true;
}

/// Visits, in order, the cells of the grid (min corner `origin`, cell edge `s`,
/// n[0] x n[1] x n[2] cells) that o + t d crosses for t in [t0, t1]:
/// f(ix, iy, iz, t_in, t_out) returns false to stop. Returns false when stopped.
template <class F>
inline bool traverse(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& origin, double s,
                     const int n[3], double t0, double t1, F&& f) {
  const Eigen::Vector3d hi = origin + s * Eigen::Vector3d(n[0], n[1], n[2]);
  if (!clip_to_box(o, d, origin, hi, t0, t1)) return true;
  constexpr double inf = std::numeric_limits<double>::infinity();
  int i[3], step[3];
  double tmax[3], tdelta[3];
  for (int a = 0; a < 3; ++a) {
    const double g = (o[a] + d[a] * t0 - origin[a]) / s;
    i[a] = std::clamp(static_cast<int>(std::floor(g)), 0, n[a] - 1);
    if (d[a] > 0) {
      step[a] = 1;
      tmax[a] = (origin[a] + (i[a] + 1) * s - o[a]) / d[a];
      tdelta[a] = s / d[a];
    } else if (d[a] < 0) {
      step[a] = -1;
      tmax[a] = (origin[a] + i[a] * s - o[a]) / d[a];
      tdelta[a] = -s / d[a];
    } else {
      step[a] = 0;
      tmax[a] = inf;
      tdelta[a] = inf;
    }
  }
  double t = t0;
  for (;;) {
    const int a = tmax[0] < tmax[1] ? (tmax[0] < tmax[2] ? 0 : 2) : (tmax[1] < tmax[2] ? 1 : 2);
    const double tn = std::max(t, std::min(tmax[a], t1));
    if (!f(i[0], i[1], i[2], t, tn)) return false;
    if (tmax[a] >= t1) return true;
    t = tn;
    i[a] += step[a];
    if (i[a] < 0 || i[a] >= n[a]) return true;
    tmax[a] += tdelta[a];
  }
}

/// traverse() for callers that walk many grids along one ray: `inv` holds 1 / d
/// per axis (any value where d is 0), so no division is left per call.
template <class F>
inline bool traverse_inv(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& inv,
                         const Eigen::Vector3d& origin, double s, const int n[3], double t0, double t1, F&& f) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  int i[3], step[3];
  double tmax[3], tdelta[3];
  for (int a = 0; a < 3; ++a) {
    const double lo = origin[a], hi = origin[a] + s * n[a];
    if (d[a] == 0.0) {
      if (o[a] < lo || o[a] > hi) return true;
      continue;
    }
    double ta = (lo - o[a]) * inv[a], tb = (hi - o[a]) * inv[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (!(t0 <= t1)) return true;
  const double is = 1.0 / s;
  for (int a = 0; a < 3; ++a) {
    i[a] = std::clamp(static_cast<int>(std::floor((o[a] + d[a] * t0 - origin[a]) * is)), 0, n[a] - 1);
    if (d[a] > 0) {
      step[a] = 1;
      tmax[a] = (origin[a] + (i[a] + 1) * s - o[a]) * inv[a];
      tdelta[a] = s * inv[a];
    } else if (d[a] < 0) {
      step[a] = -1;
      tmax[a] = (origin[a] + i[a] * s - o[a]) * inv[a];
      tdelta[a] = -s * inv[a];
    } else {
      step[a] = 0;
      tmax[a] = inf;
      tdelta[a] = inf;
    }
  }
  double t = t0;
  for (;;) {
    const int a = tmax[0] < tmax[1] ? (tmax[0] < tmax[2] ? 0 : 2) : (tmax[1] < tmax[2] ? 1 : 2);
    const double tn = std::max(t, std::min(tmax[a], t1));
    if (!f(i[0], i[1], i[2], t, tn)) return false;
    if (tmax[a] >= t1) return true;
    t = tn;
    i[a] += step[a];
    if (i[a] < 0 || i[a] >= n[a]) return true;
    tmax[a] += tdelta[a];
  }
}

}  // namespace bcse::mapping
