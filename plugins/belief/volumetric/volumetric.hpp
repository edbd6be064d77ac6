// belief.event_prior (Eq. 1-2: a Gaussian at the event track's last point,
// shaped by its terminal path, over Omega, mixed with epsilon-uniform) and
// belief.uniform (no history). Both update by Eq. 6 through the SDK's shared
// observation model.
#pragma once

#include <bcse/plugin.hpp>
#include <bcse/roles/belief.hpp>

namespace bcse::belief {

/// C_tail of Eq. 1: (1/h) integral over the last h = L/rho of the piecewise-linear
/// path of (gamma(s) - q_m)(gamma(s) - q_m)^T ds; zero for one point or a zero-length path.
Mat3 tail_covariance(const std::vector<Vec3>& path, double rho);
/// Sigma_e = delta_0^2 I + C_tail.
Mat3 event_covariance(const std::vector<Vec3>& path, double rho, double delta0);
/// Eq. 2 on Omega's cells: (1 - eps) N_Omega(x; mu, Sigma) + eps / |Omega|, as masses.
std::vector<double> event_prior_weights(const VoxelLattice& lattice, const std::vector<std::int64_t>& cells,
                                        const Vec3& mu, const Mat3& sigma, double epsilon);
/// An object is not left in mid-air: when the last track point lies more than
/// `rest` above the support, the mean drops to `rest` above it and half the drop
/// is added to the vertical spread (it may have come to rest on something higher).
/// Returns the changed mean; `sigma` grows in place.
Vec3 rest_on_support(const Vec3& q_m, Mat3& sigma, double support_height, double rest);
/// sigma_t from the occupied fraction f of the voxels the first frame resolved,
/// read as Beer-Lambert attenuation over one voxel: -ln(1 - f) / voxel.
std::optional<double> sigma_from_occupied_fraction(std::optional<double> f, double voxel);

class VolumetricBelief : public BeliefModel {
 public:
  explicit VolumetricBelief(bool event_prior) : event_prior_(event_prior) {}
  static StageSpec event_prior_spec();
  static StageSpec uniform_spec();

  void configure(const Params& params, Context& ctx) override;
  Belief init(const Map& map, const Track3D& track, Context& ctx) override;
  void update(Belief& belief, const Map& map, const RgbdFrame& frame, bool missed, Context& ctx) override;

 private:
  bool event_prior_;
  double rho_ = 2, delta0_ = 0.05, epsilon_ = 0.1, support_ = 0;
  bool sigma_from_map_ = true, rest_on_support_ = true;
  ObservationModel model_;
};

struct EventPriorBelief : VolumetricBelief {
  EventPriorBelief() : VolumetricBelief(true) {}
  static StageSpec spec() { return event_prior_spec(); }
};
struct UniformBelief : VolumetricBelief {
  UniformBelief() : VolumetricBelief(false) {}
  static StageSpec spec() { return uniform_spec(); }
};

}  // namespace bcse::belief
