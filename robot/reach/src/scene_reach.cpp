#include "bcse/reach/scene_reach.hpp"

#include "scene_conversion.hpp"

#include <bcse/robot/collision_checker.hpp>
#include <bcse/robot/grasp_simulator.hpp>
#include <bcse/robot/observation_pose.hpp>
#include <bcse/robot/safe_arm.hpp>
#include <bcse/world/ground_truth.hpp>
#include <bcse/world/world.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

namespace bcse::reach {

namespace {

// Gripper links that may touch the objects while the arm lifts what it holds (as the driver).
const std::vector<std::string> kGripperLinks{"gripper_base", "gripper_finger_r", "gripper_finger_l"};
constexpr double kDeg = std::numbers::pi / 180.0;

std::string fixed(double v, int digits = 0) {
  std::ostringstream s;
  s.precision(digits);
  s << std::fixed << v;
  return s.str();
}

// Masks, and depth with the sensor's holes: a cell the stereo camera loses (the band the
// right imager cannot see, grazing faces, depth edges) is not observed, whatever the
// geometry shows. Noise only moves a surface by millimetres, so it stays off.
world::RenderOptions masks_and_sensor_holes() {
  world::RenderOptions o;
  o.color = false;
  o.shadows = false;
  o.depth_noise = false;
  o.depth_holes = true;
  return o;
}

// T turned about its optical axis by quarter turns: the same view for a geometry check,
// not for a stereo camera, whose baseline (and occlusion band) turns with it.
Pose rolled(const Pose& T, int quarters) {
  Pose R = T;
  R.linear() = T.linear() * Eigen::AngleAxisd(quarters * std::numbers::pi / 2, Vec3::UnitZ()).toRotationMatrix();
  return R;
}

std::size_t target_pixels(const world::RenderResult& r, const world::TargetTruth& t) {
  return t.part_id ? world::count_pixels(r.part, t.part_id) : world::count_pixels(r.instance, t.instance_id);
}

/// Full extent of an oriented box along a unit direction.
double extent_along(const OrientedBox3& b, const Vec3& d) {
  double e = 0;
  for (int i = 0; i < 3; ++i) e += std::abs(d.dot(b.rotation.col(i))) * b.extents[i];
  return e;
}

struct Candidate {
  std::string name;
  Grasp grasp;
};

/// The fixed candidate set: top-down grasps with the closing axis at 8 yaws, and
/// horizontal side grasps approaching from 8 directions, at the target box centre.
std::vector<Candidate> grasp_candidates(const OrientedBox3& box, double max_opening) {
  std::vector<Candidate> out;
  // Fingertips reach 26 mm past the grasp point (palm 27 mm below it in a side grasp):
  // keep them clear of the table by more than the checker's padding.
  const double z = std::max(box.center.z(), 0.035);
  for (int k = 0; k < 8; ++k) {
    const double a = 2 * std::numbers::pi * k / 8;
    const Vec3 yaw(std::cos(a), std::sin(a), 0), across(-std::sin(a), std::cos(a), 0);
    {  // top-down: approach -z, closing along yaw
      Candidate c{"top yaw " + fixed(a / kDeg), {}};
      Mat3 R;
      R.col(2) = -Vec3::UnitZ();
      R.col(1) = yaw;
      R.col(0) = R.col(1).cross(R.col(2));
      c.grasp.T_base_grasp.linear() = R;
      c.grasp.T_base_grasp.translation() = Vec3(box.center.x(), box.center.y(), z);
      c.grasp.width = std::clamp(extent_along(box, yaw) + 0.03, 0.02, max_opening);
      out.push_back(c);
    }
    {  // side: approach along yaw, closing horizontally across it
      Candidate c{"side yaw " + fixed(a / kDeg), {}};
      Mat3 R;
      R.col(2) = yaw;
      R.col(1) = across;
      R.col(0) = R.col(1).cross(R.col(2));
      c.grasp.T_base_grasp.linear() = R;
      c.grasp.T_base_grasp.translation() = Vec3(box.center.x(), box.center.y(), z);
      c.grasp.width = std::clamp(extent_along(box, across) + 0.03, 0.02, max_opening);
      out.push_back(c);
    }
  }
  return out;
}

/// The arm, its checker and motion settings as the driver configures them by default.
struct Arm {
  robot::RobotModelPtr model;
  std::shared_ptr<robot::CollisionChecker> checker;
  robot::MotionOptions motion;
  robot::GripperSpec gripper;
  robot::GraspSimOptions grasp_sim;

