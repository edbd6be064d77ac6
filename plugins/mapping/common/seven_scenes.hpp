// The 50 real RGB-D frames of ../shared/data/rgbd-7scenes-50 (7-Scenes via
// andyzeng/tsdf-fusion) as RgbdFrames in the world frame of their pose files:
// depth in metres (0 and 65535 invalid), fx = fy = 585, cx = 320, cy = 240.
#pragma once

#include <bcse/types.hpp>

#include <filesystem>
#include <vector>

namespace bcse::mapping {

/// Frames 150..199 in order; depth cut at `max_depth` metres. Throws naming the
/// missing file when the folder is incomplete.
std::vector<RgbdFrame> load_seven_scenes(const std::filesystem::path& dir, double max_depth = 6.0);

}  // namespace bcse::mapping
