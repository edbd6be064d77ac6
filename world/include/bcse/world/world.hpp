// The simulated world: a scene with its physics and its camera, and the scripted event history.
#pragma once

#include <bcse/types.hpp>
#include <bcse/world/physics.hpp>
#include <bcse/world/renderer.hpp>
#include <bcse/world/scene.hpp>

#include <memory>
#include <optional>
#include <vector>

namespace bcse::world {

struct HistoryOptions {
  double fps = 0;           ///< 0: the scene's fps (15 by default)
  double speed = 1.0;       ///< >1 plays the person's motions faster (fewer frames)
  double still_before = 0.3;  ///< seconds of still frames before the first event
  double still_after = 0.4;   ///< seconds after the last event (the last frame is the initial observation)
  bool keep_masks = true;   ///< store per-frame masks in the ground truth
  /// false: only the last frame is rendered (every frame still has its poses, and an empty image);
  /// for checks of the outcome that do not need the video.
  bool render_video = true;
  RenderOptions render;     ///< seed and frame index are set per frame from `render.seed`
  /// The camera pose stamped on every frame (the one a robot's arm really holds there, a hair off
  /// the scene's); empty: the scene's. The frames are always rendered from the scene's pose.
  std::optional<Pose> frame_camera;
};

/// Ground truth of one video frame.
struct FrameTruth {
  double stamp = 0;
  std::vector<Pose> poses;  ///< per scene body
  int event = -1;           ///< index of the event in progress, -1 when idle
  bool hand_visible = false;
  Pose T_base_hand = Pose::Identity();
  MaskImage instance, part;  ///< empty unless keep_masks
};

struct History {
  Video video;
  EventRecord events;  ///< the event log, with frame times
  std::vector<FrameTruth> truth;
};

class World {
 public:
  /// Builds physics and renderer and lets the initial scene come to rest.
  explicit World(Scene scene);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const Scene& scene() const { return scene_; }
  PhysicsWorld& physics() { return *physics_; }
  Renderer& renderer() { return *renderer_; }
  /// Current pose of a scene body.
  Pose pose(int body) const { return physics_->pose(body); }
  std::vector<Pose> poses() const;

  /// Copies the physics poses into the renderer, then renders with the scene's intrinsics.
  RenderResult render(const Pose& T_base_camera, const RenderOptions& options = {});
  RenderResult render(const Pose& T_base_camera, const CameraIntrinsics& K, const RenderOptions& options);

  /// Plays the scene's event script from its observation pose. Leaves the world in the final state,
  /// which the last frame shows.
  History play_history(const HistoryOptions& options = {});

 private:
  void sync_renderer();
  Scene scene_;
  std::unique_ptr<PhysicsWorld> physics_;
  std::unique_ptr<Renderer> renderer_;
};

}  // namespace bcse::world
