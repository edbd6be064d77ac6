#include "tsdf_volume.hpp"

#include "../common/dda.hpp"
#include "tsdf_kernel.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace bcse::mapping {
namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Which state codes (0..3) the m <= 8 states hold: bit c of the low nibble for the
// first four voxels, of the high nibble for the next four (a missing voxel adds none).
std::uint8_t segment_codes(const std::uint8_t* st, int m) {
  constexpr std::uint64_t kOnes = 0x0101010101010101ull;
  std::uint64_t v = 0;
  if (m == 8)
    std::memcpy(&v, st, 8);
  else
    for (int x = 0; x < m; ++x) v |= std::uint64_t(st[x]) << (8 * x);
  // Per byte, 1 << code (1, 2, 4 or 8), without a carry between bytes:
  // (1 + bit 0) times 4 where bit 1 is set.
  const std::uint64_t x = kOnes + (v & kOnes), hi = ((v >> 1) & kOnes) * 0xff;
  std::uint64_t r = (x + ((x * 3) & hi)) & (m == 8 ? ~0ull : (1ull << (8 * m)) - 1);
  r |= r >> 8;
  r |= r >> 16;  // bytes 0 and 4 now hold the codes of voxels 0-3 and 4-7
  return static_cast<std::uint8_t>((r & 0xf) | ((r >> 28) & 0xf0));
}

// Narrows [lo, hi] to the x where c0 + c1 x >= 0.
void keep_nonneg(double c0, double c1, double& lo, double& hi) {
  if (c1 > 0) {
    lo = std::max(lo, -c0 / c1);
  } else if (c1 < 0) {
    hi = std::min(hi, -c0 / c1);
  } else if (c0 < 0) {
    hi = -1;
    lo = 1;
  }
}
}  // namespace

TsdfVolume::TsdfVolume(const VoxelLattice& lattice, double truncation, double max_weight)
    : lat_(lattice),
      trunc_(static_cast<float>(truncation)),
      max_weight_(static_cast<float>(max_weight)),
      band_(static_cast<float>(lattice.voxel)) {
  if (lat_.nx <= 0 || lat_.ny <= 0 || lat_.nz <= 0) throw std::invalid_argument("TSDF volume has no voxels");
  if (!(truncation > lattice.voxel))
    throw std::invalid_argument("TSDF truncation " + std::to_string(truncation) + " m must exceed the voxel size " +
                                std::to_string(lattice.voxel) + " m, or no cell could ever be free");
  if (!(max_weight >= 1)) throw std::invalid_argument("TSDF max_weight must be at least 1");
  const std::size_t n = lat_.size();
  sdf_.assign(n, 0.0f);
  weight_.assign(n, 0.0f);
  state_.assign(n, static_cast<std::uint8_t>(Cell::Unknown));
  bn_[0] = (lat_.nx + kBrick - 1) / kBrick;
  bn_[1] = (lat_.ny + kBrick - 1) / kBrick;
  bn_[2] = (lat_.nz + kBrick - 1) / kBrick;
  brick_.assign(static_cast<std::size_t>(bn_[0]) * bn_[1] * bn_[2], kHasUnknown);
  for (int a = 0; a < 3; ++a) sn_[a] = ((a == 0 ? lat_.nx : a == 1 ? lat_.ny : lat_.nz) + kSub - 1) / kSub;
  sub_.assign(static_cast<std::size_t>(sn_[0]) * sn_[1] * sn_[2], kHasUnknown);
  // Every voxel unknown; rows and voxels past the lattice's edge hold no code.
  seg_codes_.assign(brick_.size() * kBrick * kBrick, 0);
  for (std::size_t bi = 0; bi < brick_.size(); ++bi) {
    const int bx = int(bi % std::size_t(bn_[0])), by = int(bi / std::size_t(bn_[0]) % std::size_t(bn_[1])),
              bz = int(bi / (std::size_t(bn_[0]) * std::size_t(bn_[1])));
    const int m = std::min(kBrick, lat_.nx - bx * kBrick);
    for (int dz = 0; dz < kBrick; ++dz)
      for (int dy = 0; dy < kBrick; ++dy)
        if (by * kBrick + dy < lat_.ny && bz * kBrick + dz < lat_.nz)
          seg_codes_[bi * kBrick * kBrick + std::size_t(dz * kBrick + dy)] = m > kSub ? 0x11 : 0x01;
  }
}

