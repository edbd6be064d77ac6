// robot_driver.video: a plain RGB video (MP4 and friends through OpenCV's
// VideoCapture, or a folder of image frames) stands in for the robot, for
// reasoning over egocentric clips. No depth, no poses: the history is the
// video, observe() is its last frame, and every motion or grasp is refused.
#pragma once

#include "../common/immobile_driver.hpp"

#include <memory>

namespace bcse::robot_video {

/// Reads a video file or a folder of frames (sorted by name), at most `max_side`
/// pixels on the longer side (0: as recorded). Throws naming the file.
Video read_video(const std::string& path, double folder_fps, int max_side);

class VideoRobotDriver final : public robot_common::ImmobileRobotDriver {
 public:
  VideoRobotDriver() : ImmobileRobotDriver("robot_driver.video", "a plain video cannot move a robot") {}
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  void reset(const EpisodeSpec& episode, Context& ctx) override;
  std::vector<EpisodeSpec> episodes(const std::string& scene, Context& ctx) override;
  Video history(Context& ctx) override;
  RgbdFrame observe(Context& ctx) override;

 private:
  std::string path_, instruction_, loaded_;
  double fps_ = 15;
  int max_side_ = 0;
  std::shared_ptr<const Video> video_;
};

}  // namespace bcse::robot_video
