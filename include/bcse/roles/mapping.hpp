// Mapping backend: a volumetric map (TSDF in the paper) built from RGB-D frames.
#pragma once

#include "bcse/stage.hpp"
#include "bcse/voxel_grid.hpp"

#include <optional>

namespace bcse {

/// The map other stages read. Implemented by a mapping backend (TSDF, OctoMap).
/// Cell states: occupied where observed and within one voxel of a surface,
/// free where observed and farther, unknown otherwise. The const queries may be
/// called from several threads at once (a grasp generator renders its virtual
/// views in parallel).
class BCSE_API Map {
 public:
  using Cell = bcse::Cell;
  struct Ray {
    std::optional<double> hit;  ///< distance to the first observed surface
    double unknown_length = 0;  ///< length travelled through unobserved space before it (or max_range)
  };

  virtual ~Map();
  virtual Cell state(const Vec3& p_base) const = 0;
  /// Signed distance in metres; nullopt where unobserved or when the backend has none.
  virtual std::optional<double> tsdf(const Vec3& p_base) const = 0;
  /// False for backends without signed distances (OctoMap): tsdf() is always nullopt.
  virtual bool has_signed_distance() const = 0;
  virtual double voxel_size() const = 0;
  /// The mapped volume (the workspace), axis-aligned in the base frame.
  virtual OrientedBox3 bounds() const = 0;
  virtual Ray cast(const Vec3& origin, const Vec3& direction, double max_range) const = 0;
  /// Expected depth image from a camera pose (0 where nothing is hit).
  virtual DepthImage render_depth(const CameraIntrinsics& k, const Pose& T_base_camera) const = 0;
  /// Dense snapshot of the cells (and signed distances when there are any) over bounds().
  virtual VoxelGrid grid() const = 0;
  /// Points on the observed surface (zero crossing or occupied cell centres) with normals.
  virtual SurfaceCloud surface() const = 0;
  /// Occupied share of the voxels the first frame resolved (for the transmittance's
  /// sigma_t); nullopt when not measured.
  virtual std::optional<double> initial_occupied_fraction() const = 0;
  /// Grows by one with every integration: consumers may cache grid() by it.
  virtual std::uint64_t revision() const = 0;
};

class BCSE_API MappingBackend : public Stage {
 public:
  static constexpr const char* role = "mapping";
  static std::vector<OpSpec> role_ops();

  /// A new map from a first frame. `exclude` (may be null): pixels to drop where
  /// nonzero, e.g. the robot's own links seen by a wrist camera.
  virtual std::shared_ptr<Map> create(const RgbdFrame& frame, const MaskImage* exclude, Context& ctx) = 0;
  /// Integrates the frame if the keyframe policy takes it; returns whether it did.
  virtual bool integrate(Map& map, const RgbdFrame& frame, const MaskImage* exclude, Context& ctx) = 0;

  void run(std::string_view op, Io& io, Context& ctx) final;
};

}  // namespace bcse
