#include "bcse/robot/joint_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace bcse::robot {

namespace {

struct Tree {
  std::vector<JointVector> nodes;
  std::vector<int> parent;

  int nearest(const JointVector& q) const {
    int best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < nodes.size(); ++i) {
      double d = 0;
      for (size_t j = 0; j < q.size(); ++j) d += (nodes[i][j] - q[j]) * (nodes[i][j] - q[j]);
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(i);
      }
    }
    return best;
  }
  std::vector<JointVector> path_to_root(int i) const {
    std::vector<JointVector> out;
    for (; i >= 0; i = parent[static_cast<size_t>(i)]) out.push_back(nodes[static_cast<size_t>(i)]);
    return out;
  }
};

double max_delta(const JointVector& a, const JointVector& b) {
  double m = 0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

JointVector toward(const JointVector& from, const JointVector& to, double step) {
  const double d = max_delta(from, to);
  if (d <= step) return to;
  JointVector q(from.size());
  for (size_t i = 0; i < q.size(); ++i) q[i] = from[i] + (to[i] - from[i]) * step / d;
  return q;
}

enum class Extend { Trapped, Advanced, Reached };

}  // namespace

PlanResult plan_joint_path(CollisionChecker& checker, const JointVector& from, const JointVector& to,
                           const PlannerOptions& o) {
  PlanResult r;
  const auto& model = checker.model();
  if (const auto c = checker.check_configuration(from); !c.ok) {
    r.reason = "start is invalid: " + c.reason;
    return r;
  }
  if (const auto c = checker.check_configuration(to); !c.ok) {
    r.reason = "goal is invalid: " + c.reason;
    return r;
  }
  auto edge_ok = [&](const JointVector& a, const JointVector& b) { return checker.check_path(a, b, o.resolution).ok; };
  if (edge_ok(from, to)) {
    r.ok = true;
    r.waypoints = {from, to};
    return r;
  }

  // Sampling box: the joint limits, cut to one turn around zero but always
  // containing both ends (whole turns beyond that only add equivalent space).
  const size_t n = model.dof();
  std::vector<double> lo(n), hi(n);
  for (size_t i = 0; i < n; ++i) {
    const auto& l = model.limits()[i];
    lo[i] = std::max(l.lower, std::min({-std::numbers::pi, from[i], to[i]}));
    hi[i] = std::min(l.upper, std::max({std::numbers::pi, from[i], to[i]}));
  }
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  Tree a{{from}, {-1}}, b{{to}, {-1}};
  auto extend = [&](Tree& t, const JointVector& target) {
    const int near = t.nearest(target);
    const JointVector q = toward(t.nodes[static_cast<size_t>(near)], target, o.step);
    if (!edge_ok(t.nodes[static_cast<size_t>(near)], q)) return Extend::Trapped;
    t.nodes.push_back(q);
    t.parent.push_back(near);
    return max_delta(q, target) < 1e-12 ? Extend::Reached : Extend::Advanced;
  };
  bool a_is_start = true;
  for (int it = 0; it < o.max_iterations; ++it) {
    r.iterations = it + 1;
    JointVector sample(n);
    for (size_t i = 0; i < n; ++i) sample[i] = lo[i] + (hi[i] - lo[i]) * unit(rng);
    if (extend(a, sample) != Extend::Trapped) {
      const JointVector& added = a.nodes.back();
      Extend e = Extend::Advanced;
      while (e == Extend::Advanced) e = extend(b, added);  // connect greedily
      if (e == Extend::Reached) {
        auto pa = a.path_to_root(static_cast<int>(a.nodes.size()) - 1);
        auto pb = b.path_to_root(static_cast<int>(b.nodes.size()) - 1);
        std::reverse(pa.begin(), pa.end());
        pa.insert(pa.end(), pb.begin() + 1, pb.end());  // the joint node appears in both
        if (!a_is_start) std::reverse(pa.begin(), pa.end());
        r.waypoints = std::move(pa);
        r.ok = true;
        break;
      }
    }
    std::swap(a, b);
    a_is_start = !a_is_start;
  }
  if (!r.ok) {
    r.reason = "no collision-free joint path found in " + std::to_string(r.iterations) + " planner iterations";
    return r;
  }
  // Shortcut: replace stretches by straight segments when those are free.
  auto& w = r.waypoints;
  for (int s = 0; s < o.shortcut_attempts && w.size() > 2; ++s) {
    const size_t i = static_cast<size_t>(unit(rng) * static_cast<double>(w.size()));
    const size_t j = static_cast<size_t>(unit(rng) * static_cast<double>(w.size()));
    const size_t x = std::min(i, j), y = std::max(i, j);
    if (y < x + 2 || y >= w.size()) continue;
    if (edge_ok(w[x], w[y])) w.erase(w.begin() + static_cast<long>(x) + 1, w.begin() + static_cast<long>(y));
  }
  return r;
}

}  // namespace bcse::robot
