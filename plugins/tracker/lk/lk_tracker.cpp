#include "lk_tracker.hpp"

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>

namespace bcse::tracker_lk {
namespace {

cv::Mat gray_of(const ColorImage& c) {
  if (c.empty() || c.channels != 3) throw std::runtime_error("tracker.lk: frames need an RGB colour image");
  const cv::Mat rgb(c.height, c.width, CV_8UC3, const_cast<std::uint8_t*>(c.data.data()));
  cv::Mat g;
  cv::cvtColor(rgb, g, cv::COLOR_RGB2GRAY);
  return g;
}

/// Pyramids built on demand and dropped once no point can be anchored there.
class Pyramids {
 public:
  Pyramids(const Video& v, const LkOptions& o) : video_(v), o_(o) {}
  const std::vector<cv::Mat>& at(std::size_t f) {
    auto it = cache_.find(f);
    if (it != cache_.end()) return it->second;
    std::vector<cv::Mat> pyr;
    cv::buildOpticalFlowPyramid(gray_of(video_.frames[f]->color), pyr, cv::Size(o_.window, o_.window), o_.levels);
    return cache_.emplace(f, std::move(pyr)).first->second;
  }
  void drop_outside(std::int64_t lo, std::int64_t hi) {
    for (auto it = cache_.begin(); it != cache_.end();)
      it = (std::int64_t(it->first) < lo || std::int64_t(it->first) > hi) ? cache_.erase(it) : std::next(it);
  }

 private:
  const Video& video_;
  const LkOptions& o_;
  std::map<std::size_t, std::vector<cv::Mat>> cache_;
};

struct Step {
  std::vector<cv::Point2f> to;
  std::vector<bool> ok;
  std::vector<double> fb;
};

// LK from `a` to `b` and back; a step is accepted when both directions converge,
// the round trip returns within the threshold and the patch still matches.
Step lk_step(const std::vector<cv::Mat>& a, const std::vector<cv::Mat>& b, const std::vector<cv::Point2f>& from,
             const LkOptions& o, int width, int height) {
  Step s;
  const std::size_t n = from.size();
  s.ok.assign(n, false);
  s.fb.assign(n, -1.0);
  if (n == 0) return s;
  std::vector<unsigned char> st1, st2;
  std::vector<float> err1, err2;
  std::vector<cv::Point2f> back;
  const cv::TermCriteria term(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01);
  const cv::Size win(o.window, o.window);
  cv::calcOpticalFlowPyrLK(a, b, from, s.to, st1, err1, win, o.levels, term);
  back = from;  // initial guess for the backward pass
  cv::calcOpticalFlowPyrLK(b, a, s.to, back, st2, err2, win, o.levels, term, cv::OPTFLOW_USE_INITIAL_FLOW);
  for (std::size_t i = 0; i < n; ++i) {
    if (!st1[i] || !st2[i]) continue;
    const cv::Point2f& p = s.to[i];
    if (!(p.x >= 0 && p.y >= 0 && p.x < width && p.y < height)) continue;
    s.fb[i] = std::hypot(back[i].x - from[i].x, back[i].y - from[i].y);
    s.ok[i] = s.fb[i] <= o.fb_threshold && err1[i] <= o.max_residual;
  }
  return s;
}

void check_options(const LkOptions& o) {
  if (o.window < 3 || o.levels < 0 || o.fb_threshold <= 0 || o.max_gap < 1 || o.patch < 3 || o.max_appearance < 0 ||
      o.still_residual < 0 || o.max_depth_step < 0)
    throw std::invalid_argument("tracker.lk: window >= 3, levels >= 0, fb_threshold > 0, max_gap >= 1, patch >= 3 and "
                                "non-negative max_appearance, still_residual and max_depth_step are needed");
}

cv::Mat patch_at(const cv::Mat& gray, const cv::Point2f& p, int side) {
  cv::Mat out;
  cv::getRectSubPix(gray, cv::Size(side, side), p, out, CV_32F);
  return out;
}

double mean_abs_diff(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_L1) / double(a.total()); }

// Median valid depth in a 5x5 window, where the depth image is registered to the colour image
// (same size); nullopt otherwise (holes, or unregistered depth such as 7-Scenes').
std::optional<double> depth_at(const RgbdFrame& f, const cv::Point2f& p) {
  if (f.depth.empty() || f.depth.width != f.color.width || f.depth.height != f.color.height) return std::nullopt;
  std::vector<float> z;
  const int u0 = int(std::floor(p.x)), v0 = int(std::floor(p.y));
  for (int v = v0 - 2; v <= v0 + 2; ++v)
    for (int u = u0 - 2; u <= u0 + 2; ++u) {
      if (u < 0 || v < 0 || u >= f.depth.width || v >= f.depth.height) continue;
      const float d = f.depth.at(u, v);
      if (std::isfinite(d) && d >= f.intrinsics.min_depth && d <= f.intrinsics.max_depth) z.push_back(d);
    }
  if (z.empty()) return std::nullopt;
  std::nth_element(z.begin(), z.begin() + long(z.size() / 2), z.end());
  return z[z.size() / 2];
}

}  // namespace

