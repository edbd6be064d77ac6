// A fine local TSDF around the action point, fused from the views the grasp
// stage is given: thin parts (a handle, a stem) need finer geometry than the
// search map. Plain arrays; no PCL here.
#pragma once

#include <bcse/roles/mapping.hpp>

#include <optional>
#include <vector>

namespace bcse::grasp {

class FineMap {
 public:
  /// A cube of side `size` centred at `centre`, voxels of `voxel`, truncation `truncation`.
  FineMap(const Vec3& centre, double size, double voxel, double truncation);

  /// Fuses one depth frame (projective TSDF, weighted running mean).
  void integrate(const RgbdFrame& frame);
  int frames() const { return frames_; }

  const VoxelLattice& lattice() const { return lattice_; }
  bool contains(const Vec3& p) const { return lattice_.locate(p).has_value(); }
  /// Signed distance (m) at the nearest voxel; nullopt where unobserved or outside.
  std::optional<double> sdf(const Vec3& p) const;
  /// Trilinear signed distance; nullopt when a corner is unobserved or outside.
  std::optional<double> sdf_smooth(const Vec3& p) const;
  /// Occupied: observed within one voxel of the surface or behind it; Free: observed
  /// farther; Unknown: never observed (or outside the cube).
  Cell state(const Vec3& p) const;
  /// state() of every point in voxel i (a linear lattice index): one look-up
  /// for callers that located the voxel themselves.
  Cell state_at(std::size_t i) const {
    if (weight_[i] <= 0) return Cell::Unknown;
    return sdf_[i] < lattice_.voxel ? Cell::Occupied : Cell::Free;
  }
  /// Depth image of the zero crossing seen from a camera pose (0 where no surface).
  DepthImage render_depth(const CameraIntrinsics& k, const Pose& T_base_camera) const;

 private:
  /// Fills hot_ (integrate() does).
  void index_bricks();

  VoxelLattice lattice_;
  double truncation_;
  std::vector<float> sdf_, weight_;
  int frames_ = 0;
  /// Per kBrick^3 brick of voxels: whether one is observed at or behind a surface
  /// (sdf <= 0). Only there can a ray's march find its zero crossing, so
  /// render_depth steps through the other bricks without looking at their voxels.
  static constexpr int kBrick = 4;
  int bricks_x_ = 0, bricks_y_ = 0, bricks_z_ = 0;
  std::vector<char> hot_;
};

}  // namespace bcse::grasp
