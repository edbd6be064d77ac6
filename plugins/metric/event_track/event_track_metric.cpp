#include "event_track_metric.hpp"

#include <cmath>
#include <stdexcept>

namespace bcse::metric_event_track {

std::optional<LastSighting> last_sighting(const GroundTruth& gt, const Video& video, int min_pixels) {
  const std::string target = gt.target();
  const int id = gt.mask_id(target);
  if (id == 0) throw std::runtime_error("metric.event_track: the scene has no object or part named '" + target + "'");
  const bool part = target.find('.') != std::string::npos;
  for (std::size_t f = video.frames.size(); f-- > 0;) {
    const RgbdFrame& fr = *video.frames[f];
    const auto mask = part ? gt.part_mask(fr.stamp) : gt.instance_mask(fr.stamp);
    if (!mask) throw std::runtime_error("metric.event_track: no ground-truth mask for the frame at t=" +
                                        std::to_string(fr.stamp));
    int n = 0, lifted = 0;
    Vec3 sum = Vec3::Zero();
    for (int v = 0; v < mask->height; ++v)
      for (int u = 0; u < mask->width; ++u) {
        if (mask->at(u, v) != id) continue;
        ++n;
        const float z = fr.depth.empty() ? 0.0f : fr.depth.at(u, v);
        if (!(z >= fr.intrinsics.min_depth && z <= fr.intrinsics.max_depth)) continue;
        sum += fr.T_base_camera * fr.intrinsics.unproject(u + 0.5, v + 0.5, z);
        ++lifted;
      }
    if (n >= min_pixels && lifted > 0) return LastSighting{f, sum / lifted, n};
  }
  return std::nullopt;
}

StageSpec EventTrackMetric::spec() {
  return {.type = "metric.event_track",
          .description = "distance from the recovered event track's last point to the centroid of the target's "
                         "visible surface in the last history frame where it shows (reads ground truth)",
          .params = {param_int("min_pixels", 100, 1, 100000,
                              "fewest visible target pixels that count as a sighting (100: the oracle reasoner's minimum area)")},
          .ops = {{"check",
                   "event track P + history -> its error against the truth",
                   {in_port("video", "Video", "the history video"),
                    in_port("track", "Track3D", "recovered event track P"),
                    out_port("track_error", "double", "metres from P's last point to the truth (-1 without either)"),
                    out_port("target_seen", "bool", "the target shows in some history frame")}}}};
}

void EventTrackMetric::configure(const Params& p, Context&) { min_pixels_ = int(p.get_int("min_pixels")); }

void EventTrackMetric::run(std::string_view, Io& io, Context& ctx) {
  const GroundTruth* gt = ctx.ground_truth();
  if (!gt) throw std::runtime_error("metric.event_track scores against simulation ground truth; this episode has none");
  const auto seen = last_sighting(*gt, io.in<Video>("video"), min_pixels_);
  const Track3D& P = io.in<Track3D>("track");
  io.out("target_seen", seen.has_value());
  io.out("track_error", seen && !P.empty() ? (P.points.back() - seen->centroid).norm() : -1.0);
}

}  // namespace bcse::metric_event_track
