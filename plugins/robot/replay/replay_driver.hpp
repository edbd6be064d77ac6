// robot_driver.replay: a recording stands in for the robot. The history is the recorded frames,
// observations come from the recording, and every motion or grasp command is refused, naming this
// driver, because a recording cannot move.
#pragma once

#include "../common/immobile_driver.hpp"
#include <bcse/world/replay.hpp>

#include <memory>
#include <string>

namespace bcse::robot_replay {

class ReplayRobotDriver final : public robot_common::ImmobileRobotDriver {
 public:
  ReplayRobotDriver() : ImmobileRobotDriver("robot_driver.replay", "it serves recorded frames and cannot move a robot") {}
  static StageSpec spec();

  void configure(const Params& params, Context& ctx) override;
  void reset(const EpisodeSpec& episode, Context& ctx) override;

  std::vector<EpisodeSpec> episodes(const std::string& scene, Context& ctx) override;
  Video history(Context& ctx) override;
  RgbdFrame observe(Context& ctx) override;

 private:
  const world::ReplayRecording& load(const std::string& folder);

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
