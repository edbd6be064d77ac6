#include "tsdf_map.hpp"

#include "../common/ply.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace bcse::mapping {

VoxelLattice lattice_over(const std::vector<double>& b, double voxel) {
  if (b.size() != 6)
    throw std::invalid_argument("bounds needs 6 numbers [xmin, ymin, zmin, xmax, ymax, zmax], got " +
                                std::to_string(b.size()));
  VoxelLattice l;
  l.origin = Vec3(b[0], b[1], b[2]);
  l.voxel = voxel;
  int* n[3] = {&l.nx, &l.ny, &l.nz};
  const char* axis = "xyz";
  double count = 1;
  for (int a = 0; a < 3; ++a) {
    const double len = b[a + 3] - b[a];
    if (!(len > 0))
      throw std::invalid_argument(std::string("bounds: ") + axis[a] + "max " + std::to_string(b[a + 3]) +
                                  " is not above " + axis[a] + "min " + std::to_string(b[a]));
    *n[a] = std::max(1, static_cast<int>(std::ceil(len / voxel - 1e-9)));
    count *= *n[a];
  }
  if (count > 1.0e9)
    throw std::invalid_argument("bounds at voxel size " + std::to_string(voxel) + " m give " +
                                std::to_string(static_cast<long long>(count)) + " voxels (limit 1e9)");
  return l;
}

TsdfMap::TsdfMap(const TsdfConfig& config)
    : config_(config), volume_(config.lattice, config.truncation, config.max_weight) {}

bool TsdfMap::integrate(const RgbdFrame& frame, const MaskImage* exclude) {
  if (!config_.keyframes.is_new(last_keyframe_, frame.T_base_camera)) return false;
  volume_.integrate(frame.depth, frame.intrinsics, frame.T_base_camera, exclude);
  if (!last_keyframe_) {
    const auto c = volume_.count_states();
    const std::size_t resolved = c[1] + c[2];
    if (resolved > 0) initial_occupied_ = static_cast<double>(c[2]) / static_cast<double>(resolved);
  }
  last_keyframe_ = frame.T_base_camera;
  ++revision_;
  return true;
}

Map::Cell TsdfMap::state(const Vec3& p) const {
  const auto i = volume_.lattice().locate(p);
  return i ? volume_.state(*i) : Cell::Unknown;
}

Map::Ray TsdfMap::cast(const Vec3& origin, const Vec3& direction, double max_range) const {
  const double n = direction.norm();
  if (!(n > 0) || !std::isfinite(n)) throw std::invalid_argument("Map::cast: direction has no length");
  return volume_.cast(origin, direction / n, max_range);
}

StageSpec TsdfBackend::spec() {
  return {.type = "mapping.tsdf",
          .description = "dense TSDF with weights over the workspace box; cells unknown, free or occupied",
          .params = {param_double("voxel_size", 0.01, 0.001, 0.2, "voxel edge (m)"),
                     param_double("truncation", 0.03, 0.002, 1.0, "truncation distance (m), more than one voxel"),
                     param_list("bounds", {0.1, -0.4, -0.03, 0.9, 0.4, 0.37},
                                "mapped box in the base frame [xmin, ymin, zmin, xmax, ymax, zmax] (m)"),
                     param_double("max_weight", 100, 1, 1e6, "cap of a voxel's integration weight"),
                     param_double("keyframe_translation", 0.10, 0.0, 10.0,
                                  "camera translation from the last keyframe that makes a new one (m)"),
                     param_double("keyframe_rotation", 15.0, 0.0, 180.0,
                                  "camera rotation from the last keyframe that makes a new one (deg)"),
                     param_double("surface_min_weight", 1.0, 0.0, 1e6,
                                  "weight both voxels of a zero crossing need to be on the surface"),
                     param_string("ply_file", "", {},
                                  "when set, the surface is written to this file in the episode folder after "
                                  "every integration")},
          .provides = {"signed_distance"}};
}

void TsdfBackend::configure(const Params& p, Context&) {
  config_.lattice = lattice_over(p.get_list("bounds"), p.get_double("voxel_size"));
  config_.truncation = p.get_double("truncation");
  if (!(config_.truncation > config_.lattice.voxel))
    throw std::invalid_argument("truncation " + std::to_string(config_.truncation) +
                                " m must exceed voxel_size " + std::to_string(config_.lattice.voxel) +
                                " m, or no cell could ever be free");
  config_.max_weight = p.get_double("max_weight");
  config_.surface_min_weight = p.get_double("surface_min_weight");
  config_.keyframes.translation = p.get_double("keyframe_translation");
  config_.keyframes.rotation_deg = p.get_double("keyframe_rotation");
  ply_file_ = p.get_string("ply_file");
}

std::shared_ptr<Map> TsdfBackend::create(const RgbdFrame& frame, const MaskImage* exclude, Context& ctx) {
  auto map = std::make_shared<TsdfMap>(config_);
  map->integrate(frame, exclude);
  export_surface(*map, ctx);
  return map;
}

bool TsdfBackend::integrate(Map& map, const RgbdFrame& frame, const MaskImage* exclude, Context& ctx) {
  auto* m = dynamic_cast<TsdfMap*>(&map);
  if (!m) throw std::invalid_argument("mapping.tsdf can only integrate into a map it created");
  const bool taken = m->integrate(frame, exclude);
  if (taken) export_surface(*m, ctx);
  return taken;
}

void TsdfBackend::export_surface(const TsdfMap& map, Context& ctx) const {
  if (ply_file_.empty()) return;
  const auto path = ctx.output_dir() / ply_file_;
  write_ply(path, map.surface());
  ctx.log(LogLevel::Debug, "surface written to " + path.string());
}

}  // namespace bcse::mapping
