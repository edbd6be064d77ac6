// Nearest-neighbour distances between point sets on a hash grid: enough for the
// Chamfer checks of a reconstructed surface against a reference.
#pragma once

#include <bcse/types.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

namespace bcse::mapping {

class PointHash {
 public:
  PointHash(const std::vector<Vec3>& pts, double cell) : pts_(pts), cell_(cell) {
    for (std::size_t i = 0; i < pts.size(); ++i) grid_[key(cell_of(pts[i]))].push_back(static_cast<std::uint32_t>(i));
  }
  /// Distance to the nearest point, searched up to `rings` cells out (+inf if none).
  double nearest(const Vec3& p, int rings = 4) const {
    const Eigen::Vector3i c = cell_of(p);
    double best = std::numeric_limits<double>::infinity();
    for (int r = 0; r <= rings; ++r) {
      for (int dz = -r; dz <= r; ++dz)
        for (int dy = -r; dy <= r; ++dy)
          for (int dx = -r; dx <= r; ++dx) {
            if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != r) continue;
            auto it = grid_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
            if (it == grid_.end()) continue;
            for (auto i : it->second) best = std::min(best, (pts_[i] - p).norm());
          }
      if (best <= r * cell_) break;  // nothing farther out can be nearer
    }
    return best;
  }

 private:
  Eigen::Vector3i cell_of(const Vec3& p) const {
    return Eigen::Vector3i(int(std::floor(p.x() / cell_)), int(std::floor(p.y() / cell_)), int(std::floor(p.z() / cell_)));
  }
  static std::int64_t key(const Eigen::Vector3i& c) {
    return (std::int64_t(c.x() + (1 << 20)) << 42) | (std::int64_t(c.y() + (1 << 20)) << 21) | std::int64_t(c.z() + (1 << 20));
  }
  const std::vector<Vec3>& pts_;
  double cell_;
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> grid_;
};

/// Mean over `a` of the distance to the nearest point of `b`.
inline double mean_nearest(const std::vector<Vec3>& a, const PointHash& b) {
  double sum = 0;
  for (const auto& p : a) sum += b.nearest(p);
  return a.empty() ? 0.0 : sum / double(a.size());
}

}  // namespace bcse::mapping
