// Expected depth from the TSDF: every 4^3 block holding a surface is projected
// into a coarse image of distance ranges, then each pixel walks voxel by voxel
// from just before the nearest block its ray can meet.
#include "tsdf_kernel.hpp"
#include "tsdf_ray.hpp"
#include "tsdf_volume.hpp"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace bcse::mapping {

std::vector<TsdfVolume::RayRange> TsdfVolume::surface_ranges(const CameraIntrinsics& k, const Pose& T, int cells_x,
                                                             int cells_y) const {
  const std::size_t n_cells = static_cast<std::size_t>(cells_x) * cells_y;
  const Eigen::Matrix3d Rt = T.linear().transpose();
  const Vec3 c = T.translation();
  const double bs = lat_.voxel * kSub;
  const Vec3 hi_all = lat_.origin + lat_.voxel * Vec3(lat_.nx, lat_.ny, lat_.nz);
  constexpr std::uint8_t kSurface = kHasOccupied | kHasNegative;
  // Per thread, then merged: min and max are exact, so the result does not depend on the split.
  tbb::combinable<std::vector<RayRange>> parts([&] { return std::vector<RayRange>(n_cells); });
  const int nby = bn_[1], nbx = bn_[0];
  tbb::parallel_for(tbb::blocked_range<int>(0, bn_[2] * nby), [&](const tbb::blocked_range<int>& r) {
    std::vector<RayRange>& cells = parts.local();
    auto cover = [&](int cx0, int cx1, int cy0, int cy1, float tmin, float tmax) {
      for (int cy = cy0; cy <= cy1; ++cy)
        for (int cx = cx0; cx <= cx1; ++cx) {
          RayRange& rr = cells[static_cast<std::size_t>(cy) * cells_x + cx];
          rr.t_min = std::min(rr.t_min, tmin);
          rr.t_max = std::max(rr.t_max, tmax);
        }
    };
    for (int bzy = r.begin(); bzy != r.end(); ++bzy) {
      const int by = bzy % nby, bz = bzy / nby;
      for (int bxi = 0; bxi < nbx; ++bxi) {
        if (!(brick_[(static_cast<std::size_t>(bz) * nby + by) * nbx + bxi] & kSurface)) continue;
        for (int q = 0; q < 8; ++q) {
          const int sx = 2 * bxi + (q & 1), sy = 2 * by + ((q >> 1) & 1), sz = 2 * bz + (q >> 2);
          if (sx >= sn_[0] || sy >= sn_[1] || sz >= sn_[2]) continue;
          if (!(sub_[(static_cast<std::size_t>(sz) * sn_[1] + sy) * sn_[0] + sx] & kSurface)) continue;
          const Vec3 lo = lat_.origin + bs * Vec3(sx, sy, sz), hi = (lo + Vec3::Constant(bs)).cwiseMin(hi_all);
          // Any ray meets the block no nearer than the camera's distance to the box,
          // and no farther than its farthest corner.
          const double tmin = (c - c.cwiseMax(lo).cwiseMin(hi)).norm();
          double tmax = 0, umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
          bool behind = false;
          for (int e = 0; e < 8; ++e) {
            const Vec3 w((e & 1) ? hi.x() : lo.x(), (e & 2) ? hi.y() : lo.y(), (e & 4) ? hi.z() : lo.z());
            tmax = std::max(tmax, (w - c).norm());
            const Vec3 p = Rt * (w - c);
            if (p.z() <= 1e-9) {
              behind = true;
              continue;
            }
            const double iz = 1.0 / p.z();
            const double u = k.fx * p.x() * iz + k.cx, v = k.fy * p.y() * iz + k.cy;
            umin = std::min(umin, u), umax = std::max(umax, u), vmin = std::min(vmin, v), vmax = std::max(vmax, v);
          }
          // A block reaching behind the image plane may project anywhere.
          if (behind) {
            cover(0, cells_x - 1, 0, cells_y - 1, float(tmin), float(tmax));
            continue;
          }
          // Pixel u's ray passes through image coordinate u: it can meet the block only if umin <= u <= umax.
          if (umax < 0 || vmax < 0 || umin > k.width - 1 || vmin > k.height - 1) continue;
          const double cell = kCell;
          const int cx0 = std::max(0, int(std::floor(std::ceil(umin - 1e-6) / cell)));
          const int cx1 = std::min(cells_x - 1, int(std::floor((umax + 1e-6) / cell)));
          const int cy0 = std::max(0, int(std::floor(std::ceil(vmin - 1e-6) / cell)));
          const int cy1 = std::min(cells_y - 1, int(std::floor((vmax + 1e-6) / cell)));
          cover(cx0, cx1, cy0, cy1, float(tmin), float(tmax));
        }
      }
    }
  });
  std::vector<RayRange> out(n_cells);
  parts.combine_each([&](const std::vector<RayRange>& p) {
    for (std::size_t i = 0; i < n_cells; ++i) {
      out[i].t_min = std::min(out[i].t_min, p[i].t_min);
      out[i].t_max = std::max(out[i].t_max, p[i].t_max);
    }
  });
  return out;
}

