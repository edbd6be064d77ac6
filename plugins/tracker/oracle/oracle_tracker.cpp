#include "oracle_tracker.hpp"

#include <cmath>
#include <stdexcept>

namespace bcse::tracker_oracle {
namespace {

std::optional<float> valid_depth(const RgbdFrame& f, int u, int v) {
  if (u < 0 || v < 0 || u >= f.depth.width || v >= f.depth.height) return std::nullopt;
  const float z = f.depth.at(u, v);
  if (!std::isfinite(z) || z < f.intrinsics.min_depth || z > f.intrinsics.max_depth) return std::nullopt;
  return z;
}

MaskImage mask_at(const GroundTruth& gt, const RgbdFrame& f) {
  auto m = gt.instance_mask(f.stamp);
  if (!m) throw std::runtime_error("tracker.oracle: no ground-truth mask for the frame at t=" + std::to_string(f.stamp));
  return std::move(*m);
}

}  // namespace

PixelTracks true_tracks(const GroundTruth& gt, const Video& video, std::int64_t query_frame, const PixelList& queries,
                        const OracleTrackOptions& o) {
  const auto nf = static_cast<std::int64_t>(video.frames.size());
  if (query_frame < 0 || query_frame >= nf)
    throw std::out_of_range("tracker.oracle: query frame " + std::to_string(query_frame) + " is outside the video's " +
                            std::to_string(nf) + " frames");
  const RgbdFrame& q = *video.frames[std::size_t(query_frame)];
  const MaskImage qmask = mask_at(gt, q);
  const std::size_t nq = queries.size();
  PixelTracks out;
  out.tracks.assign(nq, std::vector<Pixel>(std::size_t(nf)));
  out.visible.assign(nq, std::vector<bool>(std::size_t(nf), false));

  // Each query as a point in its body's frame (id 0: the static background).
  std::vector<int> ids(nq, 0);
  std::vector<std::optional<Vec3>> local(nq);
  for (std::size_t k = 0; k < nq; ++k) {
    const int u = int(std::floor(queries[k].u)), v = int(std::floor(queries[k].v));
    const auto z = valid_depth(q, u, v);
    if (!z) continue;  // no depth under the query: it cannot be followed in 3D
    const Vec3 X = q.T_base_camera * q.intrinsics.unproject(queries[k].u, queries[k].v, *z);
    ids[k] = qmask.at(u, v);
    const auto T = ids[k] ? gt.instance_pose(ids[k], q.stamp) : std::optional<Pose>(Pose::Identity());
    if (!T) continue;
    local[k] = T->inverse() * X;
  }
  for (std::int64_t fi = 0; fi < nf; ++fi) {
    const RgbdFrame& f = *video.frames[std::size_t(fi)];
    const MaskImage mask = fi == query_frame ? qmask : mask_at(gt, f);
    const Pose T_cam_base = f.T_base_camera.inverse();
    for (std::size_t k = 0; k < nq; ++k) {
      if (fi == query_frame) {
        out.tracks[k][std::size_t(fi)] = queries[k];
        out.visible[k][std::size_t(fi)] = true;
        continue;
      }
      if (!local[k]) continue;
      const auto T = ids[k] ? gt.instance_pose(ids[k], f.stamp) : std::optional<Pose>(Pose::Identity());
      if (!T) continue;
      const Vec3 pc = T_cam_base * (*T * *local[k]);
      const auto px = f.intrinsics.project(pc);
      if (!px) continue;
      out.tracks[k][std::size_t(fi)] = {px->x(), px->y()};
      const int u = int(std::floor(px->x())), v = int(std::floor(px->y()));
      if (!f.intrinsics.contains(px->x(), px->y()) || mask.at(u, v) != ids[k]) continue;
      const auto z = valid_depth(f, u, v);
      out.visible[k][std::size_t(fi)] = z && std::abs(*z - pc.z()) <= o.depth_tolerance + 0.01 * pc.z();
    }
  }
  return out;
}

StageSpec OracleTracker::spec() {
  return {.type = "tracker.oracle",
          .description = "simulation-only true pixel tracks from the world's poses, depth and instance masks "
                         "(reads ground truth)",
          .params = {param_double("depth_tolerance", 0.01, 0.0, 1.0,
                                  "metres (plus 1% of the depth) between the moved point and the seen surface for a "
                                  "sample to count as visible")}};
}

void OracleTracker::configure(const Params& p, Context&) { options_.depth_tolerance = p.get_double("depth_tolerance"); }

PixelTracks OracleTracker::track(const Video& video, std::int64_t query_frame, const PixelList& queries, Context& ctx) {
  const GroundTruth* gt = ctx.ground_truth();
  if (!gt)
    throw std::runtime_error("tracker.oracle reads simulation ground truth, and this episode's driver has none; "
                             "use tracker.lk on real or replayed data");
  return true_tracks(*gt, video, query_frame, queries, options_);
}

}  // namespace bcse::tracker_oracle