void TsdfVolume::integrate(const DepthImage& depth, const CameraIntrinsics& k, const Pose& T_base_camera,
                           const MaskImage* exclude) {
  if (depth.width != k.width || depth.height != k.height || depth.channels != 1 || depth.empty())
    throw std::invalid_argument("depth image is " + std::to_string(depth.width) + "x" + std::to_string(depth.height) +
                                "x" + std::to_string(depth.channels) + " but the intrinsics say " +
                                std::to_string(k.width) + "x" + std::to_string(k.height) + "x1");
  if (exclude && (exclude->width != depth.width || exclude->height != depth.height || exclude->channels != 1))
    throw std::invalid_argument("exclude mask is " + std::to_string(exclude->width) + "x" +
                                std::to_string(exclude->height) + ", the depth image " + std::to_string(depth.width) +
                                "x" + std::to_string(depth.height));
  // Depth with every dropped pixel set to 0, and its largest valid value.
  std::vector<float> d(depth.data.size());
  float dmax = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const float z = depth.data[i];
    const bool ok = z >= k.min_depth && z <= k.max_depth && std::isfinite(z) && z > 0 && !(exclude && exclude->data[i]);
    d[i] = ok ? z : 0.0f;
    dmax = ok ? std::max(dmax, z) : dmax;
  }
  if (dmax == 0) return;

  const Pose T_cb = T_base_camera.inverse();
  const Eigen::Matrix3d R = T_cb.linear();
  const Vec3 bx = R * Vec3(lat_.voxel, 0, 0);
  RowArgs base{};
  base.bx = float(bx.x()), base.by = float(bx.y()), base.bz = float(bx.z());
  base.fx = float(k.fx), base.fy = float(k.fy), base.cx = float(k.cx), base.cy = float(k.cy);
  base.width = k.width, base.height = k.height;
  base.depth = d.data();
  base.trunc = trunc_, base.max_weight = max_weight_, base.band = band_;
  const double zmin = 1e-3, zmax = dmax + trunc_;
  const double W = k.width, H = k.height;

  classify_bricks(d, k, T_cb, zmin);
  // Rows of bricks with nothing to update (most of a volume lies outside one frustum):
  // their voxel rows are passed over without solving for a span.
  std::vector<std::uint8_t> active(static_cast<std::size_t>(bn_[1]) * bn_[2], 0);
  for (std::size_t q = 0; q < active.size(); ++q)
    for (int b = 0; b < bn_[0] && !active[q]; ++b) active[q] = brick_class_[q * bn_[0] + b] != kBrickSkip;

  const int rows = lat_.ny * lat_.nz;
  tbb::parallel_for(tbb::blocked_range<int>(0, rows, 8), [&](const tbb::blocked_range<int>& r) {
    for (int row = r.begin(); row != r.end(); ++row) {
      const int y = row % lat_.ny, z = row / lat_.ny;
      if (!active[static_cast<std::size_t>(z / kBrick) * bn_[1] + y / kBrick]) continue;
      const Vec3 a = T_cb * lat_.center(0, y, z);
      // Every frustum constraint is linear in x along the row: solve for the span.
      double lo = 0, hi = lat_.nx - 1;
      keep_nonneg(a.z() - zmin, bx.z(), lo, hi);
      keep_nonneg(zmax - a.z(), -bx.z(), lo, hi);
      keep_nonneg(k.fx * a.x() + (k.cx + 0.5) * a.z(), k.fx * bx.x() + (k.cx + 0.5) * bx.z(), lo, hi);
      keep_nonneg((W - 0.5 - k.cx) * a.z() - k.fx * a.x(), (W - 0.5 - k.cx) * bx.z() - k.fx * bx.x(), lo, hi);
      keep_nonneg(k.fy * a.y() + (k.cy + 0.5) * a.z(), k.fy * bx.y() + (k.cy + 0.5) * bx.z(), lo, hi);
      keep_nonneg((H - 0.5 - k.cy) * a.z() - k.fy * a.y(), (H - 0.5 - k.cy) * bx.z() - k.fy * bx.y(), lo, hi);
      // A constraint almost parallel to the row gives a huge bound: compare before
      // converting (a double beyond int's range does not convert).
      if (!(lo <= hi)) lo = 1, hi = 0;
      const int x0 = static_cast<int>(std::ceil(lo)), x1 = static_cast<int>(std::floor(hi));
      if (x0 > x1) continue;
      RowArgs args = base;
      args.ax = float(a.x()), args.ay = float(a.y()), args.az = float(a.z());
      const std::size_t off = static_cast<std::size_t>(lat_.index(0, y, z));
      const std::size_t brick_row = (static_cast<std::size_t>(z / kBrick) * bn_[1] + y / kBrick) * bn_[0];
      const std::uint8_t* cls = brick_class_.data() + brick_row;
      const std::size_t seg = static_cast<std::size_t>((z % kBrick) * kBrick + y % kBrick);
      // Runs of bricks of one class, one kernel call each.
      for (int b = x0 / kBrick, b1 = x1 / kBrick; b <= b1;) {
        const std::uint8_t c = cls[b];
        int e = b;
        while (e + 1 <= b1 && cls[e + 1] == c) ++e;
        if (c != kBrickSkip) {
          const int s0 = std::max(x0, b * kBrick), s1 = std::min(x1, e * kBrick + kBrick - 1);
          // The next row (y + 1) mostly needs the same span: start fetching it while this one computes.
          if (y + 1 < lat_.ny)
            for (int x = s0; x <= s1 + 15; x += 16) {
              __builtin_prefetch(sdf_.data() + off + lat_.nx + std::min(x, s1), 1);
              __builtin_prefetch(weight_.data() + off + lat_.nx + std::min(x, s1), 1);
            }
          if (c == kBrickFree)
            integrate_free_row(args, s0, s1, sdf_.data() + off, weight_.data() + off, state_.data() + off);
          else
            integrate_row(args, s0, s1, sdf_.data() + off, weight_.data() + off, state_.data() + off);
          // The codes of the segments while they are in cache: the summaries then read one byte per row.
          for (int q = b; q <= e; ++q)
            seg_codes_[(brick_row + q) * kBrick * kBrick + seg] =
                segment_codes(state_.data() + off + q * kBrick, std::min(kBrick, lat_.nx - q * kBrick));
        }
        b = e + 1;
      }
    }
  });
  summarise_bricks();
}

