// robot_driver.replay: a recording stands in for the robot. The history is the recorded frames,
// observations come from the recording, and every motion or grasp command is refused, naming this
// driver, because a recording cannot move.
#pragma once

#include <bcse/roles/robot_driver.hpp>
#include <bcse/world/replay.hpp>

#include <memory>
#include <string>

namespace bcse::robot_replay {

class ReplayRobotDriver final : public RobotDriver {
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
  const world::ReplayRecording& load(const std::string& folder);
  std::string refusal(const char* command, const Context& ctx) const;

  std::string default_recording_;
  std::string instruction_;
  std::int64_t history_frames_ = 0;
  bool advance_on_observe_ = false;
  double fps_ = 30.0;

  std::string loaded_;  // folder of `recording_`
  std::shared_ptr<const world::ReplayRecording> recording_;
  std::size_t cursor_ = 0;  // frame the camera is "at"
};

}  // namespace bcse::robot_replay
