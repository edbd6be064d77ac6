// mapping.octomap: the Map over an octomap::OcTree (Debian's liboctomap). No
// signed distance; cells from occupancy probabilities; updates stay inside the
// workspace box, as the TSDF's do.
#pragma once

#include "../common/keyframe.hpp"

#include <bcse/plugin.hpp>
#include <bcse/roles/mapping.hpp>

#include <memory>

namespace octomap {
class OcTree;
}

namespace bcse::mapping {

struct OctomapConfig {
  std::vector<double> bounds{0.1, -0.4, -0.03, 0.9, 0.4, 0.37};
  double resolution = 0.01;
  double prob_hit = 0.7, prob_miss = 0.4;
  KeyframePolicy keyframes;
};

class OctomapMap : public Map {
 public:
  explicit OctomapMap(const OctomapConfig& config);
  ~OctomapMap() override;

  /// Integrates when the policy takes the frame as a new keyframe; returns whether it did.
  bool integrate(const RgbdFrame& frame, const MaskImage* exclude);
  const octomap::OcTree& tree() const { return *tree_; }
  /// The lattice grid() fills: bounds snapped outwards to the octree's own voxels.
  const VoxelLattice& lattice() const { return lattice_; }

  Cell state(const Vec3& p_base) const override;
  std::optional<double> tsdf(const Vec3&) const override { return std::nullopt; }
  bool has_signed_distance() const override { return false; }
  double voxel_size() const override { return lattice_.voxel; }
  OrientedBox3 bounds() const override { return lattice_.box(); }
  /// Hit: entry into the first occupied voxel; unknown length summed over the
  /// voxels computeRayKeys visits (castRay stops at unknown cells or skips them,
  /// and measures neither).
  Ray cast(const Vec3& origin, const Vec3& direction, double max_range) const override;
  /// octomap castRay per pixel, unknown cells passed through.
  DepthImage render_depth(const CameraIntrinsics& k, const Pose& T_base_camera) const override;
  VoxelGrid grid() const override;
  /// Occupied voxel centres, normals towards their free neighbours.
  SurfaceCloud surface() const override;
  std::optional<double> initial_occupied_fraction() const override { return initial_occupied_; }
  std::uint64_t revision() const override { return revision_; }

 private:
  OctomapConfig config_;
  VoxelLattice lattice_;
  std::unique_ptr<octomap::OcTree> tree_;
  std::optional<Pose> last_keyframe_;
  std::optional<double> initial_occupied_;
  std::uint64_t revision_ = 0;
};

class OctomapBackend : public MappingBackend {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  std::shared_ptr<Map> create(const RgbdFrame& frame, const MaskImage* exclude, Context& ctx) override;
  bool integrate(Map& map, const RgbdFrame& frame, const MaskImage* exclude, Context& ctx) override;

 private:
  OctomapConfig config_;
};

}  // namespace bcse::mapping
