// The built shared object loads through the framework's loader and registers
// a robot driver the core can use through its own typeinfo.
#include <bcse/framework/loader.hpp>
#include <bcse/framework/registry.hpp>
#include <bcse/roles/robot_driver.hpp>

#include <gtest/gtest.h>

#include <algorithm>

using namespace bcse;

TEST(RobotSimPlugin, LoadsAndRegistersTheDriver) {
  Registry registry;
  PluginLoadError error;
  ASSERT_TRUE(load_plugin(BCSE_ROBOT_SIM_MODULE, registry, error)) << error.str();
  const StageType* t = registry.find("robot_driver.sim");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->spec.role, "robot_driver");
  std::vector<std::string> ops;
  for (const auto& op : t->spec.ops) ops.push_back(op.name);
  for (const char* op : {"history", "observe", "move_camera", "grasp"}) {
    EXPECT_NE(std::find(ops.begin(), ops.end(), op), ops.end()) << op;
  }
  std::vector<std::string> params;
  for (const auto& p : t->spec.params) params.push_back(p.name);
  for (const char* p : {"scene", "urdf", "scene_padding", "finger_force"}) {
    EXPECT_NE(std::find(params.begin(), params.end(), p), params.end()) << p;
  }
  auto stage = t->factory();
  EXPECT_NE(dynamic_cast<RobotDriver*>(stage.get()), nullptr);
}
