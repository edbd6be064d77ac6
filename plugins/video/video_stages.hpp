// Small generic stages over videos, boxes and pixel tracks that the grounding
// and past-track recovery programs are written with (video.*).
#pragma once

#include <bcse/plugin.hpp>
#include <bcse/roles/tracker.hpp>

namespace bcse::video_stages {

/// The box scaled about its centre by `factor`, clamped to the frame: the
/// expanded crop Point retries in (the paper's grounding).
class ExpandBox : public Stage {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  void run(std::string_view op, Io& io, Context& ctx) override;

 private:
  double factor_ = 2.0;
};

/// Indexing a video: the frame at an index (negative counts from the end), and
/// the stride of a search that visits as many frames as the MLLM is shown.
class FrameAt : public Stage {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  void run(std::string_view op, Io& io, Context& ctx) override;

 private:
  int frames_ = 96;
};

/// The step length / frames (at least 1): a search with it visits at least `frames` frames.
std::int64_t stride_for(std::int64_t length, std::int64_t frames);

/// Pixel tracks as the recovery needs them: one query from a pixel, whether a
/// track is still seen at the end, where it was last seen, and its visible
/// samples with valid depth lifted into the base frame (the event track P).
class Tracks : public Stage {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  void run(std::string_view op, Io& io, Context& ctx) override;

 private:
  int window_ = 2, max_radius_ = 8, min_points_ = 1;
};

/// Median of the valid depths in the smallest window around the pixel (half-size
/// `window`, grown up to `max_radius`) that holds any; nullopt when none does.
std::optional<double> depth_near(const RgbdFrame& f, const Pixel& px, int window, int max_radius);

/// Lifts the visible samples of track k with valid depth into the base frame.
Track3D lift_track(const PixelTracks& t, std::size_t k, const Video& video, int window, int max_radius);

void register_stages(Registrar& r);

}  // namespace bcse::video_stages
