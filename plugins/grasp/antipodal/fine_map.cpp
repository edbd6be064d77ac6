#include "fine_map.hpp"

#include <algorithm>
#include <cmath>

namespace bcse::grasp {

FineMap::FineMap(const Vec3& centre, double size, double voxel, double truncation) : truncation_(truncation) {
  const int n = std::max(2, static_cast<int>(std::ceil(size / voxel)));
  lattice_.voxel = voxel;
  lattice_.nx = lattice_.ny = lattice_.nz = n;
  lattice_.origin = centre - Vec3::Constant(0.5 * n * voxel);
  sdf_.assign(lattice_.size(), 0.f);
  weight_.assign(lattice_.size(), 0.f);
  index_bricks();
}

void FineMap::index_bricks() {
  bricks_x_ = (lattice_.nx + kBrick - 1) / kBrick;
  bricks_y_ = (lattice_.ny + kBrick - 1) / kBrick;
  bricks_z_ = (lattice_.nz + kBrick - 1) / kBrick;
  hot_.assign(std::size_t(bricks_x_) * std::size_t(bricks_y_) * std::size_t(bricks_z_), 0);
  for (int z = 0; z < lattice_.nz; ++z)
    for (int y = 0; y < lattice_.ny; ++y)
      for (int x = 0; x < lattice_.nx; ++x) {
        const auto i = static_cast<std::size_t>(lattice_.index(x, y, z));
        if (weight_[i] > 0 && sdf_[i] <= 0)
          hot_[(std::size_t(z / kBrick) * std::size_t(bricks_y_) + std::size_t(y / kBrick)) * std::size_t(bricks_x_) +
               std::size_t(x / kBrick)] = 1;
      }
}

void FineMap::integrate(const RgbdFrame& f) {
  const CameraIntrinsics& k = f.intrinsics;
  if (f.depth.empty() || k.width <= 0) return;
  const Pose T_cam_base = f.T_base_camera.inverse();
  const Mat3 R = T_cam_base.linear();
  const Vec3 t = T_cam_base.translation();
  for (int z = 0; z < lattice_.nz; ++z)
    for (int y = 0; y < lattice_.ny; ++y) {
      const Vec3 row = R * lattice_.center(0, y, z) + t;
      const Vec3 step = R.col(0) * lattice_.voxel;
      for (int x = 0; x < lattice_.nx; ++x) {
        const Vec3 pc = row + x * step;
        if (pc.z() <= k.min_depth) continue;
        const double u = k.fx * pc.x() / pc.z() + k.cx, v = k.fy * pc.y() / pc.z() + k.cy;
        if (!k.contains(u, v)) continue;
        const float d = f.depth.at(static_cast<int>(u), static_cast<int>(v));
        if (!(d > k.min_depth) || d > k.max_depth) continue;
        // Distance along the viewing ray, not the optical axis.
        const double s = (d - pc.z()) * pc.norm() / pc.z();
        if (s < -truncation_) continue;
        const auto i = static_cast<std::size_t>(lattice_.index(x, y, z));
        const float w = weight_[i];
        sdf_[i] = (sdf_[i] * w + static_cast<float>(std::min(s, truncation_))) / (w + 1.f);
        weight_[i] = std::min(w + 1.f, 64.f);
      }
    }
  ++frames_;
  index_bricks();
}

std::optional<double> FineMap::sdf(const Vec3& p) const {
  const auto i = lattice_.locate(p);
  if (!i || weight_[static_cast<std::size_t>(*i)] <= 0) return std::nullopt;
  return sdf_[static_cast<std::size_t>(*i)];
}

std::optional<double> FineMap::sdf_smooth(const Vec3& p) const {
  const Vec3 g = (p - lattice_.origin) / lattice_.voxel - Vec3::Constant(0.5);
  const int x0 = static_cast<int>(std::floor(g.x())), y0 = static_cast<int>(std::floor(g.y())),
            z0 = static_cast<int>(std::floor(g.z()));
  if (!(x0 >= 0 && y0 >= 0 && z0 >= 0 && x0 + 1 < lattice_.nx && y0 + 1 < lattice_.ny && z0 + 1 < lattice_.nz))
    return std::nullopt;
  const double fx = g.x() - x0, fy = g.y() - y0, fz = g.z() - z0;
  double s = 0;
  for (int c = 0; c < 8; ++c) {
    const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
    const auto i = static_cast<std::size_t>(lattice_.index(x0 + dx, y0 + dy, z0 + dz));
    if (weight_[i] <= 0) return std::nullopt;
    s += (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy) * (dz ? fz : 1 - fz) * sdf_[i];
  }
  return s;
}

Cell FineMap::state(const Vec3& p) const {
  const auto i = lattice_.locate(p);
  return i ? state_at(static_cast<std::size_t>(*i)) : Cell::Unknown;
}

DepthImage FineMap::render_depth(const CameraIntrinsics& k, const Pose& T) const {
  DepthImage out(k.width, k.height, 1, 0.f);
  const OrientedBox3 box = lattice_.box();
  const Vec3 lo = box.center - 0.5 * box.extents, hi = box.center + 0.5 * box.extents;
  const Vec3 o = T.translation();
  const double step = 0.5 * lattice_.voxel;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const Vec3 rc = k.unproject(u + 0.5, v + 0.5, 1.0);
      const Vec3 d = (T.linear() * rc).normalized();
      // Slab test against the cube.
      double t0 = 0, t1 = k.max_depth * rc.norm();
      for (int a = 0; a < 3; ++a) {
        const double inv = 1.0 / (std::abs(d[a]) < 1e-12 ? 1e-12 : d[a]);
        double ta = (lo[a] - o[a]) * inv, tb = (hi[a] - o[a]) * inv;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
      }
      // The march at t = t0, t0 + step, ...: the first observed sign change from
      // positive to <= 0. A sample in a brick with no voxel at or behind a
      // surface cannot be that change's second sample, so such samples are
      // passed over (the same additions to t) and their values read only when
      // the next sample needs its predecessor's.
      const double per_sample = step / lattice_.voxel;  // voxels per sample along the ray
      std::optional<double> prev;
      bool prev_unread = false;  // prev is the sample at t_prev, not read yet
      double t_prev = t0;
      for (double t = t0; t <= t1; t += step) {
        const Vec3 g = (o + t * d - lattice_.origin) / lattice_.voxel;  // as lattice_.locate
        const double fx = std::floor(g.x()), fy = std::floor(g.y()), fz = std::floor(g.z());
        const bool inside = fx >= 0 && fy >= 0 && fz >= 0 && fx < lattice_.nx && fy < lattice_.ny && fz < lattice_.nz;
        const int bx = inside ? int(fx) / kBrick : 0, by = inside ? int(fy) / kBrick : 0, bz = inside ? int(fz) / kBrick : 0;
        if (inside && !hot_[(std::size_t(bz) * std::size_t(bricks_y_) + std::size_t(by)) * std::size_t(bricks_x_) + std::size_t(bx)]) {
          // Samples certainly still in this brick are passed over too: n samples
          // reach its nearest face less a margin far above any rounding, one spare.
          constexpr double kMargin = 1e-9;  // voxels
          double n = 1e9;
          for (int a = 0; a < 3; ++a) {
            const double v = d[a] * per_sample, lo = double((a == 0 ? bx : a == 1 ? by : bz) * kBrick);
            if (v > 0) n = std::min(n, (lo + kBrick - g[a] - kMargin) / v);
            if (v < 0) n = std::min(n, (g[a] - lo - kMargin) / -v);
          }
          prev_unread = true;
          t_prev = t;
          for (int k = int(std::floor(n)) - 1; k > 0 && t + step <= t1; --k) {
            t += step;
            t_prev = t;
          }
          continue;
        }
        if (prev_unread) prev = sdf(o + t_prev * d);
        prev_unread = false;
        const auto s = sdf(o + t * d);
        if (s && prev && *prev > 0 && *s <= 0) {
          const double tz = t_prev + step * (*prev / (*prev - *s));
          out.at(u, v) = static_cast<float>(tz / rc.norm());  // depth along the optical axis
          break;
        }
        prev = s;
        t_prev = t;
      }
    }
  return out;
}

}  // namespace bcse::grasp
