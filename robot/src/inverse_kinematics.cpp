// IK with KDL's Levenberg-Marquardt solver from several deterministic seeds;
// every answer is brought into the joint limits and verified by FK.
#include "robot_model_impl.hpp"

#include <kdl/chainiksolverpos_lma.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bcse::robot {

namespace {

constexpr double kPi = std::numbers::pi;

// Radical inverse: a low-discrepancy, platform-independent seed sequence.
double halton(int index, int base) {
  double f = 1, r = 0;
  for (int i = index; i > 0; i /= base) {
    f /= base;
    r += f * (i % base);
  }
  return r;
}

constexpr int kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37};

// The 2*pi-equivalent of v inside [lo, hi] nearest to ref (v itself when none fits).
double nearest_equivalent(double v, double ref, double lo, double hi) {
  double best = v;
  double best_d = std::numeric_limits<double>::infinity();
  const double k0 = std::round((ref - v) / (2 * kPi));
  for (double k = k0 - 2; k <= k0 + 2; k += 1) {
    const double c = v + 2 * kPi * k;
    if (c < lo || c > hi) continue;
    if (std::abs(c - ref) < best_d) {
      best_d = std::abs(c - ref);
      best = c;
    }
  }
  return best;
}

double joint_distance(const JointVector& a, const JointVector& b) {
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i) d += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(d);
}

}  // namespace

IkResult RobotModel::ik(const std::string& link, const Pose& T_base_link, const JointVector& seed,
                        const IkOptions& options) const {
  IkResult result;
  if (link.empty()) {
    result.reason = "the model has no such frame (empty link name)";
    return result;
  }
  const LinkChain& c = impl_->chain_of(link);
  if (!c.is_arm_chain) {
    result.reason = "link '" + link + "' is not moved by exactly the arm joints";
    return result;
  }
  if (!T_base_link.matrix().allFinite()) {
    result.reason = "the target pose is not finite (NaN or infinite values)";
    return result;
  }
  const size_t n = dof();
  if (seed.size() != n) {
    result.reason = "seed has " + std::to_string(seed.size()) + " values, expected " + std::to_string(n);
    return result;
  }
  // Weights: metres vs radians; orientation down-weighted so that both converge.
  Eigen::Matrix<double, 6, 1> L;
  L << 1, 1, 1, 0.1, 0.1, 0.1;
  KDL::ChainIkSolverPos_LMA solver(c.chain, L, 1e-7, options.max_iterations, 1e-15);
  // Near the rim of the workspace LMA creeps: a second, longer run from an
  // almost-converged answer finishes it.
  KDL::ChainIkSolverPos_LMA polisher(c.chain, L, 1e-9, 4 * options.max_iterations, 1e-15);
  const KDL::Frame goal = to_kdl(T_base_link);
  const JointVector ref = clamp_to_limits(seed);

  KDL::JntArray q_init(static_cast<unsigned>(n)), q_out(static_cast<unsigned>(n));
  std::vector<JointVector> found;
  int rejected = 0;
  double best_pos = std::numeric_limits<double>::infinity(), best_rot = best_pos;
  const size_t wanted = static_cast<size_t>(std::max(1, options.solutions_to_compare));
  // One LMA run from `start`; true when enough solutions are collected.
  auto attempt = [&](const JointVector& start) {
    for (size_t i = 0; i < n; ++i) q_init(static_cast<unsigned>(i)) = start[i];
    ++result.seeds_tried;
    solver.CartToJnt(q_init, goal, q_out);  // the return code is not trusted: FK decides
    {
      JointVector raw(n);
      for (size_t i = 0; i < n; ++i) raw[i] = q_out(static_cast<unsigned>(i));
      const Pose T0 = fk(raw, link);
      const double pe0 = position_distance(T0, T_base_link), re0 = rotation_distance(T0, T_base_link);
      const bool close = pe0 < 0.01 && re0 < 0.1;
      const bool done = pe0 <= options.position_tolerance && re0 <= options.orientation_tolerance;
      if (close && !done) {
        KDL::JntArray again = q_out;
        polisher.CartToJnt(again, goal, q_out);
      }
    }
    JointVector q(n);
    for (size_t i = 0; i < n; ++i) {
      const JointLimits& l = impl_->limits[i];
      q[i] = nearest_equivalent(q_out(static_cast<unsigned>(i)), ref[i], l.lower, l.upper);
    }
    if (!within_limits(q)) return false;
    const Pose T = fk(q, link);
    const double pe = position_distance(T, T_base_link), re = rotation_distance(T, T_base_link);
    if (pe + re < best_pos + best_rot) {
      best_pos = pe;
      best_rot = re;
    }
    if (!(pe <= options.position_tolerance && re <= options.orientation_tolerance)) return false;  // NaN fails too
    if (options.accept && !options.accept(q)) {
      ++rejected;
      return false;
    }
    found.push_back(std::move(q));
    return found.size() >= wanted;
  };
  const int total = 1 + std::max(0, options.num_seeds);
  bool enough = attempt(ref);
  for (int s = 1; s < total && !enough; ++s) {
    JointVector start(n);
    for (size_t i = 0; i < n; ++i) {
      const JointLimits& l = impl_->limits[i];
      const double lo = std::max(l.lower, -kPi), hi = std::min(l.upper, kPi);
      start[i] = lo + (hi - lo) * halton(s, kPrimes[i % 12]);
    }
    enough = attempt(start);
  }
  if (found.empty()) {
    if (rejected > 0) {
      result.reason = std::to_string(rejected) + " of " + std::to_string(result.seeds_tried) +
                      " seeds reached the pose within limits, every solution was rejected (collision or blocked path)";
    } else if (std::isfinite(best_pos)) {
      result.reason = "no IK solution within tolerance and limits from " + std::to_string(result.seeds_tried) +
                      " seeds (best error " + std::to_string(best_pos * 1000) + " mm, " + std::to_string(best_rot) + " rad)";
    } else {
      result.reason = "no IK solution within joint limits from " + std::to_string(result.seeds_tried) + " seeds";
    }
    return result;
  }
  auto best = std::min_element(found.begin(), found.end(), [&](const JointVector& a, const JointVector& b) {
    return joint_distance(a, ref) < joint_distance(b, ref);
  });
  result.ok = true;
  result.q = *best;
  const Pose T = fk(result.q, link);
  result.position_error = position_distance(T, T_base_link);
  result.orientation_error = rotation_distance(T, T_base_link);
  return result;
}

}  // namespace bcse::robot
