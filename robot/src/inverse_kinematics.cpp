// IK with KDL's Levenberg-Marquardt solver from several deterministic seeds;
// every answer is brought into the joint limits and verified by FK.
#include "robot_model_impl.hpp"

#include <kdl/chainiksolverpos_lma.hpp>
#include <tbb/parallel_invoke.h>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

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

// The SSE control word (rounding, flush-to-zero, denormals-are-zero) of the
// calling thread. A pool thread may run with other modes (libraries set them
// for speed); LMA run there under the caller's modes gives the caller's bits.
struct FpMode {
  unsigned csr = 0;
  static FpMode here() {
#if defined(__SSE__)
    return {_mm_getcsr()};
#else
    return {};
#endif
  }
  struct Scope {
    unsigned saved = 0;
    explicit Scope(FpMode m) {
#if defined(__SSE__)
      saved = _mm_getcsr();
      _mm_setcsr(m.csr);
#else
      (void)m;
#endif
    }
    ~Scope() {
#if defined(__SSE__)
      _mm_setcsr(saved);
#endif
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;
  };
};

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
  const KDL::Frame goal = to_kdl(T_base_link);
  const JointVector ref = clamp_to_limits(seed);

  // One LMA run from a start, and near the rim of the workspace (where LMA
  // creeps) a second, longer run from the almost-converged answer. Two starts
  // run at once on two cores; their answers are judged in seed order, so the
  // result is the one a single lane gives. Each lane has its own copy of the
  // chain: KDL joints cache their last pose in mutable members, so two threads
  // must not share one.
  struct Lane {
    LinkChain chain;
    KDL::ChainIkSolverPos_LMA solver, polisher;
    KDL::JntArray q_init, q_out;
    Lane(const LinkChain& c, const Eigen::Matrix<double, 6, 1>& L, int iterations, size_t n)
        : chain(c),
          solver(chain.chain, L, 1e-7, iterations, 1e-15),
          polisher(chain.chain, L, 1e-9, 4 * iterations, 1e-15),
          q_init(static_cast<unsigned>(n)),
          q_out(static_cast<unsigned>(n)) {}
    Lane(const Lane&) = delete;
    Lane& operator=(const Lane&) = delete;
  };
  std::optional<Lane> lanes[2];
  lanes[0].emplace(c, L, options.max_iterations, n);
  auto lma = [&](Lane& lane, const JointVector& start) {
    for (size_t i = 0; i < n; ++i) lane.q_init(static_cast<unsigned>(i)) = start[i];
    lane.solver.CartToJnt(lane.q_init, goal, lane.q_out);  // the return code is not trusted: FK decides
    JointVector raw(n);
    for (size_t i = 0; i < n; ++i) raw[i] = lane.q_out(static_cast<unsigned>(i));
    const Pose T0 = impl_->chain_pose(lane.chain, raw, 0.0);
    const double pe0 = position_distance(T0, T_base_link), re0 = rotation_distance(T0, T_base_link);
    const bool close = pe0 < 0.01 && re0 < 0.1;
    const bool done = pe0 <= options.position_tolerance && re0 <= options.orientation_tolerance;
    if (close && !done) {
      KDL::JntArray again = lane.q_out;
      lane.polisher.CartToJnt(again, goal, lane.q_out);
      for (size_t i = 0; i < n; ++i) raw[i] = lane.q_out(static_cast<unsigned>(i));
    }
    return raw;
  };

  std::vector<JointVector> found;
  int rejected = 0;
  bool hopeless = false;  // give_up said no solution can pass
  double best_pos = std::numeric_limits<double>::infinity(), best_rot = best_pos;
  const size_t wanted = static_cast<size_t>(std::max(1, options.solutions_to_compare));
  // The answer of one start, judged: true when enough solutions are collected.
  auto judge = [&](const JointVector& raw) {
    ++result.seeds_tried;
    JointVector q(n);
    for (size_t i = 0; i < n; ++i) {
      const JointLimits& l = impl_->limits[i];
      q[i] = nearest_equivalent(raw[i], ref[i], l.lower, l.upper);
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
      hopeless = options.give_up && options.give_up(q);
      return false;
    }
    found.push_back(std::move(q));
    return found.size() >= wanted;
  };
  const int total = 1 + std::max(0, options.num_seeds);
  auto start_of = [&](int s) {
    JointVector start(n);
    for (size_t i = 0; i < n; ++i) {
      const JointLimits& l = impl_->limits[i];
      const double lo = std::max(l.lower, -kPi), hi = std::min(l.upper, kPi);
      start[i] = lo + (hi - lo) * halton(s, kPrimes[i % 12]);
    }
    return start;
  };
  // The caller's seed alone (it usually converges), then the others two at a time.
  bool enough = judge(lma(*lanes[0], ref));
  for (int s = 1; s < total && !enough && !hopeless; s += 2) {
    JointVector a, b;
    if (s + 1 < total) {
      if (!lanes[1]) lanes[1].emplace(c, L, options.max_iterations, n);
      // Either may run on a pool thread: both under the caller's rounding and denormal modes.
      const FpMode fp = FpMode::here();
      tbb::parallel_invoke(
          [&] {
            const FpMode::Scope same(fp);
            a = lma(*lanes[0], start_of(s));
          },
          [&] {
            const FpMode::Scope same(fp);
            b = lma(*lanes[1], start_of(s + 1));
          });
    } else {
      a = lma(*lanes[0], start_of(s));
    }
    enough = judge(a);
    if (!enough && !hopeless && !b.empty()) enough = judge(b);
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
