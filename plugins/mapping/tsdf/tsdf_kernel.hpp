// Internal: the per-row integration kernel of TsdfVolume.
#pragma once

#include <cstddef>
#include <cstdint>

namespace bcse::mapping {

// Stored state codes: the Cell values, plus "observed, more than one voxel behind
// a surface", which reads as Cell::Unknown but lets rendering find back faces.
constexpr std::uint8_t kStateUnknown = 0, kStateFree = 1, kStateOccupied = 2, kStateNegative = 3;

/// Voxel x of the row sits at camera-frame point (ax, ay, az) + x (bx, by, bz).
struct RowArgs {
  float ax, ay, az, bx, by, bz;
  float fx, fy, cx, cy;
  int width, height;
  const float* depth;  ///< metres, 0 where dropped
  float trunc, max_weight, band;
};

/// Updates voxels x0..x1 (inclusive) of one row.
void integrate_row(const RowArgs& a, int x0, int x1, float* sdf, float* weight, std::uint8_t* state);
/// The same update where every voxel x0..x1 is known to lie more than the
/// truncation in front of valid depth: its new distance is the truncation.
void integrate_free_row(const RowArgs& a, int x0, int x1, float* sdf, float* weight, std::uint8_t* state);

/// Adds to c[k] the number of the n state codes equal to k (k = 0..3).
void count_codes(const std::uint8_t* state, std::size_t n, std::size_t c[4]);

}  // namespace bcse::mapping
