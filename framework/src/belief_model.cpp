// The belief's observation model, shared by the update (Eq. 6) and the view
// scorer's look-ahead (Eq. 5): one classification of what a view says about a
// hypothesis, one set of likelihood factors.
#include "bcse/roles/belief.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace bcse {

double Belief::mass_in(const OrientedBox3& box) const {
  double m = 0;
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (box.contains(point(i))) m += weights[i];
  return m;
}

std::vector<std::int64_t> admissible_cells(const VoxelGrid& grid, double support_height) {
  const VoxelLattice& L = grid.lattice;
  if (grid.cells.size() != L.size()) throw std::invalid_argument("admissible_cells: grid cells do not match its lattice");
  std::vector<std::int64_t> out;
  for (int z = 0; z < L.nz; ++z) {
    if (L.origin.z() + (z + 0.5) * L.voxel < support_height) continue;
    for (int y = 0; y < L.ny; ++y)
      for (int x = 0; x < L.nx; ++x) {
        const std::int64_t i = L.index(x, y, z);
        if (grid.cells[static_cast<std::size_t>(i)] == Cell::Unknown) out.push_back(i);
      }
  }
  return out;
}

Belief make_belief(const VoxelLattice& lattice, std::vector<std::int64_t> cells, std::vector<double> weights,
                   const ObservationModel& model) {
  if (cells.empty()) throw std::runtime_error("the admissible workspace is empty: the map has no unknown cells to search");
  if (cells.size() != weights.size()) throw std::invalid_argument("make_belief: cells and weights differ in size");
  double total = 0;
  for (double w : weights) {
    if (!(w >= 0) || !std::isfinite(w)) throw std::invalid_argument("make_belief: weights must be finite and >= 0");
    total += w;
  }
  if (!(total > 0)) throw std::invalid_argument("make_belief: weights sum to zero");
  Belief b;
  b.lattice = lattice;
  b.model = model;
  b.slot.assign(lattice.size(), -1);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i] < 0 || static_cast<std::size_t>(cells[i]) >= lattice.size())
      throw std::invalid_argument("make_belief: cell index outside the lattice");
    b.slot[static_cast<std::size_t>(cells[i])] = static_cast<std::int32_t>(i);
    weights[i] /= total;
  }
  b.cells = std::move(cells);
  b.weights = std::move(weights);
  b.cleared.assign(b.cells.size(), 0);
  return b;
}

namespace {
Evidence classify_camera(const Vec3& p, const RgbdFrame& f, double tol) {
  const CameraIntrinsics& k = f.intrinsics;
  if (p.z() < k.min_depth || p.z() > k.max_depth) return Evidence::None;
  const auto px = k.project(p);
  if (!px || !k.contains(px->x(), px->y()) || f.depth.empty()) return Evidence::None;
  const int u = std::min(static_cast<int>(px->x() * f.depth.width / k.width), f.depth.width - 1);
  const int v = std::min(static_cast<int>(px->y() * f.depth.height / k.height), f.depth.height - 1);
  const double d = f.depth.at(u, v);
  if (!(d > 0) || !std::isfinite(d)) return Evidence::None;  // no valid geometric evidence
  if (p.z() < d - tol) return Evidence::Free;
  if (p.z() <= d + tol) return Evidence::Surface;
  return Evidence::Occluded;
}
}  // namespace

Evidence classify(const Vec3& x_base, const RgbdFrame& f, double tol) {
  return classify_camera(f.T_base_camera.inverse() * x_base, f, tol);
}

void apply_observation(Belief& b, const RgbdFrame& frame, bool missed) {
  const ObservationModel& m = b.model;
  const Pose T_cam_base = frame.T_base_camera.inverse();
  double total = 0;
  for (std::size_t i = 0; i < b.cells.size(); ++i) {
    const Evidence e = classify_camera(T_cam_base * b.point(i), frame, m.depth_tolerance);
    double L = depth_likelihood(e, m);
    if (missed) L *= miss_likelihood(visible(e) ? 1.0 : 0.0, m);
    b.weights[i] *= L;
    if (e == Evidence::Free) b.cleared[i] = 1;
    total += b.weights[i];
  }
  if (!(total > 0)) throw std::runtime_error("belief update: all mass vanished (likelihoods must stay in (0,1])");
  for (double& w : b.weights) w /= total;
  ++b.updates;
}

namespace {

/// Entry and exit range of a ray through the lattice's box; false when it misses.
bool clip(const VoxelLattice& L, const Vec3& o, const Vec3& d, double& t0, double& t1) {
  const Vec3 hi = L.origin + L.voxel * Vec3(L.nx, L.ny, L.nz);
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < L.origin[a] || o[a] > hi[a]) return false;
      continue;
    }
    double ta = (L.origin[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 < t1;
}

}  // namespace

