// tracker.lk: pyramidal Lucas-Kanade point tracking with a forward-backward
// check, per-frame visibility, backwards and forwards from the query frame, at
// the video's full frame rate (small steps are what LK needs).
#pragma once

#include <bcse/roles/tracker.hpp>

namespace bcse::tracker_lk {

struct LkOptions {
  int window = 21;              ///< LK window side, pixels
  int levels = 3;               ///< pyramid levels above the base image
  double fb_threshold = 1.0;    ///< max forward-backward error of a visible step, pixels
  double max_residual = 25.0;   ///< max mean absolute patch difference (0-255) of a visible step
  int max_gap = 15;             ///< frames a lost point is searched for from where it was last seen
  /// Occlusion tests beyond the step's own (0 turns each off):
  int patch = 11;                   ///< side of the appearance patch, pixels
  double max_appearance = 30.0;     ///< max mean absolute difference (0-255) from the query frame's patch
  double still_residual = 3.0;      ///< a point LK cannot move stays seen if its patch changed by at most this
  double max_depth_step = 0.03;     ///< max depth change per frame, metres (+2 %), where depth is registered to colour
};

/// Tracks `queries` given in frame `query_frame` through every frame of `video`
/// on the colour images alone. OpenCV stays inside lk_tracker.cpp.
PixelTracks track_lk(const Video& video, std::int64_t query_frame, const PixelList& queries, const LkOptions& o);

/// The forward-backward error of each query between frame a and frame b
/// (tracked a -> b -> a), or a negative value where LK lost the point.
std::vector<double> forward_backward_error(const ColorImage& a, const ColorImage& b, const PixelList& queries,
                                           const LkOptions& o, PixelList* tracked = nullptr);

class LkTracker final : public Tracker {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  PixelTracks track(const Video& video, std::int64_t query_frame, const PixelList& queries, Context& ctx) override;

 private:
  LkOptions options_;
};

}  // namespace bcse::tracker_lk
