// The world's bodies as the robot library sees them: collision objects for the
// motion checks and rigid bodies for the grasp simulation.
#pragma once

#include <bcse/robot/collision_object.hpp>
#include <bcse/robot/grasp_simulator.hpp>
#include <bcse/world/scene.hpp>

#include <string>
#include <vector>

namespace bcse::robot_sim {

/// A primitive as robot shapes in its body's frame: world::solids (the one
/// decomposition the world's physics uses too; a tube becomes a floor and a
/// ring of wall staves, so a finger can enter a cup), mapped one to one.
/// `movable` bodies get convex hulls for meshes.
std::vector<robot::CollisionObject> to_shapes(const world::Primitive& p, const std::string& name, bool movable);

/// Every body at `poses` (one per scene body), named after the body.
/// `skip[i]` leaves body i out (e.g. one held in the gripper).
robot::CollisionScene collision_scene(const world::Scene& scene, const std::vector<Pose>& poses,
                                      const std::vector<bool>& skip = {});

/// Rigid bodies for the grasp simulation: tables and occluders static, objects
/// dynamic with their mass and friction.
std::vector<robot::PhysicsBody> physics_bodies(const world::Scene& scene, const std::vector<Pose>& poses,
                                               const std::vector<bool>& skip = {});

/// The part of `body` nearest to `p_body` (a point in the body frame): "" when
/// the body has a single part.
std::string nearest_part(const world::Body& body, const Vec3& p_body);

}  // namespace bcse::robot_sim