void TsdfVolume::classify_bricks(const std::vector<float>& d, const CameraIntrinsics& k, const Pose& T_cb,
                                 double zmin) {
  // Depth bounds per 8x8 pixel tile (0 counts: a dropped pixel is never free space).
  constexpr int kT = 8;
  const int W = k.width, H = k.height, tw = (W + kT - 1) / kT, th = (H + kT - 1) / kT;
  tile_min_.assign(static_cast<std::size_t>(tw) * th, std::numeric_limits<float>::infinity());
  tile_max_.assign(tile_min_.size(), 0.0f);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const std::size_t t = static_cast<std::size_t>(v / kT) * tw + u / kT;
      const float z = d[static_cast<std::size_t>(v) * W + u];
      tile_min_[t] = std::min(tile_min_[t], z);
      tile_max_[t] = std::max(tile_max_[t], z);
    }
  brick_class_.resize(brick_.size());
  const double eps = 1e-4;  // float rounding of the kernel's camera z
  const int nby = bn_[1], nbx = bn_[0];
  // Voxel centre (x, y, z) in the camera frame, as c0 + x ex + y ey + z ez.
  const Vec3 c0 = T_cb * lat_.center(0, 0, 0);
  const Vec3 ex = T_cb.linear() * Vec3(lat_.voxel, 0, 0), ey = T_cb.linear() * Vec3(0, lat_.voxel, 0),
             ez = T_cb.linear() * Vec3(0, 0, lat_.voxel);
  tbb::parallel_for(tbb::blocked_range<int>(0, bn_[2] * nby), [&](const tbb::blocked_range<int>& r) {
    for (int bzy = r.begin(); bzy != r.end(); ++bzy) {
      const int by = bzy % nby, bz = bzy / nby;
      for (int bxi = 0; bxi < nbx; ++bxi) {
        // The box of the brick's voxel centres, seen from the camera.
        const int lo[3] = {bxi * kBrick, by * kBrick, bz * kBrick};
        const int hi[3] = {std::min(lat_.nx, lo[0] + kBrick) - 1, std::min(lat_.ny, lo[1] + kBrick) - 1,
                           std::min(lat_.nz, lo[2] + kBrick) - 1};
        double zlo = 1e300, zhi = -1e300, ulo = 1e300, uhi = -1e300, vlo = 1e300, vhi = -1e300;
        for (int q = 0; q < 8; ++q) {
          const Vec3 p = c0 + ex * ((q & 1) ? hi[0] : lo[0]) + ey * ((q & 2) ? hi[1] : lo[1]) + ez * ((q & 4) ? hi[2] : lo[2]);
          zlo = std::min(zlo, p.z()), zhi = std::max(zhi, p.z());
          if (p.z() > 0) {
            const double iz = 1.0 / p.z(), u = k.fx * p.x() * iz + k.cx, v = k.fy * p.y() * iz + k.cy;
            ulo = std::min(ulo, u), uhi = std::max(uhi, u), vlo = std::min(vlo, v), vhi = std::max(vhi, v);
          }
        }
        std::uint8_t c = kBrickMixed;
        if (zhi < zmin - eps) c = kBrickSkip;  // wholly behind the camera: no row span reaches it
        if (zlo > zmin) {
          // Pixels the voxel centres can round to (one more each side for float rounding), in the image.
          const int u0 = std::clamp(int(std::floor(ulo + 0.5)) - 1, 0, W - 1), u1 = std::clamp(int(std::floor(uhi + 0.5)) + 1, 0, W - 1);
          const int v0 = std::clamp(int(std::floor(vlo + 0.5)) - 1, 0, H - 1), v1 = std::clamp(int(std::floor(vhi + 0.5)) + 1, 0, H - 1);
          float dmin = std::numeric_limits<float>::infinity(), dmax = 0;
          // Wholly beside the image (a pixel more for float rounding): no row span reaches it.
          const bool beside = uhi < -1.5 || vhi < -1.5 || ulo > W + 0.5 || vlo > H + 0.5;
          for (int tv = v0 / kT; tv <= v1 / kT && !beside; ++tv)
            for (int tu = u0 / kT; tu <= u1 / kT; ++tu) {
              dmin = std::min(dmin, tile_min_[static_cast<std::size_t>(tv) * tw + tu]);
              dmax = std::max(dmax, tile_max_[static_cast<std::size_t>(tv) * tw + tu]);
            }
          if (beside || dmax < zlo - trunc_ - eps)
            c = kBrickSkip;  // behind every surface it projects onto, or no depth there
          else if (dmin > zhi + trunc_ + eps)
            c = kBrickFree;  // in front of every surface by more than the truncation
        }
        brick_class_[(static_cast<std::size_t>(bz) * nby + by) * nbx + bxi] = c;
      }
    }
  });
}