PixelTracks track_lk(const Video& video, std::int64_t query_frame, const PixelList& queries, const LkOptions& o) {
  check_options(o);
  const auto nf = static_cast<std::int64_t>(video.frames.size());
  if (query_frame < 0 || query_frame >= nf)
    throw std::out_of_range("tracker.lk: query frame " + std::to_string(query_frame) + " is outside the video's " +
                            std::to_string(nf) + " frames");
  const std::size_t nq = queries.size();
  PixelTracks out;
  out.tracks.assign(nq, std::vector<Pixel>(std::size_t(nf)));
  out.visible.assign(nq, std::vector<bool>(std::size_t(nf), false));
  const int w = video.frames[std::size_t(query_frame)]->color.width;
  const int h = video.frames[std::size_t(query_frame)]->color.height;
  for (std::size_t k = 0; k < nq; ++k) {
    out.tracks[k][std::size_t(query_frame)] = queries[k];
    out.visible[k][std::size_t(query_frame)] = true;
  }
  // Each point's appearance in the query frame, and its depth there (registered depth only).
  std::vector<cv::Mat> appearance(nq);
  std::vector<std::optional<double>> query_depth(nq);
  {
    Pyramids pyr(video, o);
    for (std::size_t k = 0; k < nq; ++k) {
      const cv::Point2f p(float(queries[k].u), float(queries[k].v));
      appearance[k] = patch_at(pyr.at(std::size_t(query_frame))[0], p, o.patch);
      query_depth[k] = depth_at(*video.frames[std::size_t(query_frame)], p);
    }
  }
  const float margin = float(o.patch / 2);
  for (const int dir : {+1, -1}) {
    Pyramids pyr(video, o);
    // Each point is tracked from its anchor: the last frame where it was seen.
    std::vector<std::int64_t> anchor(nq, query_frame);
    std::vector<cv::Point2f> pos(nq);
    std::vector<std::optional<double>> depth = query_depth;
    for (std::size_t k = 0; k < nq; ++k) pos[k] = cv::Point2f(float(queries[k].u), float(queries[k].v));
    for (std::int64_t f = query_frame + dir; f >= 0 && f < nf; f += dir) {
      const RgbdFrame& frame = *video.frames[std::size_t(f)];
      std::map<std::int64_t, std::vector<std::size_t>> groups;
      for (std::size_t k = 0; k < nq; ++k)
        if (std::abs(f - anchor[k]) <= o.max_gap) groups[anchor[k]].push_back(k);
      for (const auto& [a, ks] : groups) {
        std::vector<cv::Point2f> from;
        for (std::size_t k : ks) from.push_back(pos[k]);
        const std::vector<cv::Mat>& pa = pyr.at(std::size_t(a));
        const std::vector<cv::Mat>& pf = pyr.at(std::size_t(f));
        const Step s = lk_step(pa, pf, from, o, w, h);
        for (std::size_t i = 0; i < ks.size(); ++i) {
          const std::size_t k = ks[i];
          // Where LK cannot move a point (no texture), it is still seen if its patch did not change.
          const bool still = !s.ok[i] && o.still_residual > 0 &&
                             mean_abs_diff(patch_at(pa[0], pos[k], o.patch), patch_at(pf[0], pos[k], o.patch)) <=
                                 o.still_residual;
          if (!s.ok[i] && !still) continue;
          const cv::Point2f to = s.ok[i] ? s.to[i] : pos[k];
          // A patch reaching over the image border is mostly the border's copy: out of view.
          if (to.x < margin || to.y < margin || to.x > w - 1 - margin || to.y > h - 1 - margin) continue;
          // Occluded when it no longer looks like the query, or its depth jumped (something in front).
          if (o.max_appearance > 0 && mean_abs_diff(appearance[k], patch_at(pf[0], to, o.patch)) > o.max_appearance)
            continue;
          const std::optional<double> z = o.max_depth_step > 0 ? depth_at(frame, to) : std::nullopt;
          if (z && depth[k] && std::abs(*z - *depth[k]) > o.max_depth_step * double(std::abs(f - a)) + 0.02 * *depth[k])
            continue;
          anchor[k] = f, pos[k] = to;
          if (z) depth[k] = z;
        }
      }
      for (std::size_t k = 0; k < nq; ++k) {
        out.tracks[k][std::size_t(f)] = {pos[k].x, pos[k].y};  // last seen position while lost
        out.visible[k][std::size_t(f)] = anchor[k] == f;
      }
      pyr.drop_outside(dir > 0 ? f - o.max_gap : f, dir > 0 ? f : f + o.max_gap);
    }
  }
  return out;
}

