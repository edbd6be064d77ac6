#include "breyer_ig.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace bcse::views {

int breyer_gain(const VoxelGrid& grid, const OrientedBox3& box, const CameraIntrinsics& k, const Pose& T,
                const BreyerOptions& o, std::vector<std::uint32_t>& stamp, std::uint32_t view_id) {
  const VoxelLattice& L = grid.lattice;
  if (grid.sdf.size() != L.size()) throw std::runtime_error("breyer_ig needs a map with signed distances (the TSDF backend)");
  if (stamp.size() != L.size()) stamp.assign(L.size(), 0);
  // The box's projection: bounding rectangle of its corners in front of the camera.
  const Pose Tc = T.inverse();
  double u0 = 1e18, v0 = 1e18, u1 = -1e18, v1 = -1e18;
  for (int c = 0; c < 8; ++c) {
    const Vec3 s((c & 1) ? 0.5 : -0.5, (c & 2) ? 0.5 : -0.5, (c & 4) ? 0.5 : -0.5);
    const Vec3 p = Tc * (box.center + box.rotation * s.cwiseProduct(box.extents));
    if (p.z() <= 1e-6) {  // the box reaches behind the camera: use the whole image
      u0 = v0 = 0, u1 = k.width, v1 = k.height;
      break;
    }
    const auto px = k.project(p);
    u0 = std::min(u0, px->x()), v0 = std::min(v0, px->y()), u1 = std::max(u1, px->x()), v1 = std::max(v1, px->y());
  }
  const int ds = std::max(1, o.downsample);
  const int ua = std::max(0, int(std::floor(u0))), ub = std::min(k.width, int(std::ceil(u1)));
  const int va = std::max(0, int(std::floor(v0))), vb = std::min(k.height, int(std::ceil(v1)));
  const double step = o.step_voxels * L.voxel;
  const Mat3 R = T.linear();
  const Vec3 origin = T.translation();
  int gain = 0;
  // Pixels on the downsampled grid (every ds-th pixel of the full image) inside the projection.
  for (int v = ((va + ds - 1) / ds) * ds; v < vb; v += ds)
    for (int u = ((ua + ds - 1) / ds) * ds; u < ub; u += ds) {
      const Vec3 dc = k.unproject(u, v, 1.0);
      const Vec3 d = (R * dc).normalized();
      double t_min = k.min_depth * dc.norm(), t_max = k.max_depth * dc.norm();
      // Only the lattice holds observed voxels: march where the ray crosses it.
      const Vec3 hi = L.origin + L.voxel * Vec3(L.nx, L.ny, L.nz);
      for (int a = 0; a < 3; ++a) {
        if (std::abs(d[a]) < 1e-12) continue;
        double ta = (L.origin[a] - origin[a]) / d[a], tb = (hi[a] - origin[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t_min = std::max(t_min, ta - step);
        t_max = std::min(t_max, tb + step);
      }
      float prev = std::numeric_limits<float>::quiet_NaN();
      for (double t = t_min; t < t_max; t += step) {
        const Vec3 p = origin + t * d;
        const auto i = L.locate(p);
        if (!i) {
          prev = std::numeric_limits<float>::quiet_NaN();
          continue;
        }
        const float s = grid.sdf[static_cast<std::size_t>(*i)];
        if (!std::isnan(s) && !std::isnan(prev) && s * prev < 0) break;  // crossed an observed surface
        if (s > -o.truncation && s < 0 && stamp[*i] != view_id && box.contains(L.center(*i))) {
          stamp[*i] = view_id;
          ++gain;
        }
        prev = s;
      }
    }
  return gain;
}

StageSpec BreyerIg::spec() {
  return {.type = "view_scorer.breyer_ig",
          .description = "Breyer et al. 2022: unique rear-side voxels (-trunc < sdf < 0) inside the target box seen by a view",
          .params = {param_int("downsample", 10, 1, 64, "one ray every this many pixels"),
                     param_double("truncation", 0.03, 1e-4, 1.0, "TSDF truncation (m): rear side is -truncation < sdf < 0"),
                     param_double("step_voxels", std::sqrt(3.0), 0.1, 10.0, "ray step in voxels"),
                     param_int("min_gain", 0, 0, 1000000,
                               "views gaining fewer voxels are dropped (Breyer et al. stop under 10); 0 keeps all")},
          .requires_features = {"map:signed_distance"}};
}

void BreyerIg::configure(const Params& p, Context&) {
  opt_.downsample = static_cast<int>(p.get_int("downsample"));
  opt_.truncation = p.get_double("truncation");
  opt_.step_voxels = p.get_double("step_voxels");
  min_gain_ = int(p.get_int("min_gain"));
}

void BreyerIg::score(ViewList& views, const ViewRequest& req, Context& ctx) {
  if (!req.box) throw std::runtime_error("view_scorer.breyer_ig needs the target box (bind its 'box' input)");
  if (!req.map.has_signed_distance())
    throw std::runtime_error("view_scorer.breyer_ig needs a map with signed distances (the TSDF backend)");
  const VoxelGrid grid = req.map.grid();
  std::vector<std::uint32_t> stamp(grid.lattice.size(), 0);
  std::uint32_t id = 0;
  int best = 0;
  for (ViewCandidate& v : views) {
    v.score = breyer_gain(grid, *req.box, req.camera->intrinsics, v.T_base_camera, opt_, stamp, ++id);
    best = std::max(best, int(v.score));
  }
  const auto before = views.size();
  std::erase_if(views, [&](const ViewCandidate& v) { return v.score < min_gain_; });
  std::ostringstream s;
  s << before << " views scored, best gain " << best << " voxels, " << before - views.size() << " dropped under "
    << min_gain_;
  ctx.log(LogLevel::Info, s.str());
}

}  // namespace bcse::views
