// Joint-space motion planning around obstacles: bidirectional RRT (RRT-Connect)
// on the collision checker, then shortcutting. Deterministic for a given seed.
#pragma once

#include <bcse/robot/collision_checker.hpp>

#include <optional>
#include <string>
#include <vector>

namespace bcse::robot {

struct PlannerOptions {
  int max_iterations = 1500;   ///< RRT-Connect iterations (each samples once)
  double step = 0.25;          ///< rad, longest joint move of one tree edge
  double resolution = 0.02;    ///< rad between checked samples on an edge
  int shortcut_attempts = 60;  ///< random shortcuts tried on the found path
  unsigned seed = 1;
};

struct PlanResult {
  bool ok = false;
  std::vector<JointVector> waypoints;  ///< from start to goal, every edge collision-free
  std::string reason;
  int iterations = 0;
};

/// A collision-free joint path from `from` to `to` (both must be valid). The
/// straight segment is tried first.
PlanResult plan_joint_path(CollisionChecker& checker, const JointVector& from, const JointVector& to,
                           const PlannerOptions& options = {});

}  // namespace bcse::robot