std::optional<double> TsdfVolume::walk(const Vec3& o, const Vec3& dir, double t_begin, double t_end) const {
  const int n[3] = {lat_.nx, lat_.ny, lat_.nz};
  constexpr double inf = std::numeric_limits<double>::infinity();
  const std::int64_t stride[3] = {1, n[0], std::int64_t(n[0]) * n[1]};
  const std::int64_t sstride[3] = {1, sn_[0], std::int64_t(sn_[0]) * sn_[1]};
  RayStart r;
  if (!start_ray(lat_, o, dir, t_begin, t_end, r)) return std::nullopt;
  int* const i = r.i;
  const int* const step = r.step;
  const int* const up = r.up;
  const double t0 = r.t0, t1 = r.t1;
  auto face = [&](int a, int k) { return r.face(a, k); };
  double tmax[3];
  for (int a = 0; a < 3; ++a) tmax[a] = face(a, i[a] + up[a]);
  constexpr std::uint8_t kSurface = kHasOccupied | kHasNegative;
  std::int64_t j = lat_.index(i[0], i[1], i[2]);
  std::int64_t sb = (std::int64_t(i[2] / kSub) * sn_[1] + i[1] / kSub) * sn_[0] + i[0] / kSub;
  auto advance = [&](int a) {
    i[a] += step[a];
    j += step[a] * stride[a];
    tmax[a] = face(a, i[a] + up[a]);
  };
  // The last voxel seen: observed or not, its sdf and the midpoint of its segment.
  bool prev_seen = false;
  float prev_sdf = 0;
  double prev_t = 0;
  // Voxels of blocks without a surface cannot end the walk: only the last one before
  // a surface block is read, as the voxel its first voxel follows.
  std::int64_t skipped = -1;
  double skipped_t = 0;
  double t = t0;
  double t_seg = r.t_seg;  // advanced to each voxel's entry as the walk goes
  for (;;) {
    if (!(sub_[static_cast<std::size_t>(sb)] & kSurface)) {
      // Jump to where the ray leaves this block, crossing the same voxel faces in the
      // same order as a voxel-by-voxel walk (ties go to the higher axis, as below).
      int e = 0, ke[3] = {0, 0, 0};
      double te[3] = {inf, inf, inf};
      for (int b = 0; b < 3; ++b) {
        if (!step[b]) continue;
        ke[b] = (i[b] / kSub + up[b]) * kSub;
        te[b] = face(b, ke[b]);
        if (te[b] <= te[e]) e = b;
      }
      if (te[e] >= t1) return std::nullopt;
      double t_last = t_seg;  // entry into the block's last voxel
      for (int b = 0; b < 3; ++b)
        if (b != e)
          while (tmax[b] < te[e] || (b > e && tmax[b] == te[e])) t_last = std::max(t_last, tmax[b]), advance(b);
      while (i[e] + up[e] != ke[e]) t_last = std::max(t_last, tmax[e]), advance(e);
      skipped = j, skipped_t = 0.5 * (t_last + te[e]);
      t = t_seg = te[e];
      if (i[e] + step[e] < 0 || i[e] + step[e] >= n[e]) return std::nullopt;
      advance(e);
      sb = (std::int64_t(i[2] / kSub) * sn_[1] + i[1] / kSub) * sn_[0] + i[0] / kSub;
      continue;
    }
    const int a = tmax[0] < tmax[1] ? (tmax[0] < tmax[2] ? 0 : 2) : (tmax[1] < tmax[2] ? 1 : 2);
    const double tn = std::max(t, std::min(tmax[a], t1));
    const double tm = 0.5 * (t + tn);
    if (skipped >= 0) {
      prev_seen = state_[static_cast<std::size_t>(skipped)] != kStateUnknown;
      prev_sdf = prev_seen ? sdf_[static_cast<std::size_t>(skipped)] : 0.0f;
      prev_t = skipped_t;
      skipped = -1;
    }
    const auto ju = static_cast<std::size_t>(j);
    if (state_[ju] != kStateUnknown) {  // observed: every update sets a state
      const float sd = sdf_[ju];
      if (prev_seen && prev_sdf > 0 && sd <= 0) {
        return secant(o, dir, prev_t, tm, prev_sdf, sd);  // bracketed
      }
      // An occupied cell not reached from the positive side.
      if (!(prev_seen && prev_sdf > 0) && sd >= -band_ && sd <= band_) return t;
      prev_seen = true;
      prev_sdf = sd;
    } else {
      prev_seen = false;
    }
    prev_t = tm;
    if (tmax[a] >= t1) return std::nullopt;
    t = t_seg = tn;
    if (i[a] + step[a] < 0 || i[a] + step[a] >= n[a]) return std::nullopt;
    advance(a);
    // Entering the next block along a?
    if (i[a] % kSub == (step[a] > 0 ? 0 : kSub - 1)) sb += step[a] * sstride[a];
  }
}