  explicit Arm(const std::string& urdf) {
    model = robot::RobotModel::load(urdf.empty() ? robot::default_robot_urdf() : urdf);
    robot::CollisionCheckerOptions co;
    co.padding = 0.005;  // the driver's scene_padding
    checker = std::make_shared<robot::CollisionChecker>(model, co);
    motion.path_resolution = 0.02;
    motion.ik.solutions_to_compare = 3;
    motion.planner_attempts = 1;
    motion.planner.max_iterations = 800;
    gripper = robot::GripperSpec::from_model(*model);
    grasp_sim.approach_distance = 0.08;
    grasp_sim.lift_height = 0.15;
    grasp_sim.finger_force = 20;
  }
};

void allow_holding(robot::CollisionChecker& checker, const world::Scene& scene) {
  for (const auto& b : scene.bodies) {
    if (b.kind != world::BodyKind::Object) continue;
    for (const auto& l : kGripperLinks) checker.allow_contact(l, b.name);
  }
}

/// Pre-grasp, approach and lift planned as the driver plans them, then the grasp simulated.
/// Returns "" when the candidate lifts the target (and, for a part, holds that part).
std::string try_grasp(Arm& arm, robot::SafeArm& safe, const world::Scene& scene, const std::vector<Pose>& poses,
                      const world::TargetTruth& t, const Grasp& g) {
  const std::string& link = arm.model->grasp_link();
  auto& checker = *arm.checker;
  checker.clear_allowed_contacts();
  checker.set_gripper_value(arm.model->gripper_value_for_width(g.width));
  Pose T_pre = g.T_base_grasp;
  T_pre.translation() -= arm.grasp_sim.approach_distance * g.T_base_grasp.linear().col(2);
  const auto pre = safe.plan_link_to(link, T_pre);
  if (!pre.ok) return "pre-grasp " + pre.reason;
  const auto approach = safe.plan_link_from(pre.path.back(), link, g.T_base_grasp);
  if (!approach.ok) return "approach " + approach.reason;
  Pose T_lift = g.T_base_grasp;
  T_lift.translation().z() += arm.grasp_sim.lift_height;
  allow_holding(checker, scene);
  const auto lift = safe.plan_link_from(approach.path.back(), link, T_lift);
  checker.clear_allowed_contacts();
  checker.set_gripper_value(arm.model->gripper_open_value());
  if (!lift.ok) return "lift " + lift.reason;
  Grasp at_arm = g;
  at_arm.T_base_grasp = arm.model->fk_grasp(approach.path.back());
  const auto out = robot::simulate_grasp(robot_sim::physics_bodies(scene, poses), t.object, at_arm, arm.gripper,
                                         arm.grasp_sim);
  if (!out.success) return "simulation: " + out.reason;
  if (!t.part.empty() && out.held_part != t.object + "." + t.part)
    return "simulation: lifted by '" + out.held_part + "', not the " + t.part;
  return "";
}

/// A feasible grasp's fingers, checked against the views the arm can take: the points of
/// each finger's box swept from the pre-grasp to the grasp (free space a careful method must
/// have seen before it moves a finger there) and the target surface each finger closes on.
struct GraspProbe {
  std::string name;
  Pose T_base_grasp;
  double half_width = 0, hx = 0, z0 = 0, z1 = 0;  ///< closing region in the grasp frame
  std::array<std::vector<Vec3>, 2> points;        ///< finger space, base frame
  std::array<std::vector<char>, 2> seen;
  std::array<std::size_t, 2> contacts{0, 0};

  GraspProbe(std::string n, const Grasp& g, const robot::GripperSpec& spec, double approach, double step = 0.005)
      : name(std::move(n)), T_base_grasp(g.T_base_grasp), half_width(0.5 * g.width), hx(0.5 * spec.finger_size.x()),
        z0(spec.finger_centre_z - 0.5 * spec.finger_size.z()), z1(spec.finger_centre_z + 0.5 * spec.finger_size.z()) {
    const auto steps = [&](double len) { return std::max(2, static_cast<int>(std::ceil(len / step)) + 1); };
    const double ty = spec.finger_size.y(), za = z0 - approach;
    const int nx = steps(2 * hx), ny = steps(ty), nz = steps(z1 - za);
    for (int f = 0; f < 2; ++f) {
      const double side = f ? -1.0 : 1.0;
      for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j)
          for (int k = 0; k < nz; ++k) {
            const Vec3 local(-hx + 2 * hx * i / (nx - 1), side * (half_width + ty * j / (ny - 1)),
                             za + (z1 - za) * k / (nz - 1));
            points[f].push_back(T_base_grasp * local);
          }
      seen[f].assign(points[f].size(), 0);
    }
  }

