// Internal: the per-row integration kernel of TsdfVolume.
#pragma once

#include <cstdint>

namespace bcse::mapping {

/// Voxel x of the row sits at camera-frame point (ax, ay, az) + x (bx, by, bz).
struct RowArgs {
  float ax, ay, az, bx, by, bz;
  float fx, fy, cx, cy;
  int width, height;
  const float* depth;  ///< metres, 0 where dropped
  float trunc, max_weight, band;
};

void integrate_row(const RowArgs& a, int x0, int x1, float* sdf, float* weight, std::uint8_t* state);

}  // namespace bcse::mapping
