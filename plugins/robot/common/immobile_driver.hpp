// A robot driver that cannot move (a recording, a plain video): it serves frames,
// and every motion or grasp command is refused with a reason naming the driver.
// Shared by robot_driver.replay and robot_driver.video so the refusals stay alike.
#pragma once

#include <bcse/roles/robot_driver.hpp>

#include <string>

namespace bcse::robot_common {

class ImmobileRobotDriver : public RobotDriver {
 public:
  std::optional<JointVector> reach_camera(const Pose&, const Map*, Context&) final { return std::nullopt; }
  MotionResult move_camera(const Pose&, const Map*, Context& ctx) final { return {false, refusal("move_camera", ctx)}; }
  MotionResult move_joints(const std::vector<JointVector>&, const Map*, Context& ctx) final {
    return {false, refusal("move_joints", ctx)};
  }
  GraspResult grasp(const Grasp&, const Map*, Context& ctx) final { return {false, false, refusal("grasp", ctx)}; }
  JointVector joints(Context&) final { return {}; }

 protected:
  /// `type`: the stage type ("robot_driver.video"); `why`: why it cannot move.
  ImmobileRobotDriver(std::string type, std::string why) : type_(std::move(type)), why_(std::move(why)) {}

 private:
  std::string refusal(const char* command, const Context& ctx) const {
    return type_ + " '" + ctx.instance_name() + "' refuses " + command + ": " + why_;
  }
  std::string type_, why_;
};

}  // namespace bcse::robot_common
