// robot_driver.video: a plain RGB video (MP4 and friends through OpenCV's
// VideoCapture, or a folder of image frames) stands in for the robot, for
// reasoning over egocentric clips. No depth, no poses: the history is the
// video, observe() is its last frame, and every motion or grasp is refused.
#pragma once

#include <bcse/roles/robot_driver.hpp>

#include <memory>

namespace bcse::robot_video {

/// Reads a video file or a folder of frames (sorted by name), at most `max_side`
/// pixels on the longer side (0: as recorded). Throws naming the file.
Video read_video(const std::string& path, double folder_fps, int max_side);

class VideoRobotDriver final : public RobotDriver {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  void reset(const EpisodeSpec& episode, Context& ctx) override;
  std::vector<EpisodeSpec> episodes(const std::string& scene, Context& ctx) override;
  Video history(Context& ctx) override;
  RgbdFrame observe(Context& ctx) override;
  std::optional<JointVector> reach_camera(const Pose& T_base_camera, const Map* map, Context& ctx) override;
  MotionResult move_camera(const Pose& T_base_camera, const Map* map, Context& ctx) override;
  MotionResult move_joints(const std::vector<JointVector>& path, const Map* map, Context& ctx) override;
  GraspResult grasp(const Grasp& grasp, const Map* map, Context& ctx) override;
  JointVector joints(Context& ctx) override;

 private:
  std::string refusal(const char* command, const Context& ctx) const;
  std::string path_, instruction_, loaded_;
  double fps_ = 15;
  int max_side_ = 0;
  std::shared_ptr<const Video> video_;
};

}  // namespace bcse::robot_video