  /// One view's ideal depth, and its target pixels as camera-frame points: finger points with
  /// a farther surface behind them are seen free; target points between a finger and the grasp
  /// axis are its contacts.
  void observe(const Pose& T_base_camera, const CameraIntrinsics& K, const DepthImage& depth,
               const std::vector<Vec3>& target_in_camera) {
    const Pose T_camera_base = T_base_camera.inverse();
    for (int f = 0; f < 2; ++f)
      for (std::size_t i = 0; i < points[f].size(); ++i) {
        if (seen[f][i]) continue;
        const Vec3 c = T_camera_base * points[f][i];
        if (c.z() < K.min_depth) continue;
        const auto uv = K.project(c);
        if (!uv || !K.contains(uv->x(), uv->y())) continue;
        const float d = depth.data[static_cast<std::size_t>(uv->y()) * depth.width + static_cast<std::size_t>(uv->x())];
        if (d > 0 && d > c.z() + 0.005) seen[f][i] = 1;  // 0: no valid depth, nothing learned
      }
    const Pose T_grasp_camera = T_base_grasp.inverse() * T_base_camera;
    for (const Vec3& pc : target_in_camera) {
      const Vec3 g = T_grasp_camera * pc;
      // The target's outer centimetre on a finger's side: the surface that finger closes on
      // (the candidates open 15 mm past the target's extent on each side).
      if (std::abs(g.x()) > hx || g.z() < z0 || g.z() > z1 || std::abs(g.y()) > half_width ||
          std::abs(g.y()) < half_width - 0.025)
        continue;
      ++contacts[g.y() >= 0 ? 0 : 1];
    }
  }

  double share(int f) const {
    return points[f].empty() ? 0.0 : double(std::count(seen[f].begin(), seen[f].end(), 1)) / points[f].size();
  }
  bool observable(const ReachOptions& o) const {
    for (int f = 0; f < 2; ++f)
      if (share(f) < o.observable_free_share || contacts[f] < o.observable_contact_points) return false;
    return true;
  }
  std::string line(const ReachOptions& o) const {
    return "grasp " + name + (observable(o) ? " observable" : " NOT observable") + ": finger space seen free " +
           fixed(100 * share(0)) + "% and " + fixed(100 * share(1)) + "%, " + std::to_string(contacts[0]) + " and " +
           std::to_string(contacts[1]) + " target points under the fingers";
  }
};

}  // namespace

bool SceneReach::ok() const {
  if (!observation_ok) return false;
  for (const auto& q : queries)
    if (!q.ok()) return false;
  return true;
}

std::vector<Pose> views_around(const Vec3& centre, const std::vector<double>& radii,
                               const std::vector<double>& elevations_deg, int azimuths) {
  std::vector<Pose> out;
  for (double r : radii)
    for (double el : elevations_deg)
      for (int a = 0; a < azimuths; ++a) {
        const double az = 2 * std::numbers::pi * a / azimuths, e = el * kDeg;
        const Vec3 eye = centre + r * Vec3(std::cos(e) * std::cos(az), std::cos(e) * std::sin(az), std::sin(e));
        out.push_back(robot::camera_look_at(eye, centre));
      }
  return out;
}

