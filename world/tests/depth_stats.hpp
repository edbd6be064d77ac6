// Where a depth image's invalid pixels fall, measured along rows (the stereo and structured-light
// matching direction): runs of invalid pixels between two valid ones are "edge bands" when the
// depths either side differ by more than `jump` (relative), "surface holes" otherwise.
#pragma once

#include <bcse/types.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace bcse::world::test {

struct DepthStats {
  double invalid = 0;          ///< invalid pixels / all pixels
  double surface_holes = 0;    ///< pixels in surface-hole runs / all pixels
  double edge_share = 0;       ///< pixels in edge bands / invalid pixels not touching the image border
  double banded_edges = 0;     ///< depth jumps with an invalid band between them / all depth jumps along rows
  double far_side_left = 0;    ///< edge bands whose far side is on the left / all edge bands
  double median_band = 0;      ///< median edge band width, pixels
  long jumps = 0;              ///< depth jumps seen (banded or not)
};

inline DepthStats depth_stats(const DepthImage& d, double jump = 0.04) {
  DepthStats s;
  long invalid = 0, surface = 0, edge = 0, inner = 0, banded = 0, unbanded = 0, far_left = 0;
  std::vector<int> widths;
  for (int y = 0; y < d.height; ++y) {
    int x = 0;
    while (x < d.width) {
      const float z = d.at(x, y);
      if (z > 0) {
        if (x + 1 < d.width) {
          const float zn = d.at(x + 1, y);
          if (zn > 0 && std::abs(zn - z) > jump * std::min(z, zn)) ++unbanded;
        }
        ++x;
        continue;
      }
      int e = x;
      while (e < d.width && !(d.at(e, y) > 0)) ++e;
      const int w = e - x;
      invalid += w;
      if (x > 0 && e < d.width) {
        inner += w;
        const float zl = d.at(x - 1, y), zr = d.at(e, y);
        if (std::abs(zl - zr) > jump * std::min(zl, zr)) {
          edge += w, ++banded, widths.push_back(w);
          if (zl > zr) ++far_left;
        } else {
          surface += w;
        }
      }
      x = e;
    }
  }
  const double n = static_cast<double>(d.width) * d.height;
  s.invalid = invalid / n;
  s.surface_holes = surface / n;
  s.edge_share = inner ? double(edge) / inner : 0;
  s.jumps = banded + unbanded;
  s.banded_edges = s.jumps ? double(banded) / s.jumps : 0;
  s.far_side_left = banded ? double(far_left) / banded : 0;
  if (!widths.empty()) {
    std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
    s.median_band = widths[widths.size() / 2];
  }
  return s;
}

}  // namespace bcse::world::test
