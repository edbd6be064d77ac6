// View generators on spheres around a point of interest, keeping only feasible
// views: the camera's cell does not block under the shared collision policy
// (unknown counts as occupied inside the workspace), it lies within the arm's
// reach, and the driver finds an IK solution free of self- and scene collision.
//   view_generator.belief_guided: around the belief's high-mass regions (the method).
//   view_generator.target_sphere: Breyer et al.'s 16 views around a given box.
#pragma once

#include <bcse/collision_policy.hpp>
#include <bcse/plugin.hpp>
#include <bcse/roles/views.hpp>

namespace bcse::views {

/// Camera at `eye` looking at `target` (optical z forward, x right, y down, image up towards +z).
Pose look_at(const Vec3& eye, const Vec3& target);
/// Eye on a sphere: elevation above the horizontal plane, azimuth about +z (radians).
Vec3 on_sphere(const Vec3& centre, double radius, double elevation, double azimuth);

/// Mass centroids of the heaviest blocks of the belief (blocks of `block` metres),
/// heaviest first (masses within 2% of the heaviest's: the heavier 3x3x3
/// neighbourhood first, then the nearer to the belief's centroid), at most
/// `count`, at least `block` apart.
std::vector<Vec3> belief_regions(const Belief& b, double block, int count);

struct Feasibility {
  double max_reach = 0.85;  ///< camera distance from the base origin (m)
  double min_height = 0.05; ///< camera height above the base frame's z = 0 (the table) (m)
  int max_checks = 32;      ///< driver reachability checks per call (each may take a while)
  int max_views = 16;
  double rest_overhang = 0.03;  ///< resting_unknown's overhang for the camera check; negative: all unknown blocks
};

/// Keeps candidates in order until `max_views` are feasible or `max_checks` driver checks ran.
ViewList keep_feasible(const std::vector<Pose>& candidates, const Map& map, const Feasibility& f, Context& ctx,
                       const std::string& who);

class BeliefGuided : public ViewGenerator {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  ViewList generate(const ViewRequest& request, Context& ctx) override;
  /// The candidate poses before feasibility checks, in the order they are tried;
  /// with a map, per region those looking away from the base (reachable) with a
  /// clear line of sight to the region first.
  std::vector<Pose> candidates(const Belief& b, const Map* map = nullptr) const;

 private:
  Feasibility f_;
  double block_ = 0.06;
  int regions_ = 3;
  // High and far enough that the camera and gripper mostly sit above the
  // workspace, where unknown space does not block them (the observation pose is
  // 0.5 m from its look-at point, 53 deg up); lower views mostly put the gripper
  // into unknown space and fail the driver's check.
  std::vector<double> radii_{0.4, 0.5}, elevations_{35, 50, 65, 80};
  int azimuths_ = 12;
};

class TargetSphere : public ViewGenerator {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  ViewList generate(const ViewRequest& request, Context& ctx) override;
  /// Breyer et al.: theta in {15, 30} deg from the vertical, 8 azimuths, r = 0.5 h + 0.3 m.
  static std::vector<Pose> candidates(const OrientedBox3& box);

 private:
  Feasibility f_;
};

}  // namespace bcse::views
