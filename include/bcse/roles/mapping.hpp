// Mapping backend: a volumetric map (TSDF in the paper) built from RGB-D frames.
#pragma once

#include "bcse/stage.hpp"

#include <optional>

namespace bcse {

/// The map other stages read. Implemented by a mapping backend.
class BCSE_API Map {
 public:
  enum class Cell { Unknown, Free, Occupied };
  struct Ray {
    std::optional<double> hit;  ///< distance to the first observed surface
    double unknown_length = 0;  ///< length travelled through unobserved space before it
  };

  virtual ~Map();
  virtual Cell state(const Vec3& p_base) const = 0;
  /// Signed distance in metres, nullopt where unobserved.
  virtual std::optional<double> tsdf(const Vec3& p_base) const = 0;
  virtual double voxel_size() const = 0;
  virtual OrientedBox3 bounds() const = 0;
  virtual Ray cast(const Vec3& origin, const Vec3& direction, double max_range) const = 0;
  /// Expected depth image from a camera pose (0 where nothing is hit).
  virtual DepthImage render_depth(const CameraIntrinsics& k, const Pose& T_base_camera) const = 0;
};

class BCSE_API MappingBackend : public Stage {
 public:
  static constexpr const char* role = "mapping";
  static std::vector<OpSpec> role_ops();

  virtual std::shared_ptr<Map> create(const RgbdFrame& frame, Context& ctx) = 0;
  virtual void integrate(Map& map, const RgbdFrame& frame, Context& ctx) = 0;

  void run(std::string_view op, Io& io, Context& ctx) final;
};

}  // namespace bcse
