// The antipodal sampler: the target's surface from virtual views of the local
// geometry, antipodal contact pairs in a friction cone, parallel-jaw poses
// around each pair, collision and association checks, scores and non-maximum
// suppression. PCL stays inside sampler.cpp.
#pragma once

#include "fine_map.hpp"

#include <bcse/collision_policy.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace bcse::grasp {

struct SearchMapClearance;

/// The parallel-jaw gripper in its grasp frame (z approach, y closing), from the URDF.
struct GripperGeometry {
  Vec3 palm_size = Vec3::Zero();
  Pose T_grasp_palm = Pose::Identity();
  Vec3 finger_size = Vec3::Zero();  ///< x across, y thickness, z along the approach
  double finger_centre_z = 0;
  double max_opening = 0;
};

struct SamplerOptions {
  int virtual_views = 6;          ///< K rendered views around p*
  int view_pixels = 64;           ///< side of each square virtual depth image
  double view_distance = 0.35;    ///< m from p*
  double crop_radius = 0.12;      ///< m around p*: the local cloud
  double target_radius = 0.03;    ///< r: target surface within r of p*
  double friction_cone_deg = 20;  ///< half-angle of the friction cone
  double normal_radius = 0.01;    ///< m, PCL normal estimation neighbourhood
  double cluster_tolerance = 0.006;
  int min_cluster = 20;           ///< smaller components are speckle, neither target nor neighbour
  int seeds = 120;                ///< contact seeds per virtual view
  int axes = 3;                   ///< closing axes per seed inside the cone
  int approaches = 8;             ///< orientations about the closing axis (as GPD)
  double finger_clearance = 0.01; ///< m free each side beyond the contacts when open
  int min_support = 6;            ///< points under each finger (as GPD)
  double nms_distance = 0.01;     ///< m
  double nms_angle_deg = 20;
  double max_approach_up = 0.2;   ///< reject approaches whose z rises more than this (from below)
  double opening_step = 0.005;    ///< m: a blocked pose is tried this much wider, up to the stroke
  double retreat_step = 0.004;    ///< m: then backed off along its approach by this
  double max_retreat = 0.02;      ///< m: at most this far, while its fingers still hold the target
};

struct Candidate {
  Grasp grasp;
  double support = 0;    ///< points under the weaker finger
  double clearance = 0;  ///< [0, 1]
  double approach = 0;   ///< [0, 1], 1 from straight above
  double proximity = 0;  ///< [0, 1], 1 where the fingers meet the surface at p*
  double contact_reach = 0;  ///< m: the farther finger's contact centroid from p*
  int view = 0;          ///< virtual view that seeded it
};

/// The local geometry the sampler queries: the fine map where it has seen, the
/// search map elsewhere, under the shared collision policy.
struct LocalGeometry {
  const Map& map;
  const FineMap* fine = nullptr;
  CollisionPolicy policy;
  /// Unknown search-map cells that may hold a resting object (bcse::resting_unknown
  /// on rest_lattice); empty: every unknown cell counts. Only these block.
  VoxelLattice rest_lattice{};
  std::vector<char> resting{};
  /// The search map as the driver plans the approach against it (null: not checked).
  const SearchMapClearance* search = nullptr;
  std::optional<double> sdf(const Vec3& p) const;
  bool blocks(const Vec3& p) const;
  Cell state(const Vec3& p) const;
};

struct SampleResult {
  std::vector<Vec3> cloud;          ///< pooled local surface (for the picture)
  std::vector<Vec3> target;         ///< target surface points
  std::vector<Vec3> object;         ///< the rest of the target's connected component
  std::vector<Vec3> neighbours;     ///< points of other components above the support plane
  std::vector<Candidate> ranked;    ///< after NMS, best first
  int pooled_candidates = 0;        ///< before NMS (collision- and association-checked)
  int pairs = 0;                    ///< antipodal contact pairs found
  int seeds = 0;                    ///< seeds tried
  int one_sided = 0;                ///< seeds with an axis whose far side was never observed
  int rejected_neighbour = 0;        ///< poses with a neighbour between the fingers
  int rejected_support = 0;         ///< poses with too little target under a finger
  int rejected_collision = 0;       ///< poses whose fingers or palm enter the map at every opening
  int adjusted = 0;                 ///< poses opened wider or backed off to clear the maps
  int rejected_faces = 0;           ///< extent grasps whose fingers would meet faces outside the friction cone
  std::map<std::string, int> blocked_by;  ///< what blocked them first ("unknown (map) finger", ...)
  double support_height = 0;        ///< the support plane's height under p* (z, base frame)
  bool surface_only = false;        ///< stopped after the target surface: no grasps were sampled
};

/// `surface_only`, when given, is asked once the target surface is known (views,
/// support plane, association); true stops there, before any grasp is sampled
/// (the caller will ask for a refinement view instead).
SampleResult sample_grasps(const LocalGeometry& geo, const Vec3& p_star, const OrientedBox3* box,
                           const GripperGeometry& gripper, const SamplerOptions& o, std::uint64_t seed,
                           const std::function<bool(const SampleResult&)>& surface_only = {});

/// A sample point of gripper_clear's boxes (0, 1: left, right finger; 2: palm;
/// -1: none) that blocked a pose: the first to ask for a similar pose.
struct BlockingProbe {
  int box = -1, i = 0, j = 0, k = 0;
};

/// gripper_clear's yes or no without the reason or the clearance, asking the
/// points in an order that finds a blocked pose sooner; `probe` is asked first
/// and becomes the blocking point found.
bool gripper_clear_fast(const LocalGeometry& geo, const GripperGeometry& gripper, const Grasp& g, BlockingProbe& probe);

/// Whether the gripper at `g` (open to g.width) is clear of the local geometry;
/// `why` names the first blocking sample point, `clearance` is finger_clearance() when clear.
bool gripper_clear(const LocalGeometry& geo, const GripperGeometry& gripper, const Grasp& g, double* clearance,
                   std::string* why = nullptr);
/// [0, 1]: the fingers' smallest signed distance to the local geometry over their
/// sample points, capped at 1 cm (their score term).
double finger_clearance(const LocalGeometry& geo, const GripperGeometry& gripper, const Grasp& g);

}  // namespace bcse::grasp
