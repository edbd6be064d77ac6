#include "video_stages.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bcse::video_stages {

// ---- video.expand_box
StageSpec ExpandBox::spec() {
  return {.type = "video.expand_box",
          .description = "scale a box about its centre, clamped to the frame (Point's expanded crop)",
          .params = {param_double("factor", 2.0, 1.0, 20.0, "side length factor")},
          .ops = {{"expand",
                   "box + frame -> the expanded box",
                   {in_port("box", "Box2D", "box in the frame"), in_port("frame", "RgbdFrame", "the frame (its size)"),
                    out_port("expanded", "Box2D", "the expanded box, inside the frame")}}}};
}
void ExpandBox::configure(const Params& p, Context&) { factor_ = p.get_double("factor"); }
void ExpandBox::run(std::string_view, Io& io, Context&) {
  const Box2D& b = io.in<Box2D>("box");
  const RgbdFrame& f = io.in<RgbdFrame>("frame");
  const double w = f.color.empty() ? f.intrinsics.width : f.color.width;
  const double h = f.color.empty() ? f.intrinsics.height : f.color.height;
  const double cx = 0.5 * (b.x0 + b.x1), cy = 0.5 * (b.y0 + b.y1);
  const double hw = 0.5 * factor_ * b.width(), hh = 0.5 * factor_ * b.height();
  io.out("expanded", Box2D{std::clamp(cx - hw, 0.0, w), std::clamp(cy - hh, 0.0, h), std::clamp(cx + hw, 0.0, w),
                           std::clamp(cy + hh, 0.0, h)});
}

// ---- video.frame_at
StageSpec FrameAt::spec() {
  return {.type = "video.frame_at",
          .description = "the frame of a video at an index (negative counts from the end), and the stride of a "
                         "search over as many frames as the MLLM is shown",
          .params = {param_int("frames", 96, 1, 100000,
                               "frames a search visits at least (the paper samples 96 for the MLLM)")},
          .ops = {{"at",
                   "video + index -> frame",
                   {in_port("video", "Video", "the video"), in_port("index", "int", "frame index; -1 is the last"),
                    out_port("frame", "RgbdFrame", "the frame")}},
                  {"stride",
                   "video -> a step (its length / frames, at least 1) that visits at least `frames` of its frames",
                   {in_port("video", "Video", "the video"), out_port("step", "int", "the step, at least 1")}}}};
}
std::int64_t stride_for(std::int64_t length, std::int64_t frames) {
  return frames <= 0 ? 1 : std::max<std::int64_t>(1, length / frames);
}
void FrameAt::configure(const Params& p, Context&) { frames_ = int(p.get_int("frames")); }
void FrameAt::run(std::string_view op, Io& io, Context&) {
  const Video& v = io.in<Video>("video");
  if (op == "stride") {
    io.out("step", stride_for(std::int64_t(v.frames.size()), frames_));
    return;
  }
  const std::int64_t n = std::int64_t(v.frames.size()), i = io.in<std::int64_t>("index");
  const std::int64_t k = i < 0 ? n + i : i;
  if (k < 0 || k >= n)
    throw std::out_of_range("video.frame_at: index " + std::to_string(i) + " is outside the video's " +
                            std::to_string(n) + " frames");
  io.out("frame", *v.frames[std::size_t(k)]);
}

// ---- video.tracks
std::optional<double> depth_near(const RgbdFrame& f, const Pixel& px, int window, int max_radius) {
  const CameraIntrinsics& k = f.intrinsics;
  const int u0 = int(std::floor(px.u)), v0 = int(std::floor(px.v));
  std::vector<float> depths;
  for (int r = window; r <= std::max(window, max_radius) && depths.empty(); ++r)
    for (int v = v0 - r; v <= v0 + r; ++v)
      for (int u = u0 - r; u <= u0 + r; ++u) {
        if (u < 0 || v < 0 || u >= f.depth.width || v >= f.depth.height) continue;
        const float z = f.depth.at(u, v);
        if (std::isfinite(z) && z >= k.min_depth && z <= k.max_depth) depths.push_back(z);
      }
  if (depths.empty()) return std::nullopt;
  auto mid = depths.begin() + depths.size() / 2;
  std::nth_element(depths.begin(), mid, depths.end());
  return *mid;
}

Track3D lift_track(const PixelTracks& t, std::size_t k, const Video& video, int window, int max_radius) {
  if (k >= t.tracks.size()) throw std::out_of_range("video.tracks: no track " + std::to_string(k));
  if (t.tracks[k].size() != video.frames.size())
    throw std::invalid_argument("video.tracks: the tracks have " + std::to_string(t.tracks[k].size()) +
                                " samples and the video " + std::to_string(video.frames.size()) + " frames");
  Track3D out;
  for (std::size_t f = 0; f < video.frames.size(); ++f) {
    if (!t.visible[k][f]) continue;
    const RgbdFrame& fr = *video.frames[f];
    const auto z = depth_near(fr, t.tracks[k][f], window, max_radius);
    if (!z) continue;
    out.points.push_back(fr.T_base_camera * fr.intrinsics.unproject(t.tracks[k][f].u, t.tracks[k][f].v, *z));
    out.stamps.push_back(fr.stamp);
  }
  return out;
}

