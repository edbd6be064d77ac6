#include "sim_driver.hpp"

#include <bcse/plugin.hpp>

namespace {
void register_stages(bcse::Registrar& r) { r.add<bcse::robot_sim::SimRobotDriver>(bcse::robot_sim::SimRobotDriver::spec()); }
}  // namespace

BCSE_PLUGIN("bcse_robot_sim", "0.1.0", register_stages)
