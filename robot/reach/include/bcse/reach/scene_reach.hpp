// Can the arm solve a scene? Evaluation of scene files (it reads the true
// geometry, never the method's business): the observation pose the driver
// would hold, a feasible grasp for every query target from a fixed candidate
// set, enough reachable views of every hidden target, and for heavily occluded
// scenes the share of reachable views that show the target at all.
#pragma once

#include <bcse/types.hpp>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace bcse::reach {

struct ReachOptions {
  std::string urdf;                 ///< empty: the project's arm
  /// A view "sees" the target with at least this many target pixels (640x480): a
  /// target a pointer can act on, well above the 20-pixel sliver.
  std::size_t min_view_pixels = 150;
  /// A view "shows" the target with at least this many pixels (the sliver), for the
  /// heavy-occlusion share.
  std::size_t show_pixels = 20;
  /// Pixels a visible target needs from the observation pose.
  std::size_t min_visible_pixels = 60;
  int views_needed = 3;             ///< reachable views that must see a hidden target
  bool stop_early = true;           ///< stop counting grasps/views once the requirement is met
  /// Reachable hemisphere views sampled around a hidden target (0: skip). Scenes of the
  /// heavy_occlusion set get this share checked against `max_hemisphere_share`.
  int hemisphere_views = 0;
  double max_hemisphere_share = 0.2;
  bool heavy = false;               ///< also require: not shown by a top view, share <= max
  /// A feasible grasp is "observable" when the views the arm can take (the observation
  /// pose, the reachable views of the target, the hemisphere views) show at least this
  /// share of each finger's swept space (pre-grasp to grasp) as free and some target
  /// surface between each finger and the grasp axis: what a method that keeps its
  /// fingers out of unknown space needs to plan it. The views' depth comes through the
  /// sensor model's holes (noise off), as the wrist camera gives it.
  double observable_free_share = 0.9;
  std::size_t observable_contact_points = 5;
  /// Each reachable view of a hidden target is also observed turned 1..n quarter turns
  /// about its optical axis, where the arm reaches that: the roll is free, and a stereo
  /// camera's occlusion band turns with its baseline. 0: as sampled only.
  int observe_rolls = 0;
};

struct QueryReach {
  std::string id, target;
  bool expect_visible = true;
  std::size_t initial_pixels = 0;  ///< target pixels from the observation pose the arm holds
  int grasps_tried = 0, grasps_feasible = 0;
  std::string grasp_found;         ///< the first feasible candidate ("top yaw 45", "side yaw 90")
  std::string grasp_failure;       ///< why the first candidate failed (when none is feasible)
  /// Feasible grasps whose fingers' space and contacts the arm's views observe (see
  /// ReachOptions::observable_free_share); one line per feasible grasp in `observability`.
  int grasps_observable = 0;
  std::vector<std::string> observability;
  std::vector<std::string> grasp_log;  ///< every candidate tried: "name: ok" or "name: reason"
  int views_tried = 0, views_seen = 0;  ///< reachable views with >= min_view_pixels
  std::size_t top_view_pixels = 0;
  int hemisphere_reachable = 0, hemisphere_showing = 0;
  std::vector<std::string> problems;  ///< empty: solvable
  bool ok() const { return problems.empty(); }
};

struct SceneReach {
  std::string file;
  bool observation_ok = false;
  std::string observation_reason;  ///< why the arm cannot hold the scene's camera pose
  JointVector q_observation;
  Pose T_observation = Pose::Identity();  ///< the camera pose the arm holds (FK)
  std::vector<QueryReach> queries;
  bool ok() const;
};

/// Loads, settles and plays the scene, then checks every query. Throws
/// world::SceneError for a bad file.
SceneReach check_scene_reach(const std::filesystem::path& file, const ReachOptions& options = {});

/// Per-query lines with a verdict, for `bcse scene check --reach`; the grasp log of a query
/// when none of its candidates is feasible, or always with `every_grasp` (`--grasps`).
std::string format_reach(const SceneReach& r, bool every_grasp = false);

/// Reachable-view candidates around a point: radii x elevations x azimuths, looking at it.
std::vector<Pose> views_around(const Vec3& centre, const std::vector<double>& radii,
                               const std::vector<double>& elevations_deg, int azimuths);

}  // namespace bcse::reach
