#include "bcse/robot/observation_pose.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

namespace bcse::robot {

JointVector observation_home() { return {0.0, -0.6, 1.6, -1.0, 1.5708, 0.0}; }

Pose camera_look_at(const Vec3& eye, const Vec3& target) {
  const Vec3 z = (target - eye).normalized();
  Vec3 x = z.cross(Vec3::UnitZ());
  if (x.norm() < 1e-9) x = z.cross(Vec3::UnitX());  // looking straight down or up
  x.normalize();
  Pose T = Pose::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = z.cross(x);
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

IkResult reach_observation_pose(const RobotModel& model, const Pose& T_base_camera, const JointVector& home,
                                const std::function<bool(const JointVector&)>& accept) {
  IkOptions ik;
  ik.solutions_to_compare = 3;  // prefer the solution nearest the home pose
  ik.accept = accept;
  IkResult r = model.ik_camera(T_base_camera, home, ik);
  if (!r.ok) {
    const Vec3 p = T_base_camera.translation();
    std::ostringstream s;
    s.precision(3);
    s << "camera at (" << p.x() << ", " << p.y() << ", " << p.z() << ") is not reachable by the arm: " << r.reason;
    r.reason = s.str();
  }
  return r;
}

std::optional<ObservationPose> find_observation_pose(const RobotModel& model, const Vec3& eye, const Vec3& target,
                                                     const ObservationSearchOptions& o) {
  // Candidates on a grid around the wanted eye, nearest first; the image stays upright
  // because every candidate looks at the same target through camera_look_at.
  std::vector<Vec3> offsets;
  const int n = std::max(0, o.max_steps);
  for (int a = -n; a <= n; ++a)
    for (int b = -n; b <= n; ++b)
      for (int c = -n; c <= n; ++c) {
        const Vec3 d = o.step * Vec3(a, b, c);
        if (d.norm() <= o.step * n + 1e-9) offsets.push_back(d);
      }
  std::stable_sort(offsets.begin(), offsets.end(), [](const Vec3& x, const Vec3& y) {
    if (std::abs(x.norm() - y.norm()) > 1e-9) return x.norm() < y.norm();
    return std::make_tuple(x.x(), x.y(), x.z()) < std::make_tuple(y.x(), y.y(), y.z());
  });
  IkOptions quick;
  quick.num_seeds = 8;
  quick.accept = o.accept;
  IkOptions near = quick;
  near.num_seeds = 2;
  for (const Vec3& d : offsets) {
    const Vec3 e = eye + d;
    if ((target - e).norm() < 0.05) continue;
    const Pose T = camera_look_at(e, target);
    const IkResult r = model.ik_camera(T, o.home, quick);
    if (!r.ok) continue;
    bool roomy = true;  // the views around it must stay reachable too
    for (int axis = 0; axis < 3 && roomy; ++axis)
      for (double sign : {-1.0, 1.0}) {
        Pose moved = T;
        moved.translation()[axis] += sign * o.margin;
        if (!model.ik_camera(moved, r.q, near).ok) {
          roomy = false;
          break;
        }
      }
    if (!roomy) continue;
    // The pose the scene will hold must pass the exact check the driver makes.
    const IkResult exact = reach_observation_pose(model, T, o.home, o.accept);
    if (!exact.ok) continue;
    return ObservationPose{e, target, T, exact.q, d.norm()};
  }
  return std::nullopt;
}

}  // namespace bcse::robot