void TsdfVolume::summarise_bricks() {
  const std::size_t n = brick_.size();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t bi = r.begin(); bi != r.end(); ++bi) {
      if (brick_class_[bi] == kBrickSkip) continue;  // unchanged
      const std::uint8_t* c = seg_codes_.data() + bi * kBrick * kBrick;
      unsigned sub[8] = {0, 0, 0, 0, 0, 0, 0, 0};  // the brick's 2 x 2 x 2 blocks
      for (int zy = 0; zy < kBrick * kBrick; ++zy) {
        const int q = ((zy / kBrick) / kSub) * 4 + ((zy % kBrick) / kSub) * 2;
        sub[q] |= c[zy] & 0xfu;
        sub[q + 1] |= c[zy] >> 4;
      }
      const int bxi = int(bi % std::size_t(bn_[0])), by = int(bi / std::size_t(bn_[0]) % std::size_t(bn_[1])),
                bz = int(bi / (std::size_t(bn_[0]) * std::size_t(bn_[1])));
      unsigned bits = 0;
      for (int q = 0; q < 8; ++q) {
        const int sx = 2 * bxi + (q & 1), sy = 2 * by + ((q >> 1) & 1), sz = 2 * bz + (q >> 2);
        if (sx < sn_[0] && sy < sn_[1] && sz < sn_[2]) {
          sub_[(static_cast<std::size_t>(sz) * sn_[1] + sy) * sn_[0] + sx] = static_cast<std::uint8_t>(sub[q]);
          bits |= sub[q];
        }
      }
      brick_[bi] = static_cast<std::uint8_t>(bits);
    }
  });
}