LookAheadField lookahead_field(const Belief& b, const LookAhead& opt) {
  const ObservationModel& m = b.model;
  LookAheadField f;
  f.lattice = b.lattice;
  f.kappa = m.kappa;
  double uniform = 0;
  if (!opt.belief_weights) {
    std::size_t open = 0;
    for (auto c : b.cleared) open += c == 0;
    uniform = open ? 1.0 / double(open) : 0.0;
  }
  // Per-cell gain w [1 - L^-]; the factor depends only on what the ray meets there.
  const double gain_free = 1.0 - negative_likelihood(Evidence::Free, m);
  const double gain_surface = 1.0 - negative_likelihood(Evidence::Surface, m);
  f.surface_factor = float(gain_surface / gain_free);
  f.density.assign(b.lattice.size(), 0.f);
  const double scale = gain_free / b.cell_volume();
  for (std::size_t i = 0; i < b.cells.size(); ++i) {
    const double w = opt.belief_weights ? b.weights[i] : (b.cleared[i] ? 0.0 : uniform);
    f.density[static_cast<std::size_t>(b.cells[i])] = float(w * scale);
  }
  return f;
}

double lookahead_score(const Belief& b, const VoxelGrid& grid, const CameraIntrinsics& k, const Pose& T,
                       const LookAhead& opt) {
  return lookahead_score(lookahead_field(b, opt), grid, k, T, opt);
}

double lookahead_score(const LookAheadField& field, const VoxelGrid& grid, const CameraIntrinsics& k, const Pose& T,
                       const LookAhead& opt) {
  const VoxelLattice& L = grid.lattice;
  const VoxelLattice& B = field.lattice;
  if (L.nx != B.nx || L.ny != B.ny || L.nz != B.nz || L.voxel != B.voxel || !L.origin.isApprox(B.origin, 1e-9))
    throw std::invalid_argument("lookahead_score: the map's lattice differs from the belief's");
  if (k.width <= 0 || k.height <= 0 || k.fx <= 0 || k.fy <= 0) throw std::invalid_argument("lookahead_score: bad intrinsics");
  const float* dens = field.density.data();
  const Cell* cells = grid.cells.data();
  const bool attenuate = opt.sigma_t > 0;
  const float sigma = float(opt.sigma_t), kappa = float(field.kappa), surface = field.surface_factor;

  const int nx = std::max(1, opt.rays_x);
  const int ny = std::max(1, static_cast<int>(std::lround(double(nx) * k.height / k.width)));
  const double su = double(k.width) / nx, sv = double(k.height) / ny;
  const double pixel_solid = su * sv / (k.fx * k.fy);  // frustum cross-section per z^2
  const Mat3 R = T.linear();
  const Vec3 o = T.translation();
  const double vox = L.voxel;
  const int n[3] = {L.nx, L.ny, L.nz};
  const std::int64_t stride[3] = {1, L.nx, static_cast<std::int64_t>(L.nx) * L.ny};
  double score = 0;

  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec3 dc = Vec3(((i + 0.5) * su - k.cx) / k.fx, ((j + 0.5) * sv - k.cy) / k.fy, 1.0).normalized();
      const double cos_t = dc.z();
      const Vec3 d = R * dc;
      double t0 = k.min_depth / cos_t, t1 = k.max_depth / cos_t;
      if (!clip(L, o, d, t0, t1)) continue;
      // Amanatides-Woo traversal from t0.
      const Vec3 g = (o + (t0 + 1e-9) * d - L.origin) / vox;
      int c[3] = {std::clamp(int(std::floor(g.x())), 0, L.nx - 1), std::clamp(int(std::floor(g.y())), 0, L.ny - 1),
                  std::clamp(int(std::floor(g.z())), 0, L.nz - 1)};
      int step[3];
      double t_max[3], t_delta[3];
      for (int a = 0; a < 3; ++a) {
        if (d[a] > 1e-12) {
          step[a] = 1;
          t_delta[a] = vox / d[a];
          t_max[a] = (L.origin[a] + (c[a] + 1) * vox - o[a]) / d[a];
        } else if (d[a] < -1e-12) {
          step[a] = -1;
          t_delta[a] = -vox / d[a];
          t_max[a] = (L.origin[a] + c[a] * vox - o[a]) / d[a];
        } else {
          step[a] = 0;
          t_delta[a] = t_max[a] = std::numeric_limits<double>::infinity();
        }
      }
      std::int64_t idx = L.index(c[0], c[1], c[2]);
      double t = t0;
      float du = 0, ray_score = 0;
      while (t < t1) {
        const int a = t_max[0] < t_max[1] ? (t_max[0] < t_max[2] ? 0 : 2) : (t_max[1] < t_max[2] ? 1 : 2);
        const double te = std::min(t_max[a], t1);
        const float seg = float(te - t);
        const Cell cell = cells[idx];
        const float w = dens[idx];
        if (w > 0) {
          const float tm = float(0.5 * (t + te));
          // Transmittance at the middle of the step: unknown space before it, and half of its own.
          const float du_mid = du + (cell == Cell::Unknown ? 0.5f * seg : 0.f);
          const float Tr = attenuate ? kappa + (1 - kappa) * std::exp(-sigma * du_mid) : 1.f;
          ray_score += w * (cell == Cell::Occupied ? surface : 1.f) * Tr * tm * tm * seg;
        }
        if (cell == Cell::Occupied) break;  // the observed surface ends the ray
        if (cell == Cell::Unknown) du += seg;
        t = te;
        c[a] += step[a];
        if (c[a] < 0 || c[a] >= n[a]) break;
        idx += step[a] * stride[a];
        t_max[a] += t_delta[a];
      }
      score += double(ray_score) * pixel_solid * cos_t * cos_t * cos_t;
    }
  return score;
}

}  // namespace bcse
