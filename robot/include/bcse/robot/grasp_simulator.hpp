// Physical grasp execution with Bullet: approach, force-limited closing, lift,
// hold. Only the gripper is simulated (the arm's path is checked separately by
// the collision checker); deterministic for equal inputs.
#pragma once

#include <bcse/robot/collision_object.hpp>
#include <bcse/robot/robot_model.hpp>
#include <bcse/types.hpp>

#include <string>
#include <utility>
#include <vector>

namespace bcse::robot {

/// A rigid body of the scene. Frames: the robot base frame, z up (gravity -z).
struct PhysicsBody {
  std::string name;
  Pose pose = Pose::Identity();        ///< body frame in the base frame
  std::vector<CollisionObject> parts;  ///< shapes, poses in the body frame
  double mass = 0;                     ///< kg; 0 = static (table, walls)
  double friction = 0.6;               ///< Coulomb coefficient (combined by product)
  double rolling_friction = 0.0;
  double spinning_friction = 0.0;      ///< torsional friction (m), resists turning about the contact normal
  double restitution = 0.0;
};

/// Gripper geometry in the grasp frame (z approach, y closing axis).
struct GripperSpec {
  Vec3 palm_size = Vec3(0.054, 0.08, 0.065);
  Pose T_grasp_palm = Pose::Identity();  ///< palm box centre in the grasp frame
  Vec3 finger_size = Vec3(0.026, 0.01, 0.096);
  double finger_centre_z = -0.022;  ///< finger box centre along the approach axis
  double max_opening = 0.106;       ///< distance between the inner faces, fully open
  double finger_mass = 0.068;
  double finger_friction = 1.0;
  double finger_spinning_friction = 0.01;
  double max_force = 50;  ///< strongest squeeze the hardware allows (N per finger)
  /// Reads the palm and finger boxes of links gripper_base, gripper_finger_r and
  /// gripper_finger_l (as in the project's URDF); throws when they are missing.
  static GripperSpec from_model(const RobotModel& model);
};

struct GraspSimOptions {
  double time_step = 1.0 / 240.0;  ///< fixed
  int solver_iterations = 60;
  double settle_time = 0.2;        ///< s, bodies come to rest before the approach
  double approach_distance = 0.08; ///< m, pre-grasp offset back along the approach axis
  double approach_speed = 0.1;     ///< m/s
  double close_speed = 0.05;       ///< m/s per finger
  double finger_force = 20;        ///< N per finger (force limit of the closing motor)
  double max_close_time = 1.5;     ///< s
  double lift_height = 0.15;       ///< m, straight up in the base frame
  double lift_speed = 0.1;         ///< m/s
  double hold_time = 1.0;          ///< s
  double min_lift = 0.10;          ///< m the target must rise to count as lifted
  /// false: the arm's lift was refused, so the gripper closes and stays; nothing
  /// is lifted and the poses are those after closing.
  bool lift = true;
  /// Execution noise on the grasp pose (0 = exact), drawn from `seed`.
  double position_noise = 0;
  double orientation_noise = 0;
  unsigned seed = 0;
};

struct GraspOutcome {
  bool success = false;
  std::string lifted_body;  ///< body held and lifted at the end ("" when none)
  std::string held_body;    ///< body both fingers touch at the end, lifted or not ("" when none)
  /// Name of the held body's part (its PhysicsBody::parts entry) the fingers touch
  /// most, preferring parts both fingers touch: what the gripper really holds.
  std::string held_part;
  std::string reason;
  double target_lift = 0;         ///< m the target rose
  double lifted_height = 0;       ///< m the lifted body rose (0 when none)
  bool lift_ran = false;          ///< the lift phase was simulated (GraspSimOptions::lift)
  double final_opening = 0;       ///< m between the inner finger faces at the end
  bool target_touched = false;    ///< a finger touched the target while closing
  int steps = 0;
  std::vector<std::pair<std::string, Pose>> final_poses;  ///< every dynamic body
};

GraspOutcome simulate_grasp(const std::vector<PhysicsBody>& bodies, const std::string& target, const Grasp& grasp,
                            const GripperSpec& gripper, const GraspSimOptions& options = {});

}  // namespace bcse::robot
