// metric.event_track: scores a recovered event track P against the truth: the
// distance from P's last point to the centroid of the target's visible surface
// in the last history frame where at least `min_pixels` of it show (evaluation:
// reads ground truth).
#pragma once

#include <bcse/ground_truth.hpp>
#include <bcse/plugin.hpp>

#include <optional>

namespace bcse::metric_event_track {

struct LastSighting {
  std::size_t frame = 0;
  Vec3 centroid = Vec3::Zero();  ///< base frame, mean of the visible surface points with depth
  int pixels = 0;
};

/// The last frame of the video where the target shows with at least `min_pixels`.
std::optional<LastSighting> last_sighting(const GroundTruth& gt, const Video& video, int min_pixels);

class EventTrackMetric : public Stage {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  void run(std::string_view op, Io& io, Context& ctx) override;

 private:
  int min_pixels_ = 100;
};

}  // namespace bcse::metric_event_track
