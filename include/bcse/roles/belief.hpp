// Belief model: the target-location density b_t over the admissible workspace
// Omega, and the observation model (Eq. 3 and 6 of the paper) that both the
// belief update and the view scorer's look-ahead use, so the two never drift.
#pragma once

#include "bcse/roles/mapping.hpp"

#include <cstdint>
#include <vector>

namespace bcse {

/// The factors of the negative-observation likelihood (Eq. 6) and of the
/// transmittance (Eq. 3). Carried by the belief, so the scorer's look-ahead
/// uses exactly the values the update uses.
struct ObservationModel {
  /// L_dep where the depth ray passed through x (x observed as free space).
  double free_likelihood = 0.1;
  /// Probability that Point misses a visible target.
  double point_miss = 0.1;
  /// |depth(x) - observed depth| within this counts as x lying on the observed surface (m).
  double depth_tolerance = 0.015;
  /// Transmittance floor kappa and attenuation sigma_t (1/m) of Eq. 3.
  double kappa = 0.33;
  double sigma_t = 2.0;
};

/// What one view tells about a hypothesis x.
enum class Evidence : std::uint8_t {
  None,      ///< outside the view, or no valid depth at its pixel: neutral
  Occluded,  ///< behind the observed surface: neutral
  Surface,   ///< on the observed surface: visible, depth consistent with a target there
  Free,      ///< in front of the observed surface: visible, the ray passed through x
};

/// Depth-consistency likelihood L_dep(x) in (0, 1]: < 1 only where the ray passed through x.
inline double depth_likelihood(Evidence e, const ObservationModel& m) {
  return e == Evidence::Free ? m.free_likelihood : 1.0;
}
/// Target-miss likelihood L_miss(x) = 1 - v (1 - point_miss) in (0, 1], v the
/// (predicted) visibility of x in [0, 1]: P(Point says NOT_VISIBLE | target at x).
inline double miss_likelihood(double visibility, const ObservationModel& m) {
  return 1.0 - visibility * (1.0 - m.point_miss);
}
inline bool visible(Evidence e) { return e == Evidence::Surface || e == Evidence::Free; }
/// The negative-observation likelihood L^-(x) = L_dep(x) L_miss(x) of a view
/// after which Point returned NOT_VISIBLE.
inline double negative_likelihood(Evidence e, const ObservationModel& m) {
  return depth_likelihood(e, m) * miss_likelihood(visible(e) ? 1.0 : 0.0, m);
}
/// Eq. 3: T = kappa + (1 - kappa) exp(-sigma_t d_u), d_u the length through unobserved space.
inline double transmittance(double unknown_length, double sigma_t, double kappa) {
  return kappa + (1.0 - kappa) * std::exp(-sigma_t * unknown_length);
}

/// b_t as weights on the cells of Omega (cell centres of equal volume); weights sum to one.
/// Omega is fixed when b_0 is made; later observations reweight it, never remove cells.
struct Belief {
  VoxelLattice lattice;                ///< the map's lattice at b_0
  std::vector<std::int64_t> cells;     ///< Omega: lattice indices of the hypotheses, ascending
  std::vector<double> weights;         ///< b_t per hypothesis (probability mass, sums to one)
  std::vector<std::uint8_t> cleared;   ///< 1 once depth showed the ray passing through the hypothesis
  std::vector<std::int32_t> slot;      ///< lattice index -> hypothesis index, -1 outside Omega
  ObservationModel model;
  int updates = 0;                     ///< observations folded in since b_0

  std::size_t size() const { return cells.size(); }
  Vec3 point(std::size_t i) const { return lattice.center(cells[i]); }
  double cell_volume() const { return lattice.voxel * lattice.voxel * lattice.voxel; }
  /// Belief mass inside a box (evaluation and pictures).
  BCSE_API double mass_in(const OrientedBox3& box) const;
};

/// Omega: the unknown cells inside the workspace (the grid's lattice) whose centre
/// lies above the support surface. Observed free space and observed surfaces are
/// excluded; what remains is unresolved by occlusion or missing depth.
BCSE_API std::vector<std::int64_t> admissible_cells(const VoxelGrid& grid, double support_height);
/// A belief over `cells` with the given weights (normalised here; throws on an
/// empty Omega or a non-positive total).
BCSE_API Belief make_belief(const VoxelLattice& lattice, std::vector<std::int64_t> cells,
                            std::vector<double> weights, const ObservationModel& model);

/// What a real observation (depth image at a pose) says about x (base frame).
BCSE_API Evidence classify(const Vec3& x_base, const RgbdFrame& frame, double depth_tolerance);
/// Eq. 6 in place: b <- b L_dep L_miss (L_miss only when `missed`), renormalised.
/// Marks hypotheses whose ray depth passed through as cleared.
BCSE_API void apply_observation(Belief& b, const RgbdFrame& frame, bool missed);

/// Look-ahead of Eq. 5 for one view, on the current map's cells:
/// S = integral over Omega of w(x) [1 - L^-(x)] T(x) dx, with w = b_t (or, without
/// belief weights, a uniform density over the hypotheses not yet cleared). Rays
/// are cast on a pixel grid and shared by all hypotheses behind them: each step
/// through a hypothesis cell adds its density times the frustum volume the step
/// covers, so the integral does not depend on how densely the rays sample.
struct LookAhead {
  int rays_x = 32;             ///< rays across the image width (rows keep the aspect)
  bool belief_weights = true;  ///< false: uniform over uncleared hypotheses
  double sigma_t = 2.0;        ///< 0 switches the transmittance off (T = 1)
};
BCSE_API double lookahead_score(const Belief& b, const VoxelGrid& grid, const CameraIntrinsics& k,
                                const Pose& T_base_camera, const LookAhead& options);
/// The same for many views: the hypothesis weights laid out on the lattice once
/// (density per cell, 0 outside Omega), then one call per view.
struct LookAheadField {
  VoxelLattice lattice;
  std::vector<float> density;  ///< w(x) [1 - L^-_free] / cell volume per lattice cell
  float surface_factor = 1;    ///< [1 - L^-_surface] / [1 - L^-_free], for cells now observed occupied
  double kappa = 0.33;
};
BCSE_API LookAheadField lookahead_field(const Belief& b, const LookAhead& options);
BCSE_API double lookahead_score(const LookAheadField& field, const VoxelGrid& grid, const CameraIntrinsics& k,
                                const Pose& T_base_camera, const LookAhead& options);

class BCSE_API BeliefModel : public Stage {
 public:
  static constexpr const char* role = "belief";
  static std::vector<OpSpec> role_ops();

  /// b_0 from the map and the event track (empty track: uniform over Omega).
  virtual Belief init(const Map& map, const Track3D& track, Context& ctx) = 0;
  /// b_{t+1} from a new frame; `missed` when Point returned NOT_VISIBLE there.
  virtual void update(Belief& belief, const Map& map, const RgbdFrame& frame, bool missed, Context& ctx) = 0;

  void run(std::string_view op, Io& io, Context& ctx) final;
};

}  // namespace bcse
