// For tests: a Map over a VoxelGrid filled from boxes of true geometry (the
// TSDF backend is separate): every cell observed, occupied inside a box, free
// elsewhere. A real Map implementation, only its source of truth differs.
#pragma once

#include <bcse/roles/mapping.hpp>

#include <cmath>

namespace bcse::robot_sim::testing {

class TrueGeometryMap final : public Map {
 public:
  TrueGeometryMap(const OrientedBox3& bounds, double voxel, const std::vector<OrientedBox3>& solids) {
    grid_.lattice.voxel = voxel;
    grid_.lattice.origin = bounds.center - 0.5 * bounds.extents;
    grid_.lattice.nx = int(std::ceil(bounds.extents.x() / voxel));
    grid_.lattice.ny = int(std::ceil(bounds.extents.y() / voxel));
    grid_.lattice.nz = int(std::ceil(bounds.extents.z() / voxel));
    grid_.cells.assign(grid_.lattice.size(), Cell::Free);
    for (std::size_t i = 0; i < grid_.cells.size(); ++i) {
      const Vec3 c = grid_.lattice.center(std::int64_t(i));
      for (const auto& s : solids) {
        OrientedBox3 grown = s;  // a cell touching the solid is occupied
        grown.extents.array() += voxel;
        if (grown.contains(c)) grid_.cells[i] = Cell::Occupied;
      }
    }
  }
  void set(const Vec3& p, Cell c) {
    if (auto i = grid_.lattice.locate(p)) grid_.cells[std::size_t(*i)] = c, ++revision_;
  }

  Cell state(const Vec3& p) const override { return grid_.at(p); }
  std::optional<double> tsdf(const Vec3&) const override { return std::nullopt; }
  bool has_signed_distance() const override { return false; }
  double voxel_size() const override { return grid_.lattice.voxel; }
  OrientedBox3 bounds() const override { return grid_.lattice.box(); }
  Ray cast(const Vec3& origin, const Vec3& direction, double max_range) const override {
    Ray r;
    const double step = 0.5 * grid_.lattice.voxel;
    for (double t = 0; t < max_range; t += step) {
      const Cell c = state(origin + t * direction.normalized());
      if (c == Cell::Occupied) {
        r.hit = t;
        return r;
      }
      if (c == Cell::Unknown) r.unknown_length += step;
    }
    return r;
  }
  DepthImage render_depth(const CameraIntrinsics& k, const Pose& T) const override {
    DepthImage d;
    d.width = k.width, d.height = k.height;
    d.data.assign(std::size_t(k.width) * k.height, 0.f);
    for (int v = 0; v < k.height; ++v)
      for (int u = 0; u < k.width; ++u) {
        const Vec3 ray = T.linear() * Vec3((u + 0.5 - k.cx) / k.fx, (v + 0.5 - k.cy) / k.fy, 1.0);
        const auto hit = cast(T.translation(), ray, 3.0);
        if (hit.hit) d.data[std::size_t(v) * k.width + u] = float(*hit.hit / ray.norm());
      }
    return d;
  }
  VoxelGrid grid() const override { return grid_; }
  SurfaceCloud surface() const override {
    SurfaceCloud s;
    for (std::size_t i = 0; i < grid_.cells.size(); ++i)
      if (grid_.cells[i] == Cell::Occupied) s.points.push_back(grid_.lattice.center(std::int64_t(i)));
    return s;
  }
  std::optional<double> initial_occupied_fraction() const override { return std::nullopt; }
  std::uint64_t revision() const override { return revision_; }

 private:
  VoxelGrid grid_;
  std::uint64_t revision_ = 1;
};

}  // namespace bcse::robot_sim::testing
