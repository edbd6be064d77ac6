#include "truth_history.hpp"

#include <bcse/ground_truth.hpp>

#include <sstream>
#include <stdexcept>

namespace bcse::truth {

namespace {
const GroundTruth& require_truth(Context& ctx, const char* who) {
  const GroundTruth* gt = ctx.ground_truth();
  if (!gt) throw std::runtime_error(std::string(who) + " needs ground truth (a simulated episode)");
  return *gt;
}
}  // namespace

StageSpec EventTrack::spec() {
  return {.type = "truth.event_track",
          .description = "the target's true centre over the history frames (ground truth; stands in for track recovery)",
          .params = {param_bool("visible_only", true,
                                "keep only frames where the target (a part: its object) shows in the camera, as a recovered track would"),
                     param_int("min_pixels", 30, 1, 1000000, "pixels of the target's (a part: its object's) mask that count as visible")},
          .ops = {{"track", "event track P = (q_1..q_m) from the history video's stamps",
                   {in_port("video", "Video", "event-history video"), out_port("track", "Track3D", "event track P"),
                    out_port("valid", "bool", "whether the track has at least one point")}}}};
}

void EventTrack::configure(const Params& p, Context&) {
  visible_only_ = p.get_bool("visible_only");
  min_pixels_ = int(p.get_int("min_pixels"));
}

void EventTrack::run(std::string_view, Io& io, Context& ctx) {
  const GroundTruth& gt = require_truth(ctx, "truth.event_track");
  const Video& video = io.in<Video>("video");
  const std::string target = gt.target();
  // A part (a mug's handle) is tracked through its object, as a recovered track
  // would follow the mug: the handle alone is often a few pixels or turned away.
  const std::string object = target.substr(0, target.find('.'));
  const int id = gt.mask_id(object);
  Track3D t;
  for (const auto& f : video.frames) {
    const auto box = gt.target_box_at(f->stamp);
    if (!box) continue;
    if (visible_only_) {
      const auto mask = gt.instance_mask(f->stamp);
      if (!mask || id == 0) continue;
      int n = 0;
      for (auto v : mask->data) n += v == id;
      if (n < min_pixels_) continue;
    }
    t.points.push_back(box->center);
    t.stamps.push_back(f->stamp);
  }
  std::ostringstream s;
  s << "true event track of '" << target << "': " << t.points.size() << " of " << video.frames.size() << " frames";
  if (!t.empty()) s << ", last at (" << t.points.back().transpose() << ")";
  ctx.log(LogLevel::Info, s.str());
  io.out("valid", !t.empty());
  io.out("track", std::move(t));
}

StageSpec TargetBox::spec() {
  return {.type = "truth.target_box",
          .description = "the target's annotated 3D box (ground truth)",
          .ops = {{"get", "the target's box in the base frame", {out_port("box", "OrientedBox3", "target box")}}}};
}

StageSpec TargetBox::evaluation_spec() {
  StageSpec s = spec();
  s.type = "metric.target_box";
  s.description = "evaluation: the target's annotated 3D box, for pictures and scores (never a method input)";
  return s;
}

void TargetBox::run(std::string_view, Io& io, Context& ctx) {
  io.out("box", require_truth(ctx, "the target box").target_box());
}

}  // namespace bcse::truth