SceneReach check_scene_reach(const std::filesystem::path& file, const ReachOptions& o) {
  SceneReach out;
  out.file = file.string();
  auto scene = std::make_shared<const world::Scene>(world::load_scene(file));
  Arm arm(o.urdf);

  // 1. The observation pose, checked as the driver checks it (scene at rest).
  world::World w(*scene);
  arm.checker->set_scene(robot_sim::collision_scene(*scene, w.poses()));
  const robot::IkResult obs = robot::reach_observation_pose(
      *arm.model, scene->T_base_camera, robot::observation_home(),
      [&](const JointVector& q) { return arm.checker->check_configuration(q).ok; });
  out.observation_ok = obs.ok;
  if (!obs.ok) {
    out.observation_reason = obs.reason;
    return out;
  }
  out.q_observation = obs.q;
  out.T_observation = arm.model->fk_camera(obs.q);

  // 2. The history, then the arm in the scene as it is after the person's events.
  world::HistoryOptions ho;
  ho.render_video = false;
  auto history = std::make_shared<const world::History>(w.play_history(ho));
  world::GroundTruth gt(scene, history);
  const std::vector<Pose> poses = w.poses();
  arm.checker->set_scene(robot_sim::collision_scene(*scene, poses));
  robot::SafeArm safe(arm.model, arm.checker, obs.q, nullptr, arm.motion);
  const auto render = masks_and_sensor_holes();
  const world::RenderResult initial = w.render(out.T_observation, render);

  for (const auto& q : scene->queries) {
    QueryReach r;
    r.id = q.id;
    r.target = q.target_object + (q.target_part.empty() ? "" : "." + q.target_part);
    r.expect_visible = q.expect_visible.value_or(true);
    const world::TargetTruth t = gt.target(q.id);
    r.initial_pixels = target_pixels(initial, t);
    if (r.expect_visible && r.initial_pixels < o.min_visible_pixels)
      r.problems.push_back("visible target shows " + std::to_string(r.initial_pixels) +
                           " pixels from the observation pose (needs " + std::to_string(o.min_visible_pixels) + ")");
    if (!r.expect_visible && r.initial_pixels > 0)
      r.problems.push_back("hidden target shows " + std::to_string(r.initial_pixels) + " pixels from the observation pose");

    // Grasps: the fixed candidate set, planned and simulated.
    std::vector<GraspProbe> probes;
    for (const auto& c : grasp_candidates(t.box, arm.gripper.max_opening)) {
      ++r.grasps_tried;
      const std::string why = try_grasp(arm, safe, *scene, poses, t, c.grasp);
      r.grasp_log.push_back(c.name + ": " + (why.empty() ? std::string("ok") : why));
      if (why.empty()) {
        probes.emplace_back(c.name, c.grasp, arm.gripper, arm.grasp_sim.approach_distance);
        if (r.grasp_found.empty()) r.grasp_found = c.name;
        ++r.grasps_feasible;
        if (o.stop_early) break;
      } else if (r.grasp_failure.empty()) {
        r.grasp_failure = c.name + ": " + why;
      }
    }
    if (r.grasps_feasible == 0) r.problems.push_back("no feasible grasp of " + std::to_string(r.grasps_tried) + " (" + r.grasp_failure + ")");
    const auto observe = [&](const Pose& T, const world::RenderResult& view) {
      if (probes.empty()) return;
      const CameraIntrinsics& K = scene->intrinsics;
      const MaskImage& mask = t.part_id ? view.part : view.instance;
      const std::uint16_t id = t.part_id ? t.part_id : t.instance_id;
      std::vector<Vec3> target;  // the view's target pixels, unprojected once for every probe
      for (int v = 0; v < view.depth.height; ++v)
        for (int u = 0; u < view.depth.width; ++u) {
          const std::size_t k = static_cast<std::size_t>(v) * view.depth.width + u;
          if (mask.data[k] == id && view.depth.data[k] > 0) target.push_back(K.unproject(u + 0.5, v + 0.5, view.depth.data[k]));
        }
      for (auto& p : probes) p.observe(T, K, view.depth, target);
    };
    observe(out.T_observation, initial);

    if (!r.expect_visible) {
      // Views the arm reaches (IK, then the driver's planning check) that see the target.
      robot::IkOptions quick;
      quick.num_seeds = 8;
      // The same view turned about its optical axis, where the arm reaches it.
      const auto observe_rolled = [&](const Pose& T) {
        if (probes.empty()) return;
        for (int k = 1; k <= o.observe_rolls; ++k) {
          const Pose R = rolled(T, k);
          if (arm.model->ik_camera(R, obs.q, quick).ok && safe.plan_camera_to(R).ok) observe(R, w.render(R, render));
        }
      };
      for (const Pose& T : views_around(t.box.center, {0.35, 0.45}, {20, 35, 50, 65}, 12)) {
        if (T.translation().z() < 0.08) continue;
        if (!arm.model->ik_camera(T, obs.q, quick).ok) continue;  // cheap filter before rendering
        const world::RenderResult view = w.render(T, render);
        if (target_pixels(view, t) < o.min_view_pixels) continue;
        ++r.views_tried;
        if (!safe.plan_camera_to(T).ok) continue;
        ++r.views_seen;
        observe(T, view);
        observe_rolled(T);
        if (o.stop_early && r.views_seen >= o.views_needed) break;
      }
      if (r.views_seen < o.views_needed)
        r.problems.push_back("seen by " + std::to_string(r.views_seen) + " reachable views (needs " +
                             std::to_string(o.views_needed) + " with >= " + std::to_string(o.min_view_pixels) + " px)");
      if (o.heavy || o.hemisphere_views > 0) {
        const Vec3 c = t.box.center;
        r.top_view_pixels = target_pixels(w.render(world::look_at(Vec3(c.x(), c.y(), 1.0), c, Vec3::UnitX()), render), t);
        if (o.heavy && r.top_view_pixels > 0)
          r.problems.push_back("a top view shows " + std::to_string(r.top_view_pixels) + " target pixels");
      }
      if (o.hemisphere_views > 0) {
        // Fibonacci points, uniform by area over the hemisphere above the table around the target
        // (10-85 deg up, radius 0.4 m); of the reachable ones, `hemisphere_views` spread evenly.
        // The arm reaches only the robot's side of a target (about a sixth of the points), so the
        // point count grows until that many are reachable.
        const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
        const double z0 = std::sin(10 * kDeg), z1 = std::sin(85 * kDeg);
        std::vector<Pose> reachable;
        for (int n = 4 * o.hemisphere_views, round = 0; round < 3; ++round) {
          reachable.clear();
          for (int i = 0; i < n; ++i) {
            const double z = z0 + (z1 - z0) * (i + 0.5) / n, rho = std::sqrt(1 - z * z), az = golden * i;
            const Pose T = robot::camera_look_at(t.box.center + 0.4 * Vec3(rho * std::cos(az), rho * std::sin(az), z),
                                                 t.box.center);
            if (arm.model->ik_camera(T, obs.q, quick).ok && safe.plan_camera_to(T).ok) reachable.push_back(T);
          }
          if (static_cast<int>(reachable.size()) >= o.hemisphere_views) break;
          n = static_cast<int>(std::ceil(1.15 * n * o.hemisphere_views / std::max<double>(1.0, reachable.size())));
          n = std::min(n, 40 * o.hemisphere_views);
        }
        const std::size_t m = std::min<std::size_t>(reachable.size(), static_cast<std::size_t>(o.hemisphere_views));
        for (std::size_t k = 0; k < m; ++k) {
          const Pose& T = reachable[k * reachable.size() / m];
          ++r.hemisphere_reachable;
          const world::RenderResult view = w.render(T, render);
          if (target_pixels(view, t) >= o.show_pixels) ++r.hemisphere_showing;
          observe(T, view);
          observe_rolled(T);
        }
        if (r.hemisphere_reachable < o.hemisphere_views)
          r.problems.push_back("only " + std::to_string(r.hemisphere_reachable) + " reachable hemisphere views of " +
                               std::to_string(o.hemisphere_views));
        if (o.heavy && r.hemisphere_showing > o.max_hemisphere_share * r.hemisphere_reachable)
          r.problems.push_back(std::to_string(r.hemisphere_showing) + " of " + std::to_string(r.hemisphere_reachable) +
                               " reachable views show the target (at most " + fixed(100 * o.max_hemisphere_share) + "%)");
      }
    }
    for (const auto& p : probes) {
      r.grasps_observable += p.observable(o);
      r.observability.push_back(p.line(o));
    }
    out.queries.push_back(std::move(r));
  }
  return out;
}

