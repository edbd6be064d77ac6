#include "mesh_simplify.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>

namespace bcse::world::detail {

namespace {

// One clustering pass on cubic cells of edge `cell` from the bounds' low corner.
TriangleMesh cluster(const TriangleMesh& m, const Eigen::AlignedBox3f& box, double cell) {
  const Eigen::Vector3f lo = box.min();
  const auto cells = ((box.sizes().cast<double>() / cell).array().floor() + 1).cast<std::int64_t>().eval();
  std::unordered_map<std::int64_t, int> cluster_of_cell;
  cluster_of_cell.reserve(m.vertices.size() / 4 + 16);
  std::vector<int> cluster_of_vertex(m.vertices.size());
  std::vector<Eigen::Vector3d> sum;
  std::vector<int> count;
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const Eigen::Vector3d v = m.vertices[i].cast<double>();
    std::int64_t key = 0;
    for (int a = 0; a < 3; ++a) {
      const double f = std::clamp((v[a] - lo[a]) / cell, 0.0, static_cast<double>(cells[a] - 1));  // NaN-safe cast below
      const auto c = static_cast<std::int64_t>(f == f ? f : 0.0);
      key = key * cells[a] + c;
    }
    auto [it, added] = cluster_of_cell.try_emplace(key, static_cast<int>(sum.size()));
    if (added) sum.emplace_back(Eigen::Vector3d::Zero()), count.push_back(0);
    sum[it->second] += v;
    ++count[it->second];
    cluster_of_vertex[i] = it->second;
  }
  TriangleMesh out;
  out.vertices.reserve(sum.size());
  for (std::size_t c = 0; c < sum.size(); ++c) out.vertices.push_back((sum[c] / count[c]).cast<float>());
  std::unordered_set<std::uint64_t> seen;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3i c(cluster_of_vertex[t.x()], cluster_of_vertex[t.y()], cluster_of_vertex[t.z()]);
    if (c.x() == c.y() || c.y() == c.z() || c.x() == c.z()) continue;
    // The same three clusters (in any order) once: two faces of a thin wall collapse onto each other.
    std::array<std::uint64_t, 3> s{std::uint64_t(c.x()), std::uint64_t(c.y()), std::uint64_t(c.z())};
    std::sort(s.begin(), s.end());
    if (!seen.insert((s[0] << 42) | (s[1] << 21) | s[2]).second) continue;
    out.triangles.push_back(c);
  }
  // Drop clusters no triangle uses, so hulls see only surface points.
  std::vector<int> used(out.vertices.size(), -1);
  TriangleMesh packed;
  for (auto& t : out.triangles)
    for (int k = 0; k < 3; ++k) {
      int& u = used[t[k]];
      if (u < 0) u = static_cast<int>(packed.vertices.size()), packed.vertices.push_back(out.vertices[t[k]]);
      t[k] = u;
    }
  packed.triangles = std::move(out.triangles);
  return packed;
}

}  // namespace

Simplified cluster_vertices(const TriangleMesh& mesh, std::size_t max_triangles) {
  if (mesh.triangles.size() <= max_triangles || mesh.vertices.empty()) return {mesh, 0};
  Eigen::AlignedBox3f box;
  for (const auto& v : mesh.vertices) box.extend(v);
  if (!box.sizes().allFinite()) return {mesh, 0};  // the mesh loader refuses such files; code may not
  const double side = std::max(1e-6, static_cast<double>(box.sizes().maxCoeff()));
  // A closed surface over a grid of n cells per side crosses about 6 n^2 cells
  // (a box), two triangles each: start there, then grow the cell by 25 % a pass.
  // At most 120 cells a side: cluster ids stay below 2^21, the width of the dedup key.
  double n = std::clamp(std::sqrt(static_cast<double>(max_triangles) / 12.0), 1.0, 120.0);
  for (;;) {
    const double cell = side / n;
    TriangleMesh out = cluster(mesh, box, cell);
    if (out.triangles.size() <= max_triangles || n <= 1.0) {
      if (out.triangles.size() < 4 || out.vertices.size() < 4) {
        // Collapsed to (almost) nothing, e.g. a flat sheet: its box's 12 triangles stand in.
        TriangleMesh b;
        for (int i = 0; i < 8; ++i) b.vertices.push_back(box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(i)));
        // Corners: bit 0 x, bit 1 y, bit 2 z.
        const int f[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                              {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
        for (const auto& t : f) b.triangles.emplace_back(t[0], t[1], t[2]);
        return {b, cell};
      }
      return {std::move(out), cell};
    }
    n = std::max(1.0, n / 1.25);
  }
}

}  // namespace bcse::world::detail
