// A dense truncated signed distance volume with weights over an axis-aligned
// box in the base frame. Structure of arrays (sdf, weight, cell state in three
// flat arrays, x fastest) so integration runs down contiguous rows with SIMD;
// 8^3 bricks (and their 4^3 blocks) summarise which states they hold so casts
// skip uniform space.
#pragma once

#include <bcse/roles/mapping.hpp>

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace bcse::mapping {

class TsdfVolume {
 public:
  static constexpr int kBrick = 8;  ///< brick edge in voxels
  static constexpr int kSub = 4;    ///< edge of the blocks a brick splits into, in voxels

  /// `truncation` must exceed the voxel edge (else nothing can be free).
  TsdfVolume(const VoxelLattice& lattice, double truncation, double max_weight);

  /// Fuses one depth image taken from T_base_camera. Pixels with depth 0, outside
  /// [k.min_depth, k.max_depth], or nonzero in `exclude` (may be null) are dropped.
  void integrate(const DepthImage& depth, const CameraIntrinsics& k, const Pose& T_base_camera,
                 const MaskImage* exclude);

  const VoxelLattice& lattice() const { return lat_; }
  double truncation() const { return trunc_; }
  Cell state(std::int64_t i) const {
    const std::uint8_t s = state_[static_cast<std::size_t>(i)];
    return s == 3 ? Cell::Unknown : static_cast<Cell>(s);  // 3: observed behind a surface
  }
  float sdf(std::int64_t i) const { return sdf_[static_cast<std::size_t>(i)]; }
  float weight(std::int64_t i) const { return weight_[static_cast<std::size_t>(i)]; }
  /// Signed distance at p: trilinear where the 8 neighbours are observed, else
  /// the voxel's own value; nullopt where unobserved or outside.
  std::optional<double> sdf_at(const Vec3& p) const;

  /// First occupied cell along the ray and the length through unknown cells before it.
  Map::Ray cast(const Vec3& origin, const Vec3& direction, double max_range) const;
  /// Distance along the unit ray to the first surface: a + to - zero crossing
  /// between observed voxels (interpolated), or else the entry into the first
  /// occupied cell (seen from unknown or negative space); nullopt when nothing is hit.
  std::optional<double> surface_distance(const Vec3& origin, const Vec3& direction, double max_range) const;
  DepthImage render_depth(const CameraIntrinsics& k, const Pose& T_base_camera) const;
  /// render_depth with the plain walk of surface_distance for every ray (from the
  /// same start and end per pixel): the reference the fast walk must match byte for byte.
  DepthImage render_depth_reference(const CameraIntrinsics& k, const Pose& T_base_camera) const;
  /// Zero crossings between axis neighbours both weighing at least `min_weight`,
  /// normals from the sdf gradient.
  SurfaceCloud surface(double min_weight) const;
  VoxelGrid grid() const;
  /// Cells per state: [unknown, free, occupied].
  std::array<std::size_t, 3> count_states() const;

 private:
  enum BrickBits : std::uint8_t { kHasUnknown = 1, kHasFree = 2, kHasOccupied = 4, kHasNegative = 8 };
  static constexpr int kCell = 4;  ///< render_depth bounds its rays per kCell x kCell pixels
  struct RayRange {
    float t_min = std::numeric_limits<float>::infinity(), t_max = -std::numeric_limits<float>::infinity();
  };
  /// Per image cell, the distances along its rays between which blocks holding a surface lie.
  std::vector<RayRange> surface_ranges(const CameraIntrinsics& k, const Pose& T, int cells_x, int cells_y) const;
  /// surface_distance over t in [t_begin, t_end]: voxel by voxel where a 4^3 block
  /// holds a surface, a block at a time elsewhere. Started outside every block holding
  /// a surface, it returns what a walk from the camera would.
  std::optional<double> walk(const Vec3& o, const Vec3& dir, double t_begin, double t_end) const;
  /// One bit per block and per brick: whether it holds a surface (occupied or negative
  /// voxels). 1/8 of the byte summaries: small enough to stay in cache while rays run.
  struct SurfaceBits {
    std::vector<std::uint64_t> sub_bits, brick_bits;
    bool sub(std::size_t i) const { return (sub_bits[i >> 6] >> (i & 63)) & 1; }
    bool brick(std::size_t i) const { return (brick_bits[i >> 6] >> (i & 63)) & 1; }
  };
  SurfaceBits surface_bits() const;
  /// walk() with the same result bit for bit (tsdf_walk.cpp says how): whole 8^3 bricks
  /// without a surface in one jump, surface flags from `bits`, the sdf read only where it decides.
  std::optional<double> walk_fast(const Vec3& o, const Vec3& dir, double t_begin, double t_end,
                                  const SurfaceBits& bits) const;
  /// The secant step both walks end with: the zero of the interpolated field between
  /// the two voxel midpoints (or of their own sdf values where the field does not bracket it).
  double secant(const Vec3& o, const Vec3& dir, double prev_t, double tm, float prev_sdf, float sd) const;
  template <bool kFast>
  DepthImage render(const CameraIntrinsics& k, const Pose& T_base_camera) const;
  /// Trilinear sdf at p where all 8 neighbours are observed, else sdf_at(p), else `fallback`.
  double field(const Vec3& p, double fallback) const;
  /// Brick and block summaries of every brick the last frame did not skip, from seg_codes_.
  void summarise_bricks();
  /// Sorts the bricks for one frame: skipped (every voxel behind the surface by more
  /// than the truncation, or without depth), free space (every voxel in front by
  /// more), or mixed (the full per-voxel update).
  void classify_bricks(const std::vector<float>& depth, const CameraIntrinsics& k, const Pose& T_cb, double zmin);
  enum BrickClass : std::uint8_t { kBrickSkip = 0, kBrickFree = 1, kBrickMixed = 2 };
  std::int64_t brick_of(int x, int y, int z) const {
    return (static_cast<std::int64_t>(z / kBrick) * bn_[1] + y / kBrick) * bn_[0] + x / kBrick;
  }

  VoxelLattice lat_;
  float trunc_, max_weight_, band_;
  std::vector<float> sdf_, weight_;
  std::vector<std::uint8_t> state_;  ///< Cell codes, and 3 for observed sdf < -one voxel
  /// Per brick, per voxel row segment in it (64 bytes, z then y): the state codes its
  /// voxels x 0-3 (low nibble) and 4-7 (high nibble) hold, kept by integration.
  std::vector<std::uint8_t> seg_codes_;
  int bn_[3] = {0, 0, 0};
  std::vector<std::uint8_t> brick_;
  int sn_[3] = {0, 0, 0};
  std::vector<std::uint8_t> sub_;  ///< the same summary per kSub^3 block
  std::vector<std::uint8_t> brick_class_;  ///< per brick, for the frame being integrated
  std::vector<float> tile_min_, tile_max_;  ///< depth bounds per 8x8 pixel tile of that frame
};

}  // namespace bcse::mapping