std::optional<double> TsdfVolume::sdf_at(const Vec3& p) const {
  const auto i = lat_.locate(p);
  if (!i || weight_[*i] <= 0) return std::nullopt;
  const Vec3 g = (p - lat_.origin) / lat_.voxel - Vec3::Constant(0.5);
  const int x0 = int(std::floor(g.x())), y0 = int(std::floor(g.y())), z0 = int(std::floor(g.z()));
  if (x0 < 0 || y0 < 0 || z0 < 0 || x0 + 1 >= lat_.nx || y0 + 1 >= lat_.ny || z0 + 1 >= lat_.nz) return sdf_[*i];
  const double fx = g.x() - x0, fy = g.y() - y0, fz = g.z() - z0;
  double acc = 0;
  for (int c = 0; c < 8; ++c) {
    const int dx = c & 1, dy = (c >> 1) & 1, dz = c >> 2;
    const auto j = static_cast<std::size_t>(lat_.index(x0 + dx, y0 + dy, z0 + dz));
    if (weight_[j] <= 0) return sdf_[*i];
    acc += (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy) * (dz ? fz : 1 - fz) * sdf_[j];
  }
  return acc;
}

double TsdfVolume::field(const Vec3& p, double fallback) const {
  // sdf_at without its divisions and optionals: trilinear where all 8 neighbours are observed.
  const int n[3] = {lat_.nx, lat_.ny, lat_.nz};
  const Vec3 g = (p - lat_.origin) * (1.0 / lat_.voxel) - Vec3::Constant(0.5);
  const int x0 = int(std::floor(g.x())), y0 = int(std::floor(g.y())), z0 = int(std::floor(g.z()));
  if (x0 < 0 || y0 < 0 || z0 < 0 || x0 + 1 >= n[0] || y0 + 1 >= n[1] || z0 + 1 >= n[2]) return sdf_at(p).value_or(fallback);
  const double fx = g.x() - x0, fy = g.y() - y0, fz = g.z() - z0;
  const std::size_t j0 = static_cast<std::size_t>(lat_.index(x0, y0, z0));
  const std::size_t sy = static_cast<std::size_t>(n[0]), sz = sy * static_cast<std::size_t>(n[1]);
  const std::size_t j[8] = {j0, j0 + 1, j0 + sy, j0 + sy + 1, j0 + sz, j0 + sz + 1, j0 + sz + sy, j0 + sz + sy + 1};
  double acc = 0;
  for (int c = 0; c < 8; ++c) {
    if (state_[j[c]] == kStateUnknown) return sdf_at(p).value_or(fallback);  // unobserved (weight 0)
    const int dx = c & 1, dy = (c >> 1) & 1, dz = c >> 2;
    acc += (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy) * (dz ? fz : 1 - fz) * sdf_[j[c]];
  }
  return acc;
}

Map::Ray TsdfVolume::cast(const Vec3& o, const Vec3& dir, double max_range) const {
  Map::Ray out;
  const double s = lat_.voxel, bs = s * kBrick;
  const int n[3] = {lat_.nx, lat_.ny, lat_.nz};
  traverse(o, dir, lat_.origin, bs, bn_, 0.0, max_range, [&](int bx, int by, int bz, double tb0, double tb1) {
    const std::uint8_t bits = brick_[(static_cast<std::size_t>(bz) * bn_[1] + by) * bn_[0] + bx];
    if (bits == kHasFree) return true;
    if (!(bits & (kHasFree | kHasOccupied))) {  // unknown or behind surfaces: all unknown
      out.unknown_length += tb1 - tb0;
      return true;
    }
    const int base[3] = {bx * kBrick, by * kBrick, bz * kBrick};
    const int m[3] = {std::min(kBrick, n[0] - base[0]), std::min(kBrick, n[1] - base[1]), std::min(kBrick, n[2] - base[2])};
    const Vec3 sub = lat_.origin + s * Vec3(base[0], base[1], base[2]);
    return traverse(o, dir, sub, s, m, tb0, tb1, [&](int x, int y, int z, double t0, double t1) {
      const Cell st = state(lat_.index(base[0] + x, base[1] + y, base[2] + z));
      if (st == Cell::Occupied) {
        out.hit = t0;
        return false;
      }
      if (st == Cell::Unknown) out.unknown_length += t1 - t0;
      return true;
    });
  });
  return out;
}

