// A small, real Map over a hand-made VoxelGrid, for unit tests of the stages
// that read a map (belief, views, grasps). Rays march in quarter-voxel steps:
// simple and exact enough on hand-made grids; the mapping backends are the fast ones.
#pragma once

#include <bcse/roles/mapping.hpp>

#include <cmath>

namespace bcse::testing {

class GridMap : public Map {
 public:
  explicit GridMap(VoxelGrid g, std::optional<double> occupied_fraction = std::nullopt)
      : g_(std::move(g)), f_(occupied_fraction) {}

  /// A lattice of n cells of `voxel` metres from `origin`, every cell `fill`.
  static VoxelGrid make(Vec3 origin, double voxel, int nx, int ny, int nz, Cell fill) {
    VoxelGrid g;
    g.lattice = VoxelLattice{origin, voxel, nx, ny, nz};
    g.cells.assign(g.lattice.size(), fill);
    return g;
  }
  VoxelGrid& edit() { ++revision_; return g_; }

  Cell state(const Vec3& p) const override { return g_.at(p); }
  std::optional<double> tsdf(const Vec3& p) const override {
    const auto i = g_.lattice.locate(p);
    if (!i || g_.sdf.empty() || std::isnan(g_.sdf[*i])) return std::nullopt;
    return g_.sdf[*i];
  }
  bool has_signed_distance() const override { return !g_.sdf.empty(); }
  double voxel_size() const override { return g_.lattice.voxel; }
  OrientedBox3 bounds() const override { return g_.lattice.box(); }
  Ray cast(const Vec3& o, const Vec3& d, double max_range) const override {
    Ray r;
    const double step = g_.lattice.voxel / 4;
    const Vec3 u = d.normalized();
    for (double t = 0; t < max_range; t += step) {
      const Vec3 p = o + t * u;
      const auto i = g_.lattice.locate(p);
      if (!i) continue;
      const Cell c = g_.cells[*i];
      if (c == Cell::Occupied) { r.hit = t; return r; }
      if (c == Cell::Unknown) r.unknown_length += step;
    }
    return r;
  }
  DepthImage render_depth(const CameraIntrinsics& k, const Pose& T) const override {
    DepthImage img(k.width, k.height, 1, 0.f);
    for (int v = 0; v < k.height; ++v)
      for (int u = 0; u < k.width; ++u) {
        const Vec3 dc = k.unproject(u + 0.5, v + 0.5, 1.0);
        const auto r = cast(T.translation(), T.linear() * dc, k.max_depth * dc.norm());
        if (r.hit) img.at(u, v) = float(*r.hit / dc.norm());
      }
    return img;
  }
  VoxelGrid grid() const override { return g_; }
  SurfaceCloud surface() const override {
    SurfaceCloud s;
    for (std::size_t i = 0; i < g_.cells.size(); ++i)
      if (g_.cells[i] == Cell::Occupied) s.points.push_back(g_.lattice.center(std::int64_t(i)));
    return s;
  }
  std::optional<double> initial_occupied_fraction() const override { return f_; }
  std::uint64_t revision() const override { return revision_; }

 private:
  VoxelGrid g_;
  std::optional<double> f_;
  std::uint64_t revision_ = 1;
};

}  // namespace bcse::testing
