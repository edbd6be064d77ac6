// CPU ray-cast camera (Embree): colour, metric depth, instance and part masks.
#pragma once

#include <bcse/types.hpp>
#include <bcse/world/scene.hpp>
#include <bcse/world/sensor_model.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace bcse::world {

/// What to render and the sensor effects on it (see sensor_model.hpp for the model itself).
struct RenderOptions {
  bool color = true;  ///< false: leave the colour image black (masks and depth only, faster)
  bool shadows = true;
  /// Exact depth and colour: no sensor effect at all, not even quantisation; only the camera's
  /// range [min_depth, max_depth] applies. For tests and tools that need the true geometry.
  bool ideal = false;
  bool depth_noise = true;  ///< depth noise, flying pixels and colour noise
  bool depth_holes = true;  ///< occlusion bands, dark, grazing and specular holes, dropouts
  SensorModel sensor;       ///< the model's parameters (quantisation applies unless ideal)
  std::uint64_t seed = 0;         ///< noise seed
  std::uint64_t frame_index = 0;  ///< mixed into the noise, so frames differ but replay identically
  /// Reuse the previous render's ideal pixels (before the sensor model) that no moved, shown or
  /// hidden body can have changed: same camera, intrinsics and shading options, only the pixels
  /// whose ray or shadow ray may meet a changed body's old or new bounds are traced again. The
  /// result equals a full render byte for byte; false traces every pixel.
  bool incremental = true;
};

struct RenderResult {
  ColorImage color;      ///< RGB8
  DepthImage depth;      ///< metres along the optical axis, 0 = invalid
  MaskImage instance;    ///< Scene::instance_id, 0 = nothing hit
  MaskImage part;        ///< Scene::part_id, 0 = nothing hit
};

/// Renders a scene's bodies plus any extra bodies (for example a robot arm) from any camera pose.
/// Not thread-safe: one render at a time (it uses all cores itself).
class Renderer {
 public:
  /// Builds the geometry of every scene body (at its initial pose) and of the hand-and-arm proxy
  /// (hidden until placed).
  explicit Renderer(const Scene& scene);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Number of render bodies: scene bodies first, then the hand proxy pieces, then added bodies.
  std::size_t body_count() const;
  void set_pose(std::size_t body, const Pose& T_base_body);
  void set_visible(std::size_t body, bool visible);

  /// Adds a body of the caller (e.g. a robot link) with the given mask ids; returns its index.
  std::size_t add_body(const std::vector<Part>& parts, std::uint16_t instance_id, std::uint16_t part_id,
                       const Pose& T_base_body = Pose::Identity());

  /// Hand-and-arm proxy of the scripted person: palm at `T_base_hand` (fingers along -z),
  /// arm from `shoulder` through an elbow to the wrist. Hidden again with show_hand(false).
  void set_hand(const Pose& T_base_hand, const Vec3& shoulder, double opening = 0.08);
  void show_hand(bool visible);

  RenderResult render(const Pose& T_base_camera, const CameraIntrinsics& K, const RenderOptions& options = {});
  /// Triangles in the current scene (for benchmarks).
  std::size_t triangle_count() const;
  /// Share of the pixels the last render traced (1 for a full render; for tests and benchmarks).
  double last_traced_fraction() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bcse::world