StageSpec Tracks::spec() {
  const auto tracks = [] { return in_port("tracks", "PixelTracks", "pixel tracks through the video"); };
  return {.type = "video.tracks",
          .description = "pixel-track helpers for past-track recovery: a query from a pixel, visibility at the end, "
                         "the last sighting, and the visible samples lifted to the event track P",
          .params = {param_int("window", 2, 0, 20, "half-size of the window whose median valid depth lifts a sample"),
                     param_int("max_radius", 8, 0, 50, "on a hole the window grows up to this half-size"),
                     param_int("min_points", 1, 1, 100000, "fewest lifted samples for a valid event track")},
          .ops = {{"none", "an empty event track (the target was never seen: a uniform prior)",
                   {out_port("track", "Track3D", "the empty track"), out_port("valid", "bool", "false")}},
                  {"at_point", "a point -> a one-sample track (p* as the target's last known position: the "
                               "grasp stage's focus for views around a seen target)",
                   {in_port("point", "Point3", "point in the base frame"),
                    out_port("track", "Track3D", "the one-sample track")}},
                  {"query", "pixel -> a one-point query list",
                   {in_port("pixel", "Pixel", "pixel"), out_port("queries", "PixelList", "the pixel as a query list")}},
                  {"at_end", "whether the first track is seen in the last frame",
                   {tracks(), out_port("visible_at_end", "bool", "seen in the last frame")}},
                  {"last_seen", "the last frame in which the first track is seen, and its pixel there",
                   {tracks(), in_port("video", "Video", "the tracked video"),
                    out_port("frame", "RgbdFrame", "frame of the last sighting"),
                    out_port("pixel", "Pixel", "the track's pixel there"),
                    out_port("index", "int", "its frame index (-1 if never seen)")}},
                  {"cut", "the tracks seen no later than a frame (later samples marked unseen)",
                   {tracks(), in_port("index", "int", "the last frame kept"),
                    out_port("cut", "PixelTracks", "the tracks, unseen after frame index")}},
                  {"lift", "the first track's visible samples with valid depth -> P in the base frame",
                   {tracks(), in_port("video", "Video", "the tracked video"),
                    out_port("track", "Track3D", "event track P = (q_1..q_m), time-ordered"),
                    out_port("valid", "bool", "at least min_points samples were lifted")}}}};
}

void Tracks::configure(const Params& p, Context&) {
  window_ = int(p.get_int("window"));
  max_radius_ = int(p.get_int("max_radius"));
  min_points_ = int(p.get_int("min_points"));
}

void Tracks::run(std::string_view op, Io& io, Context&) {
  if (op == "none") {
    io.out("track", Track3D{});
    io.out("valid", false);
    return;
  }
  if (op == "query") {
    io.out("queries", PixelList{io.in<Pixel>("pixel")});
    return;
  }
  if (op == "at_point") {
    io.out("track", Track3D{{io.in<Vec3>("point")}, {0.0}});
    return;
  }
  const PixelTracks& t = io.in<PixelTracks>("tracks");
  if (t.tracks.empty()) throw std::invalid_argument("video.tracks: no tracks");
  if (op == "at_end") {
    io.out("visible_at_end", !t.visible[0].empty() && bool(t.visible[0].back()));
  } else if (op == "last_seen") {
    const Video& v = io.in<Video>("video");
    std::int64_t last = -1;
    for (std::size_t f = 0; f < t.visible[0].size() && f < v.frames.size(); ++f)
      if (t.visible[0][f]) last = std::int64_t(f);
    io.out("index", last);
    io.out("frame", last >= 0 ? *v.frames[std::size_t(last)] : *v.frames.back());
    io.out("pixel", last >= 0 ? t.tracks[0][std::size_t(last)] : Pixel{});
  } else if (op == "cut") {
    PixelTracks c = t;
    const std::int64_t last = io.in<std::int64_t>("index");
    for (auto& vis : c.visible)
      for (std::size_t f = std::size_t(std::max<std::int64_t>(last + 1, 0)); f < vis.size(); ++f) vis[f] = false;
    io.out("cut", std::move(c));
  } else if (op == "lift") {
    Track3D P = lift_track(t, 0, io.in<Video>("video"), window_, max_radius_);
    io.out("valid", int(P.points.size()) >= min_points_);
    io.out("track", std::move(P));
  } else {
    throw std::logic_error("video.tracks has no op '" + std::string(op) + "'");
  }
}

void register_stages(Registrar& r) {
  r.add<ExpandBox>(ExpandBox::spec());
  r.add<FrameAt>(FrameAt::spec());
  r.add<Tracks>(Tracks::spec());
}

}  // namespace bcse::video_stages

BCSE_PLUGIN("bcse_video", "1.0.0", bcse::video_stages::register_stages)
