// A tabletop in front of the arm, shared by the tests and the benchmarks.
#pragma once

#include <bcse/robot/collision_object.hpp>
#include <bcse/robot/robot_model.hpp>

#include <random>

namespace bcse::robot::fixtures {

/// Table top 0.6 x 1.0 m centred 0.55 m in front of the base (+x), its
/// surface at z = 0 (the robot stands on it), plus a box and a wall on it.
CollisionScene table_scene();
double table_surface_z();

/// Random configuration within limits, joints restricted to +-pi.
JointVector random_configuration(const RobotModel& model, std::mt19937& rng);

/// Camera poses that look at the table from reachable, collision-free
/// configurations (sampled by FK), with the configurations that produced them.
struct SampledView {
  JointVector q;
  Pose T_base_camera;
};
std::vector<SampledView> sample_table_views(const RobotModel& model, int count, unsigned seed);

}  // namespace bcse::robot::fixtures
