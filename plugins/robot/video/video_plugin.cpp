#include "video_driver.hpp"

#include <bcse/plugin.hpp>

namespace {
void register_stages(bcse::Registrar& r) {
  r.add<bcse::robot_video::VideoRobotDriver>(bcse::robot_video::VideoRobotDriver::spec());
}
}  // namespace

BCSE_PLUGIN("bcse_robot_video", "1.0.0", register_stages)
