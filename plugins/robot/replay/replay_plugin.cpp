#include "replay_driver.hpp"

#include <bcse/plugin.hpp>

namespace {
void register_stages(bcse::Registrar& r) {
  r.add<bcse::robot_replay::ReplayRobotDriver>(bcse::robot_replay::ReplayRobotDriver::spec());
}
}  // namespace

BCSE_PLUGIN("bcse_robot_replay", "0.1.0", register_stages)
