// The fast ray walk of render_depth. It must return what TsdfVolume::walk returns,
// bit for bit (the view scorer and the grasp generator's virtual views read these
// depths): the same voxels in the same order, every face distance computed afresh
// by the same expression, the same secant step. What it changes is how it gets there:
//  - a brick (8^3) without a surface is crossed in one jump, like the chain of 4^3
//    block jumps walk() makes through it (both end in the same voxel, after the same
//    face crossings, with the same last voxel before it);
//  - "holds a surface" is read from one bit per block and brick (SurfaceBits), not
//    from the byte summaries: 1/8 of the cache lines;
//  - the face after the next is computed ahead, the axis is picked without a branch,
//    and the jump edges are shifts, not divisions;
//  - the sdf is read only where it decides: integration sets the state from the
//    stored sdf (free: sdf > one voxel; occupied: within one voxel; negative: below
//    minus one voxel), so a free voxel cannot end the walk and is positive, and a
//    negative one ends it exactly when the voxel before was positive.
#include "tsdf_kernel.hpp"
#include "tsdf_ray.hpp"
#include "tsdf_volume.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bcse::mapping {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

std::optional<double> TsdfVolume::walk_fast(const Vec3& o, const Vec3& dir, double t_begin, double t_end,
                                            const SurfaceBits& bits) const {
  const int n[3] = {lat_.nx, lat_.ny, lat_.nz};
  const std::int64_t stride[3] = {1, n[0], std::int64_t(n[0]) * n[1]};
  RayStart r;  // the same start as walk()'s
  if (!start_ray(lat_, o, dir, t_begin, t_end, r)) return std::nullopt;
  // Copied out of r into locals, as this walk had them before the shared set-up (alternated
  // runs put the version reading them from r 5-10% behind, within this machine's noise).
  const double s = r.s, t0 = r.t0, t1 = r.t1;
  const double base[3] = {r.base[0], r.base[1], r.base[2]}, inv[3] = {r.inv[0], r.inv[1], r.inv[2]};
  int i[3] = {r.i[0], r.i[1], r.i[2]};
  const int step[3] = {r.step[0], r.step[1], r.step[2]}, up[3] = {r.up[0], r.up[1], r.up[2]};
  // RayStart::face, in the same expression.
  auto face0 = [&](int a, int k) { return step[a] ? (base[a] + k * s) * inv[a] : kInf; };
  double t_seg = r.t_seg;

  // Per axis: the face the ray leaves its voxel by, and the one after it.
  double tmax[3], next[3];
  std::int64_t dj[3];
  int entry[3];  // the index a step along the axis lands on when it enters a new block
  for (int a = 0; a < 3; ++a) {
    tmax[a] = face0(a, i[a] + up[a]);
    next[a] = face0(a, i[a] + up[a] + step[a]);
    dj[a] = step[a] * stride[a];
    entry[a] = step[a] > 0 ? 0 : kSub - 1;
  }
  std::int64_t j = lat_.index(i[0], i[1], i[2]);
  auto advance = [&](int a) {
    i[a] += step[a];
    j += dj[a];
    tmax[a] = next[a];
    next[a] = face0(a, i[a] + up[a] + step[a]);
  };
  auto sub_index = [&] {
    return (static_cast<std::size_t>(i[2] >> 2) * sn_[1] + (i[1] >> 2)) * sn_[0] + (i[0] >> 2);
  };
  auto brick_index = [&] {
    return (static_cast<std::size_t>(i[2] >> 3) * bn_[1] + (i[1] >> 3)) * bn_[0] + (i[0] >> 3);
  };
  const std::uint8_t* state = state_.data();
  const float* sdf = sdf_.data();

  // The voxel before the current one: whether it was observed with sdf > 0, its
  // index (its sdf is read when the walk ends) and the midpoint of its segment.
  bool prev_pos = false;
  std::int64_t prev_j = -1;
  double prev_t = 0;
  std::int64_t skipped = -1;  // the last voxel of the blocks just jumped
  double skipped_t = 0;
  double t = t0;
  bool in_surface = bits.sub(sub_index());
  for (;;) {
    if (!in_surface) {
      // One jump to where the ray leaves this brick (none of it holds a surface) or
      // this block, crossing the faces in walk()'s order: ties go to the higher axis.
      const int lg = bits.brick(brick_index()) ? 2 : 3;  // log2 of the jump's edge: kSub or kBrick
      static_assert(kSub == 4 && kBrick == 8);
      int e = 0, ke[3] = {0, 0, 0};
      double te[3] = {kInf, kInf, kInf};
      for (int b = 0; b < 3; ++b) {
        if (!step[b]) continue;
        ke[b] = ((i[b] >> lg) + up[b]) << lg;
        te[b] = face0(b, ke[b]);
        if (te[b] <= te[e]) e = b;
      }
      const double tE = te[e];
      if (tE >= t1) return std::nullopt;
      double t_last = t_seg;  // entry into the block's last voxel
      for (int b = 0; b < 3; ++b)
        if (b != e)
          while (tmax[b] < tE || (b > e && tmax[b] == tE)) t_last = std::max(t_last, tmax[b]), advance(b);
      while (i[e] + up[e] != ke[e]) t_last = std::max(t_last, tmax[e]), advance(e);
      skipped = j, skipped_t = 0.5 * (t_last + tE);
      t = t_seg = tE;
      if (i[e] + step[e] < 0 || i[e] + step[e] >= n[e]) return std::nullopt;
      advance(e);
      in_surface = bits.sub(sub_index());
      continue;
    }
    // One voxel of a block holding a surface. The axis without a branch (walk()'s
    // choice: the smallest face, ties to the higher axis).
    const int a01 = tmax[1] <= tmax[0];
    const double m01 = a01 ? tmax[1] : tmax[0];
    const int a = tmax[2] <= m01 ? 2 : a01;
    const double ta = tmax[a];
    const double tn = std::max(t, std::min(ta, t1));
    const double tm = 0.5 * (t + tn);
    if (skipped >= 0) {
      // Blocks without a surface hold only free and unknown voxels.
      prev_pos = state[skipped] == kStateFree;
      prev_j = skipped;
      prev_t = skipped_t;
      skipped = -1;
    }
    const std::uint8_t c = state[j];
    if (c >= kStateOccupied) {
      const float sd = sdf[j];
      if (prev_pos && sd <= 0) {
        return secant(o, dir, prev_t, tm, sdf[prev_j], sd);  // bracketed: walk()'s secant step
      }
      // Occupied and not reached from the positive side; a negative voxel is not in the band.
      if (!prev_pos && c == kStateOccupied) return t;
      prev_pos = sd > 0;  // occupied with sd > 0 after a positive voxel, or negative
      prev_j = j;
    } else {
      // Free (positive, never the end) or unknown.
      prev_pos = c == kStateFree;
      prev_j = prev_pos ? j : prev_j;
    }
    prev_t = tm;
    if (ta >= t1) return std::nullopt;
    t = t_seg = tn;
    if (i[a] + step[a] < 0 || i[a] + step[a] >= n[a]) return std::nullopt;
    advance(a);
    // Entering the next block along a?
    if ((i[a] & (kSub - 1)) == entry[a]) in_surface = bits.sub(sub_index());
  }
}

}  // namespace bcse::mapping
