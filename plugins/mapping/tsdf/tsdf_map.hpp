// mapping.tsdf: the Map over a TsdfVolume, with the keyframe policy, the
// revision counter and the occupied fraction of the first frame.
#pragma once

#include "../common/keyframe.hpp"
#include "tsdf_volume.hpp"

#include <bcse/plugin.hpp>

#include <filesystem>

namespace bcse::mapping {

struct TsdfConfig {
  VoxelLattice lattice;
  double truncation = 0.03;
  double max_weight = 100;
  double surface_min_weight = 1;
  KeyframePolicy keyframes;
};

/// Lattice of voxel edge `voxel` whose min corner is bounds[0..2] and that covers
/// up to bounds[3..5] (rounded to whole voxels). Throws on a malformed box.
VoxelLattice lattice_over(const std::vector<double>& bounds, double voxel);

class TsdfMap : public Map {
 public:
  explicit TsdfMap(const TsdfConfig& config);

  /// Integrates when the policy takes the frame as a new keyframe; returns whether it did.
  bool integrate(const RgbdFrame& frame, const MaskImage* exclude);
  const TsdfVolume& volume() const { return volume_; }

  Cell state(const Vec3& p_base) const override;
  std::optional<double> tsdf(const Vec3& p_base) const override { return volume_.sdf_at(p_base); }
  bool has_signed_distance() const override { return true; }
  double voxel_size() const override { return volume_.lattice().voxel; }
  OrientedBox3 bounds() const override { return volume_.lattice().box(); }
  Ray cast(const Vec3& origin, const Vec3& direction, double max_range) const override;
  DepthImage render_depth(const CameraIntrinsics& k, const Pose& T_base_camera) const override {
    return volume_.render_depth(k, T_base_camera);
  }
  VoxelGrid grid() const override { return volume_.grid(); }
  SurfaceCloud surface() const override { return volume_.surface(config_.surface_min_weight); }
  std::optional<double> initial_occupied_fraction() const override { return initial_occupied_; }
  std::uint64_t revision() const override { return revision_; }

 private:
  TsdfConfig config_;
  TsdfVolume volume_;
  std::optional<Pose> last_keyframe_;
  std::optional<double> initial_occupied_;
  std::uint64_t revision_ = 0;
};

class TsdfBackend : public MappingBackend {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  std::shared_ptr<Map> create(const RgbdFrame& frame, const MaskImage* exclude, Context& ctx) override;
  bool integrate(Map& map, const RgbdFrame& frame, const MaskImage* exclude, Context& ctx) override;

 private:
  void export_surface(const TsdfMap& map, Context& ctx) const;
  TsdfConfig config_;
  std::string ply_file_;
};

}  // namespace bcse::mapping