double TsdfVolume::secant(const Vec3& o, const Vec3& dir, double prev_t, double tm, float prev_sdf, float sd) const {
  const double fa = field(o + dir * prev_t, prev_sdf);
  const double fb = field(o + dir * tm, sd);
  const double f = (fa > 0 && fb <= 0 && fa - fb > 0) ? fa / (fa - fb) : prev_sdf / double(prev_sdf - sd);
  return prev_t + f * (tm - prev_t);
}

TsdfVolume::SurfaceBits TsdfVolume::surface_bits() const {
  constexpr std::uint8_t kSurface = kHasOccupied | kHasNegative;
  SurfaceBits b;
  auto pack = [&](const std::vector<std::uint8_t>& in, std::vector<std::uint64_t>& out) {
    out.assign((in.size() + 63) / 64, 0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, out.size(), 256), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t w = r.begin(); w != r.end(); ++w) {
        std::uint64_t v = 0;
        const std::size_t n = std::min<std::size_t>(64, in.size() - 64 * w);
        for (std::size_t q = 0; q < n; ++q) v |= std::uint64_t((in[64 * w + q] & kSurface) != 0) << q;
        out[w] = v;
      }
    });
  };
  pack(sub_, b.sub_bits);
  pack(brick_, b.brick_bits);
  return b;
}

template <bool kFast>
DepthImage TsdfVolume::render(const CameraIntrinsics& k, const Pose& T) const {
  DepthImage out(k.width, k.height, 1, 0.0f);
  const int cells_x = (k.width + kCell - 1) / kCell, cells_y = (k.height + kCell - 1) / kCell;
  const std::vector<RayRange> cells = surface_ranges(k, T, cells_x, cells_y);
  const Eigen::Matrix3d R = T.linear();
  const Vec3 o = T.translation();
  // Starting half a voxel before the nearest surface block keeps the walk exact
  // (float rounding of the bounds aside, it starts outside every such block), and
  // ending half a voxel after the farthest corner lets it reach the last voxel.
  const double margin = 0.5 * lat_.voxel;
  const SurfaceBits bits = kFast ? surface_bits() : SurfaceBits{};
  tbb::parallel_for(tbb::blocked_range<int>(0, cells_y), [&](const tbb::blocked_range<int>& r) {
    for (int cy = r.begin(); cy != r.end(); ++cy)
      for (int cx = 0; cx < cells_x; ++cx) {
        const RayRange& rr = cells[static_cast<std::size_t>(cy) * cells_x + cx];
        if (!(rr.t_min <= rr.t_max)) continue;  // no surface block projects here
        const int v1 = std::min(k.height, (cy + 1) * kCell), u1 = std::min(k.width, (cx + 1) * kCell);
        for (int v = cy * kCell; v < v1; ++v)
          for (int u = cx * kCell; u < u1; ++u) {
            Vec3 dc((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
            dc.normalize();
            const double t0 = std::max(0.0, double(rr.t_min) - margin);
            const double t1 = std::min(k.max_depth / dc.z(), double(rr.t_max) + margin);
            if (!(t0 < t1)) continue;
            const auto t = kFast ? walk_fast(o, R * dc, t0, t1, bits) : walk(o, R * dc, t0, t1);
            if (t) out.at(u, v) = static_cast<float>(*t * dc.z());
          }
      }
  });
  return out;
}

DepthImage TsdfVolume::render_depth(const CameraIntrinsics& k, const Pose& T) const { return render<true>(k, T); }
DepthImage TsdfVolume::render_depth_reference(const CameraIntrinsics& k, const Pose& T) const {
  return render<false>(k, T);
}

}  // namespace bcse::mapping
