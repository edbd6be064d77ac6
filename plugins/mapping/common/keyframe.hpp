// Keyframe policy shared by the mapping backends: a frame becomes a new map
// keyframe once the camera has moved far enough from the last one (paper: 0.10 m
// of translation or 15 degrees of rotation).
#pragma once

#include <bcse/types.hpp>

#include <cmath>
#include <optional>

namespace bcse::mapping {

struct KeyframePolicy {
  double translation = 0.10;  ///< metres; 0 takes every frame
  double rotation_deg = 15.0;  ///< degrees; 0 takes every frame

  /// True when `now` is at least `translation` or `rotation_deg` away from `last`
  /// (or there is no keyframe yet).
  bool is_new(const std::optional<Pose>& last, const Pose& now) const {
    if (!last) return true;
    const double dt = (now.translation() - last->translation()).norm();
    const double angle = Eigen::AngleAxisd(last->linear().transpose() * now.linear()).angle() * 180.0 / M_PI;
    return dt >= translation || angle >= rotation_deg;
  }
};

}  // namespace bcse::mapping
