// tracker.oracle: true pixel tracks in simulation. A query pixel is lifted with
// the rendered depth, attached to the body the instance mask shows there, moved
// with that body's true pose through the history and projected into each frame;
// it is visible where the mask shows the same body at the projected depth.
// Ground truth only through Context::ground_truth() (recorded).
#pragma once

#include <bcse/ground_truth.hpp>
#include <bcse/roles/tracker.hpp>

namespace bcse::tracker_oracle {

struct OracleTrackOptions {
  double depth_tolerance = 0.01;  ///< metres, plus 1% of the depth: how far the seen surface may be
};

/// The true tracks (the tracker.oracle op, callable from tests and metrics).
PixelTracks true_tracks(const GroundTruth& gt, const Video& video, std::int64_t query_frame, const PixelList& queries,
                        const OracleTrackOptions& o = {});

class OracleTracker final : public Tracker {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  PixelTracks track(const Video& video, std::int64_t query_frame, const PixelList& queries, Context& ctx) override;

 private:
  OracleTrackOptions options_;
};

}  // namespace bcse::tracker_oracle