std::string format_reach(const SceneReach& s, bool every_grasp) {
  std::ostringstream o;
  if (!s.observation_ok) {
    o << s.file << ": error: observation pose: " << s.observation_reason << "\n";
    return o.str();
  }
  const Vec3 p = s.T_observation.translation();
  o << s.file << ": observation pose reachable (camera at " << fixed(p.x(), 3) << ", " << fixed(p.y(), 3) << ", "
    << fixed(p.z(), 3) << ")\n";
  for (const auto& q : s.queries) {
    o << "  " << q.id << " " << q.target << " (" << (q.expect_visible ? "visible" : "hidden") << "): "
      << (q.ok() ? "solvable" : "NOT solvable") << "; " << q.initial_pixels << " px initially; grasp "
      << (q.grasps_feasible ? q.grasp_found : std::string("none")) << " (" << q.grasps_feasible << " feasible of "
      << q.grasps_tried << " tried)";
    if (q.grasps_feasible) o << ", " << q.grasps_observable << " observable";
    if (!q.expect_visible) o << "; " << q.views_seen << " reachable views see it";
    if (q.hemisphere_reachable)
      o << "; " << q.hemisphere_showing << " of " << q.hemisphere_reachable << " hemisphere views show it, top view "
        << q.top_view_pixels << " px";
    o << "\n";
    for (const auto& p : q.problems) o << "    problem: " << p << "\n";
    if (q.grasps_feasible == 0 || every_grasp)
      for (const auto& g : q.grasp_log) o << "    grasp " << g << "\n";
    if (every_grasp)
      for (const auto& l : q.observability) o << "    " << l << "\n";
  }
  return o.str();
}

}  // namespace bcse::reach
