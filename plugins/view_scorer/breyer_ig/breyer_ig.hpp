// view_scorer.breyer_ig: the information gain of Breyer et al. 2022 (active_grasp):
// rays through the TSDF on a pixel grid downsampled 10x, limited to the projection
// of the target box, marched in steps of sqrt(3) x voxel; the gain is the number of
// unique observed voxels inside the box with -trunc < sdf < 0 (the "rear side").
// A ray stops at a sign change between observed voxels; a step from unobserved to
// observed is no sign change. Constant cost, so the highest gain wins.
#pragma once

#include <bcse/plugin.hpp>
#include <bcse/roles/views.hpp>

namespace bcse::views {

struct BreyerOptions {
  int downsample = 10;
  double truncation = 0.03;
  double step_voxels = 1.7320508075688772;
};

/// The gain of one view (counts voxels; `stamp` is scratch of the grid's size, reused across views).
int breyer_gain(const VoxelGrid& grid, const OrientedBox3& box, const CameraIntrinsics& k, const Pose& T_base_camera,
                const BreyerOptions& o, std::vector<std::uint32_t>& stamp, std::uint32_t view_id);

class BreyerIg : public ViewScorer {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  void score(ViewList& views, const ViewRequest& request, Context& ctx) override;

 private:
  BreyerOptions opt_;
  int min_gain_ = 0;
};

}  // namespace bcse::views
