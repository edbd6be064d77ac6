// A small Bullet rigid-body world of a scene: static table and occluders, dynamic objects.
#pragma once

#include <bcse/types.hpp>
#include <bcse/world/scene.hpp>

#include <memory>
#include <optional>
#include <vector>

namespace bcse::world {

struct RayHit {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  int body = -1;  ///< scene body index, -1 for bodies not from the scene
};

class PhysicsWorld {
 public:
  explicit PhysicsWorld(const Scene& scene);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// Advances the simulation by `dt` seconds in fixed steps of 1/240 s. A body at rest (under
  /// 4 mm/s and 0.05 rad/s for 50 ms) goes to sleep with its neighbours: its pose stays exactly
  /// unchanged until an awake body touches it or what it rests on is held or moved.
  void step(double dt);
  /// Steps until every active object is at rest or `max_time` passes; returns the simulated time.
  double settle(double max_time = 3.0);
  bool at_rest() const;
  bool asleep(int body) const;  ///< Bullet's ISLAND_SLEEPING

  Pose pose(int body) const;
  /// Teleports a body and clears its velocity.
  void set_pose(int body, const Pose& T_base_body);
  /// Takes a body out of the simulation (held by a hand) or puts it back, dynamic, at rest.
  void hold(int body);
  void release(int body, const Pose& T_base_body);
  bool held(int body) const;

  /// First hit along the segment, ignoring held bodies.
  std::optional<RayHit> ray_test(const Vec3& from, const Vec3& to) const;

  /// Every surface crossed by the segment, both faces of each solid: `point.z` and `normal` per hit,
  /// sorted from `from` to `to`. Held bodies are ignored.
  std::vector<RayHit> ray_test_all(const Vec3& from, const Vec3& to) const;

  /// The btMultiBodyDynamicsWorld* behind this world, for a robot that adds its own bodies.
  /// Collision objects of scene bodies carry their body index as user index.
  void* bullet_world();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bcse::world
