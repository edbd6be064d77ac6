// TAP-Vid point-tracking metrics (as CoTracker3 is evaluated): coordinates
// scaled to 256x256; position accuracy = share of truly visible samples within
// 1, 2, 4, 8, 16 px, averaged; occlusion accuracy = share of samples whose
// visibility is predicted right; average Jaccard = TP / (visible + FP) averaged
// over the same thresholds. The query frame is excluded.
#pragma once

#include <bcse/roles/tracker.hpp>

#include <cmath>
#include <stdexcept>

namespace bcse::tapvid {

struct Scores {
  double position_accuracy = 0;   ///< < delta^x_avg >
  double occlusion_accuracy = 0;  ///< OA
  double average_jaccard = 0;     ///< AJ
  long samples = 0;               ///< (point, frame) pairs scored
  long visible = 0;               ///< of which truly visible
};

inline Scores score(const PixelTracks& pred, const PixelTracks& truth, std::int64_t query_frame, int width,
                    int height) {
  if (pred.tracks.size() != truth.tracks.size()) throw std::invalid_argument("tapvid: track counts differ");
  const double sx = 256.0 / width, sy = 256.0 / height;
  const double thresholds[] = {1, 2, 4, 8, 16};
  long n = 0, vis = 0, occ_right = 0;
  long tp[5] = {}, fp[5] = {}, within[5] = {};
  for (std::size_t k = 0; k < truth.tracks.size(); ++k)
    for (std::size_t f = 0; f < truth.tracks[k].size(); ++f) {
      if (std::int64_t(f) == query_frame) continue;
      const bool tv = truth.visible[k][f], pv = pred.visible[k][f];
      ++n;
      occ_right += tv == pv;
      vis += tv;
      const double d = std::hypot((pred.tracks[k][f].u - truth.tracks[k][f].u) * sx,
                                  (pred.tracks[k][f].v - truth.tracks[k][f].v) * sy);
      for (int i = 0; i < 5; ++i) {
        const bool close = d < thresholds[i];
        if (tv && close) ++within[i];
        if (tv && pv && close) ++tp[i];
        if (pv && !(tv && close)) ++fp[i];
      }
    }
  Scores s;
  s.samples = n, s.visible = vis;
  if (n == 0) return s;
  s.occlusion_accuracy = double(occ_right) / n;
  for (int i = 0; i < 5; ++i) {
    if (vis > 0) s.position_accuracy += double(within[i]) / vis / 5;
    if (vis + fp[i] > 0) s.average_jaccard += double(tp[i]) / double(vis + fp[i]) / 5;
  }
  return s;
}

}  // namespace bcse::tapvid