std::optional<double> TsdfVolume::surface_distance(const Vec3& o, const Vec3& dir, double max_range) const {
  return walk(o, dir, 0.0, max_range);
}

SurfaceCloud TsdfVolume::surface(double min_weight) const {
  const float wmin = static_cast<float>(std::max(min_weight, 1e-6));
  const int nx = lat_.nx, ny = lat_.ny, nz = lat_.nz;
  const std::int64_t sx = 1, sy = nx, sz = static_cast<std::int64_t>(nx) * ny;
  // Central (or one-sided) differences over observed neighbours.
  auto grad = [&](int x, int y, int z) {
    Vec3 g;
    const int c[3] = {x, y, z}, lim[3] = {nx, ny, nz};
    const std::int64_t st[3] = {sx, sy, sz};
    const std::int64_t i = lat_.index(x, y, z);
    for (int a = 0; a < 3; ++a) {
      const bool lo = c[a] > 0 && weight_[i - st[a]] > 0, hi = c[a] + 1 < lim[a] && weight_[i + st[a]] > 0;
      const double f_lo = lo ? sdf_[i - st[a]] : sdf_[i], f_hi = hi ? sdf_[i + st[a]] : sdf_[i];
      const int span = int(lo) + int(hi);
      g[a] = span ? (f_hi - f_lo) / (span * lat_.voxel) : 0.0;
    }
    return g;
  };
  std::vector<SurfaceCloud> parts(static_cast<std::size_t>(nz));
  tbb::parallel_for(0, nz, [&](int z) {
    SurfaceCloud& part = parts[static_cast<std::size_t>(z)];
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const std::int64_t i = lat_.index(x, y, z);
        if (weight_[i] < wmin) continue;
        const float f0 = sdf_[i];
        const int c[3] = {x, y, z}, lim[3] = {nx, ny, nz};
        const std::int64_t st[3] = {sx, sy, sz};
        for (int a = 0; a < 3; ++a) {
          if (c[a] + 1 >= lim[a]) continue;
          const std::int64_t j = i + st[a];
          if (weight_[j] < wmin) continue;
          const float f1 = sdf_[j];
          if (!(f0 * f1 < 0)) continue;
          const double f = f0 / double(f0 - f1);
          Vec3 p = lat_.center(x, y, z);
          p[a] += f * lat_.voxel;
          int cn[3] = {x, y, z};
          cn[a] += 1;
          Vec3 g = (1 - f) * grad(x, y, z) + f * grad(cn[0], cn[1], cn[2]);
          const double len = g.norm();
          part.points.push_back(p);
          part.normals.push_back(len > 0 ? Vec3(g / len) : Vec3::Zero());
        }
      }
  });
  SurfaceCloud out;
  std::size_t total = 0;
  for (const auto& p : parts) total += p.points.size();
  out.points.reserve(total);
  out.normals.reserve(total);
  for (auto& p : parts) {
    out.points.insert(out.points.end(), p.points.begin(), p.points.end());
    out.normals.insert(out.normals.end(), p.normals.begin(), p.normals.end());
  }
  return out;
}

VoxelGrid TsdfVolume::grid() const {
  VoxelGrid g;
  g.lattice = lat_;
  g.cells.resize(state_.size());
  g.sdf.resize(state_.size());
  for (std::size_t i = 0; i < state_.size(); ++i) {
    g.cells[i] = state(static_cast<std::int64_t>(i));
    g.sdf[i] = weight_[i] > 0 ? sdf_[i] : kNaN;
  }
  return g;
}

std::array<std::size_t, 3> TsdfVolume::count_states() const {
  std::array<std::size_t, 4> c{0, 0, 0, 0};
  count_codes(state_.data(), state_.size(), c.data());
  return {c[0] + c[3], c[1], c[2]};
}

}  // namespace bcse::mapping