std::vector<double> forward_backward_error(const ColorImage& a, const ColorImage& b, const PixelList& queries,
                                           const LkOptions& o, PixelList* tracked) {
  check_options(o);
  std::vector<cv::Mat> pa, pb;
  cv::buildOpticalFlowPyramid(gray_of(a), pa, cv::Size(o.window, o.window), o.levels);
  cv::buildOpticalFlowPyramid(gray_of(b), pb, cv::Size(o.window, o.window), o.levels);
  std::vector<cv::Point2f> from;
  for (const Pixel& p : queries) from.emplace_back(float(p.u), float(p.v));
  LkOptions loose = o;
  loose.fb_threshold = 1e9;  // report the error itself; the caller judges it
  loose.max_residual = 1e9;
  const Step s = lk_step(pa, pb, from, loose, b.width, b.height);
  if (tracked) {
    tracked->clear();
    for (const auto& p : s.to) tracked->push_back({p.x, p.y});
  }
  return s.fb;
}

StageSpec LkTracker::spec() {
  return {.type = "tracker.lk",
          .description = "pyramidal Lucas-Kanade point tracking (OpenCV) with a forward-backward check and per-frame "
                         "visibility, both ways from the query frame at the full frame rate",
          .params = {param_int("window", 21, 5, 101, "LK window side, pixels"),
                     param_int("levels", 3, 0, 8, "pyramid levels above the base image"),
                     param_double("fb_threshold", 1.0, 0.01, 50.0,
                                  "largest forward-backward error of an accepted step, pixels"),
                     param_double("max_residual", 25.0, 0.1, 255.0,
                                  "largest mean absolute patch difference (0-255) of an accepted step"),
                     param_int("max_gap", 15, 1, 1000,
                               "frames a lost point is still searched for from where it was last seen"),
                     param_int("patch", 11, 3, 101, "side of the appearance patch of the occlusion tests, pixels"),
                     param_double("max_appearance", 30.0, 0.0, 255.0,
                                  "occluded when the patch differs from the query frame's by more (mean absolute, "
                                  "0-255); 0: off"),
                     param_double("still_residual", 3.0, 0.0, 255.0,
                                  "a point LK cannot move (no texture) stays seen where its patch changed by at most "
                                  "this; 0: off"),
                     param_double("max_depth_step", 0.03, 0.0, 10.0,
                                  "occluded when the depth jumps by more per frame (metres, +2 %), where depth is "
                                  "registered to colour (same size); 0: off")}};
}

void LkTracker::configure(const Params& p, Context&) {
  options_.window = static_cast<int>(p.get_int("window"));
  options_.levels = static_cast<int>(p.get_int("levels"));
  options_.fb_threshold = p.get_double("fb_threshold");
  options_.max_residual = p.get_double("max_residual");
  options_.max_gap = static_cast<int>(p.get_int("max_gap"));
  options_.patch = static_cast<int>(p.get_int("patch"));
  options_.max_appearance = p.get_double("max_appearance");
  options_.still_residual = p.get_double("still_residual");
  options_.max_depth_step = p.get_double("max_depth_step");
}

PixelTracks LkTracker::track(const Video& video, std::int64_t query_frame, const PixelList& queries, Context&) {
  return track_lk(video, query_frame, queries, options_);
}

}  // namespace bcse::tracker_lk
