// Recorded RGB-D frames from a folder in the 7-Scenes / tsdf-fusion layout.
#pragma once

#include <bcse/types.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace bcse::world {

struct ReplayRecording {
  CameraIntrinsics intrinsics;
  std::vector<std::string> frame_names;  ///< "frame-000150", ...
  Video video;                           ///< frames in name order; T_base_camera = camera-to-world pose
};

/// Bounds of a replay folder (world/README.md): frames, bytes of each image and
/// of each text file; images are also at most kMaxImageSide pixels a side.
constexpr std::size_t kMaxReplayFrames = 2000;
constexpr std::uintmax_t kMaxReplayImageBytes = 64u << 20;
constexpr std::uintmax_t kMaxReplayTextBytes = 1u << 20;

/// Loads frame-*.color.png, frame-*.depth.png (16-bit mm, 0 and 65535 invalid) and frame-*.pose.txt
/// (4x4 row-major camera-to-world) plus camera-intrinsics.txt (3x3 K). Throws std::runtime_error
/// naming the file on any problem.
ReplayRecording load_replay_folder(const std::filesystem::path& dir, double fps = 30.0);

/// Reads a 4x4 row-major pose text file.
Pose read_pose_txt(const std::filesystem::path& path);

}  // namespace bcse::world
