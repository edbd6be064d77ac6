// The integration kernel: one voxel row at a time, branch-free so the compiler
// vectorises it (an AVX2 clone is picked at load time where the CPU has it).
#include "tsdf_kernel.hpp"

#include <algorithm>

namespace bcse::mapping {

__attribute__((target_clones("avx2", "default"))) void integrate_row(const RowArgs& a, int x0, int x1,
                                                                      float* __restrict sdf,
                                                                      float* __restrict weight,
                                                                      std::uint8_t* __restrict state) {
  const float* __restrict depth = a.depth;
  for (int x = x0; x <= x1; ++x) {
    const float fx = static_cast<float>(x);
    const float X = a.ax + fx * a.bx, Y = a.ay + fx * a.by, Z = a.az + fx * a.bz;
    const float iz = 1.0f / Z;
    int u = static_cast<int>(a.fx * X * iz + a.cx + 0.5f);
    int v = static_cast<int>(a.fy * Y * iz + a.cy + 0.5f);
    u = std::clamp(u, 0, a.width - 1);
    v = std::clamp(v, 0, a.height - 1);
    const float d = depth[v * a.width + u];
    const float s = d - Z;
    const bool update = d > 0.0f && s >= -a.trunc;
    const float t = std::min(s, a.trunc);
    const float w0 = weight[x], s0 = sdf[x];
    const float wn = std::min(w0 + 1.0f, a.max_weight);
    const float sn = (s0 * w0 + t) / (w0 + 1.0f);
    const float s1 = update ? sn : s0;
    const float w1 = update ? wn : w0;
    sdf[x] = s1;
    weight[x] = w1;
    const bool seen = w1 > 0.0f;
    const std::uint8_t free = seen && s1 > a.band;
    const std::uint8_t occ = seen && s1 <= a.band && s1 >= -a.band;
    state[x] = static_cast<std::uint8_t>(free | (occ << 1));  // Cell: Unknown 0, Free 1, Occupied 2
  }
}

}  // namespace bcse::mapping
