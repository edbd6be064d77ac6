#include "volumetric.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace bcse::belief {

Mat3 tail_covariance(const std::vector<Vec3>& P, double rho) {
  Mat3 C = Mat3::Zero();
  if (P.size() < 2 || !(rho >= 1)) return C;
  double L = 0;
  for (std::size_t i = 1; i < P.size(); ++i) L += (P[i] - P[i - 1]).norm();
  const double h = L / rho;
  if (!(h > 0)) return C;
  const Vec3 q = P.back();
  double left = h;  // arc length still to cover, walking back from q_m
  for (std::size_t i = P.size() - 1; i > 0 && left > 0; --i) {
    const double len = (P[i] - P[i - 1]).norm();
    if (len <= 0) continue;
    const double l = std::min(len, left);
    // Delta(s) is linear on the piece from a (at P[i]) to b (l along the segment towards P[i-1]).
    const Vec3 a = P[i] - q, b = P[i] + (P[i - 1] - P[i]) * (l / len) - q;
    C += l * ((a * a.transpose() + b * b.transpose()) / 3.0 + (a * b.transpose() + b * a.transpose()) / 6.0);
    left -= l;
  }
  return C / h;
}

Mat3 event_covariance(const std::vector<Vec3>& P, double rho, double delta0) {
  return delta0 * delta0 * Mat3::Identity() + tail_covariance(P, rho);
}

std::vector<double> event_prior_weights(const VoxelLattice& lat, const std::vector<std::int64_t>& cells,
                                        const Vec3& mu, const Mat3& sigma, double eps) {
  const Mat3 inv = sigma.inverse();
  std::vector<double> m(cells.size());
  double dmin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Vec3 r = lat.center(cells[i]) - mu;
    m[i] = r.dot(inv * r);
    dmin = std::min(dmin, m[i]);
  }
  // Normalised in log space: a mean far from Omega does not underflow to all zeros.
  double total = 0;
  for (double& v : m) total += (v = std::exp(-0.5 * (v - dmin)));
  const double uni = eps / double(cells.size());
  for (double& v : m) v = (1 - eps) * v / total + uni;
  return m;
}

Vec3 rest_on_support(const Vec3& q, Mat3& sigma, double support, double rest) {
  const double drop = q.z() - (support + rest);
  if (!(drop > 0)) return q;
  sigma(2, 2) += 0.25 * drop * drop;
  return {q.x(), q.y(), support + rest};
}

std::optional<double> sigma_from_occupied_fraction(std::optional<double> f, double voxel) {
  if (!f || !(*f >= 0) || !(*f < 1) || !(voxel > 0)) return std::nullopt;
  return -std::log1p(-*f) / voxel;
}

namespace {
std::vector<ParamSpec> common_params() {
  return {param_double("kappa", 0.33, 1e-6, 1.0, "transmittance floor kappa of Eq. 3"),
          param_string("sigma_t_source", "map", {"map", "fixed"},
                       "map: sigma_t = -ln(1 - f_occ) / voxel from the occupied fraction of the voxels the "
                       "first frame resolved (falls back to sigma_t); fixed: always sigma_t"),
          param_double("sigma_t", 2.0, 0.0, 1000.0, "attenuation of Eq. 3 (1/m) when fixed or not measurable"),
          param_double("point_miss", 0.1, 1e-6, 1.0 - 1e-6, "probability that Point misses a visible target"),
          param_double("free_likelihood", 0.1, 1e-6, 1.0,
                       "depth-consistency likelihood where a depth ray passed through the hypothesis"),
          param_double("depth_tolerance", 0.015, 0.0, 0.2, "depth within this of the observed surface counts as on it (m)"),
          param_double("support_height", 0.0, -10.0, 10.0,
                       "height of the support surface (table top, base frame z, m): Omega lies above it")};
}
}  // namespace

StageSpec VolumetricBelief::event_prior_spec() {
  auto p = common_params();
  p.insert(p.begin(), {param_double("rho", 2.0, 1.0, 1000.0, "the tail is the last L/rho of the event path"),
                       param_double("delta0", 0.05, 1e-4, 10.0, "minimum spread delta_0 of Sigma_e (m)"),
                       param_double("epsilon", 0.1, 1e-9, 1.0 - 1e-9, "weight of the uniform mixture in b_0"),
                       param_bool("rest_on_support", true,
                                  "a track that ends in mid-air (the target carried out of view) puts the mean "
                                  "delta_0 above the support, with half the drop added to the vertical spread")});
  return {.type = "belief.event_prior",
          .description = "event-conditioned b_0 over Omega (Eq. 1-2; uniform without a track), Eq. 6 updates",
          .params = p};
}

StageSpec VolumetricBelief::uniform_spec() {
  return {.type = "belief.uniform",
          .description = "uniform b_0 over Omega (no event history), Eq. 6 updates",
          .params = common_params()};
}

void VolumetricBelief::configure(const Params& p, Context&) {
  if (event_prior_) {
    rho_ = p.get_double("rho");
    delta0_ = p.get_double("delta0");
    epsilon_ = p.get_double("epsilon");
    rest_on_support_ = p.get_bool("rest_on_support");
  }
  model_.kappa = p.get_double("kappa");
  model_.sigma_t = p.get_double("sigma_t");
  model_.point_miss = p.get_double("point_miss");
  model_.free_likelihood = p.get_double("free_likelihood");
  model_.depth_tolerance = p.get_double("depth_tolerance");
  sigma_from_map_ = p.get_string("sigma_t_source") == "map";
  support_ = p.get_double("support_height");
}

Belief VolumetricBelief::init(const Map& map, const Track3D& track, Context& ctx) {
  const VoxelGrid grid = map.grid();
  std::vector<std::int64_t> cells = admissible_cells(grid, support_);
  ObservationModel model = model_;
  if (sigma_from_map_) {
    if (auto s = sigma_from_occupied_fraction(map.initial_occupied_fraction(), grid.lattice.voxel))
      model.sigma_t = *s;
    else
      ctx.log(LogLevel::Info, "sigma_t: no occupied fraction from the map, using " + std::to_string(model.sigma_t) + " /m");
  }
  std::vector<double> w;
  std::ostringstream msg;
  if (event_prior_ && !track.empty()) {
    Mat3 S = event_covariance(track.points, rho_, delta0_);
    Vec3 mu = track.points.back();
    if (rest_on_support_) mu = rest_on_support(mu, S, support_, delta0_);
    w = event_prior_weights(grid.lattice, cells, mu, S, epsilon_);
    msg << "b_0: event prior at (" << mu.transpose() << ") (track ends at (" << track.points.back().transpose()
        << ")), sqrt diag Sigma_e ("
        << S.diagonal().cwiseSqrt().transpose() << ") m, ";
  } else {
    w.assign(cells.size(), 1.0);
    msg << "b_0: uniform, ";
  }
  Belief b = make_belief(grid.lattice, std::move(cells), std::move(w), model);
  msg << b.size() << " cells in Omega, sigma_t " << model.sigma_t << " /m";
  ctx.log(LogLevel::Info, msg.str());
  return b;
}

void VolumetricBelief::update(Belief& b, const Map&, const RgbdFrame& frame, bool missed, Context&) {
  apply_observation(b, frame, missed);
}

static void register_stages(Registrar& r) {
  r.add<EventPriorBelief>(EventPriorBelief::spec());
  r.add<UniformBelief>(UniformBelief::spec());
}

}  // namespace bcse::belief

BCSE_PLUGIN("bcse_belief_volumetric", "0.1.0", bcse::belief::register_stages)
