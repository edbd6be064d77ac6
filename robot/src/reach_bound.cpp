// A necessary condition for IK, cheap enough to ask before it: can any
// configuration put a link at a pose? Its wrist (the last arm joint's frame,
// whose origin that joint does not move) is where the pose puts it, whatever
// the joints. For arms whose joint 1 turns about an axis perpendicular to a
// group of parallel joints (2..m, the planar shoulder-elbow-wrist of UR-like
// arms, the OMY-F3M) followed by at most three joints, the wrist point's height
// along axis 1 and distance from it bound the planar reach: in joint 1's frame
// it sits at a fixed offset along the parallel axis (plus what the joints
// between the group and the last add) and within the sum of the planar link
// lengths (plus their longest planar offset) of joint 2. Those joints' offsets
// come from a grid with a Lipschitz margin; joint limits other than theirs are
// ignored (wider, so never stricter than the IK); other structures get no
// bound (every pose may be reached).
#include "bcse/robot/reach_bound.hpp"

#include "robot_model_impl.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>
#include <numbers>

namespace bcse::robot {

namespace {
Vec3 to_vec(const KDL::Vector& v) { return {v.x(), v.y(), v.z()}; }
}  // namespace

ReachBound ReachBound::of(const RobotModel& model, const std::string& link) {
  ReachBound b;
  const RobotModel::Impl& m = model.impl();
  const LinkChain& c = m.chain_of(link);
  if (!c.is_arm_chain) return b;
  // Joint origins and axes in the base frame at the zero pose.
  std::vector<Vec3> o, a;
  KDL::Frame f = KDL::Frame::Identity();
  for (const KDL::Segment& s : c.chain.segments) {
    const KDL::Joint& j = s.getJoint();
    if (j.getType() != KDL::Joint::Fixed) {
      if (j.getType() != KDL::Joint::RotAxis && j.getType() != KDL::Joint::RotX && j.getType() != KDL::Joint::RotY &&
          j.getType() != KDL::Joint::RotZ)
        return b;  // a prismatic arm joint: no bound
      o.push_back(to_vec(f * j.JointOrigin()));
      a.push_back(to_vec(f.M * j.JointAxis()).normalized());
    }
    f = f * s.pose(0.0);
  }
  const size_t n = o.size();
  if (n < 3 || n != model.dof()) return b;
  // The wrist: the last movable segment's frame, rigid with the link.
  std::string wrist;
  for (const KDL::Segment& s : c.chain.segments)
    if (s.getJoint().getType() != KDL::Joint::Fixed) wrist = s.getName();
  const JointVector zero(n, 0.0);
  b.T_link_wrist = model.fk(zero, link).inverse() * model.fk(zero, wrist);
  constexpr double kParallel = 1e-9;
  const Vec3 a1 = a[0], u = a[1];
  if (std::abs(a1.dot(u)) > kParallel) return b;
  size_t group_end = 2;  // joints [1, group_end) are parallel to u
  while (group_end < n && a[group_end].cross(u).norm() < kParallel) ++group_end;
  if (group_end < 3 || group_end >= n) return b;
  const size_t tail = n - 1 - group_end;  // joints between the group and the last, which leaves the wrist point
  if (tail > 2) return b;

  b.axis = a1;
  b.point = o[0];
  b.planar = u;
  // Coordinates in joint 1's frame at q1 = 0: x = u x a1, y = u, z = a1, from a point on axis 1.
  const Vec3 ex = u.cross(a1);
  const Vec3 r2 = o[1] - b.point;
  b.o2x = r2.dot(ex);
  b.o2z = r2.dot(a1);
  double y_fixed = r2.dot(u), planar = 0;
  for (size_t i = 1; i + 1 < group_end; ++i) {
    const Vec3 l = o[i + 1] - o[i];
    y_fixed += l.dot(u);
    planar += (l - l.dot(u) * u).norm();
  }
  // The tail's offset d from the last parallel joint's origin, over a grid of
  // its joints (the first group_end joints at zero leave d in the zero-pose axes).
  const Vec3 om = o[group_end - 1];
  constexpr int kSteps = 180;
  const double pi = std::numbers::pi;
  std::array<double, 2> lo{0, 0}, step{0, 0};
  std::array<int, 2> count{1, 1};
  for (size_t t = 0; t < tail; ++t) {
    const JointLimits& l = model.limits()[group_end + t];
    double a0 = l.lower, a1v = l.upper;
    if (a1v - a0 >= 2 * pi) {
      a0 = -pi;
      a1v = pi;
      count[t] = kSteps;  // periodic: the grid wraps
      step[t] = 2 * pi / kSteps;
    } else {
      count[t] = kSteps + 1;
      step[t] = (a1v - a0) / kSteps;
    }
    lo[t] = a0;
  }
  double dy_lo = 1e9, dy_hi = -1e9, dperp = 0, reach_tail = 0, half_steps = 0;
  for (size_t t = 0; t < tail; ++t) half_steps += 0.5 * step[t];
  JointVector q(n, 0.0);
  for (int i = 0; i < count[0]; ++i)
    for (int k = 0; k < count[1]; ++k) {
      if (tail > 0) q[group_end] = lo[0] + i * step[0];
      if (tail > 1) q[group_end + 1] = lo[1] + k * step[1];
      const Vec3 d = model.fk(q, wrist).translation() - om;
      const double dy = d.dot(u);
      dy_lo = std::min(dy_lo, dy);
      dy_hi = std::max(dy_hi, dy);
      dperp = std::max(dperp, (d - dy * u).norm());
      reach_tail = std::max(reach_tail, d.norm());
    }
  // Lipschitz margin: every tail configuration lies within half a step of a
  // grid point in each joint, and turning joint t by an angle moves the point
  // by at most its distance from that joint's origin times the angle: at most
  // the tail's true reach from the last parallel joint (the sampled one grown
  // by the same argument) plus the chain's length from there to joint t.
  if (half_steps >= 0.5) return b;
  const double reach_max = reach_tail / (1.0 - half_steps);
  // 1 mm above the IK's tolerances (1e-4 m, and 1e-3 rad turning the wrist's offset from the link).
  double margin = 1e-3 + 2e-3 * b.T_link_wrist.translation().norm(), along = 0;
  for (size_t t = 0; t < tail; ++t) {
    along += (o[group_end + t] - o[group_end + t - 1]).norm();
    margin += (reach_max + along) * 0.5 * step[t];
  }
  b.y_lo = y_fixed + dy_lo - margin;
  b.y_hi = y_fixed + dy_hi + margin;
  b.reach = planar + dperp + margin;
  b.valid = true;
  return b;
}

bool ReachBound::may_reach(const Pose& T_base_link) const {
  if (!valid) return true;
  const Vec3 r = T_base_link * T_link_wrist.translation() - point;
  const double h = r.dot(axis);
  const double rho2 = std::max(0.0, (r - h * axis).squaredNorm());
  const double rho = std::sqrt(rho2);
  // In joint 1's frame the point is (x, y, h) with y in [y_lo, y_hi] and x = +-sqrt(rho^2 - y^2).
  const double ylo = std::max(y_lo, -rho), yhi = std::min(y_hi, rho);
  if (ylo > yhi) return false;
  const double y2_min = (ylo <= 0 && yhi >= 0) ? 0.0 : std::min(ylo * ylo, yhi * yhi);
  const double y2_max = std::max(ylo * ylo, yhi * yhi);
  const double x_lo = std::sqrt(std::max(0.0, rho2 - y2_max)), x_hi = std::sqrt(std::max(0.0, rho2 - y2_min));
  // |x| nearest joint 2's x, then the planar distance from joint 2.
  const double x = std::clamp(std::abs(o2x), x_lo, x_hi);
  const double dx = x - std::abs(o2x), dz = h - o2z;
  return dx * dx + dz * dz <= reach * reach;
}

const ReachBound& reach_bound(const RobotModel& model, const std::string& link) {
  const RobotModel::Impl& m = model.impl();
  std::lock_guard<std::mutex> lock(m.reach_mutex);
  auto& slot = m.reach_bounds[link];
  if (!slot) slot = std::make_unique<ReachBound>(ReachBound::of(model, link));
  return *slot;
}

}  // namespace bcse::robot
