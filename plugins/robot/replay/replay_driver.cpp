#include "replay_driver.hpp"

#include <stdexcept>

namespace bcse::robot_replay {

StageSpec ReplayRobotDriver::spec() {
  return {
      .type = "robot_driver.replay",
      .description = "recorded RGB-D frames with camera poses (colour PNG, 16-bit depth PNG in mm, 4x4 pose text, "
                     "camera-intrinsics.txt) served as the robot; refuses every motion and grasp",
      .params = {
          param_path("recording", "", "folder of the recording; the episode's scene overrides it when set"),
          param_string("instruction", "", {}, "instruction of the single episode the recording offers"),
          param_int("history_frames", 0, 0, 100000,
                    "frames that form the history video (the last is the initial observation); 0: all"),
          param_bool("advance_on_observe", false,
                     "each observe returns the next recorded frame (the recorded camera path) instead of the "
                     "initial observation"),
          param_double("fps", 30.0, 0.1, 1000.0, "frame rate of the recording (stamps)"),
      },
  };
}

void ReplayRobotDriver::configure(const Params& p, Context&) {
  default_recording_ = p.get_string("recording");
  instruction_ = p.get_string("instruction");
  history_frames_ = p.get_int("history_frames");
  advance_on_observe_ = p.get_bool("advance_on_observe");
  fps_ = p.get_double("fps");
}

const world::ReplayRecording& ReplayRobotDriver::load(const std::string& folder) {
  const std::string dir = folder.empty() ? default_recording_ : folder;
  if (dir.empty()) throw std::runtime_error("robot_driver.replay: no recording (set the 'recording' param or a scene)");
  if (!recording_ || loaded_ != dir) {
    recording_ = std::make_shared<const world::ReplayRecording>(world::load_replay_folder(dir, fps_));
    loaded_ = dir;
  }
  return *recording_;
}

std::vector<EpisodeSpec> ReplayRobotDriver::episodes(const std::string& scene, Context&) {
  EpisodeSpec e;
  e.scene = scene.empty() ? default_recording_ : scene;
  e.instruction = instruction_;
  load(e.scene);  // fail early on a bad folder
  return {e};
}

void ReplayRobotDriver::reset(const EpisodeSpec& episode, Context&) {
  load(episode.scene);
  cursor_ = 0;
}

Video ReplayRobotDriver::history(Context&) {
  const auto& r = load(loaded_);
  std::size_t n = r.video.frames.size();
  if (history_frames_ > 0) n = std::min<std::size_t>(n, static_cast<std::size_t>(history_frames_));
  Video v;
  v.fps = r.video.fps;
  v.frames.assign(r.video.frames.begin(), r.video.frames.begin() + static_cast<std::ptrdiff_t>(n));
  cursor_ = n - 1;  // the camera now holds the initial observation
  return v;
}

RgbdFrame ReplayRobotDriver::observe(Context&) {
  const auto& r = load(loaded_);
  if (advance_on_observe_ && cursor_ + 1 < r.video.frames.size()) ++cursor_;
  return *r.video.frames.at(cursor_);
}

}  // namespace bcse::robot_replay
