#include "sim_driver.hpp"

#include "scene_conversion.hpp"

#include <bcse/framework/data_dir.hpp>
#include <bcse/roles/mapping.hpp>
#include <bcse/robot/observation_pose.hpp>
#include <bcse/robot/reach_bound.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace bcse::robot_sim {

namespace fs = std::filesystem;

namespace {

// Gripper links that may touch the objects while the arm lifts what it holds.
const std::vector<std::string> kGripperLinks{"gripper_base", "gripper_finger_r", "gripper_finger_l"};

std::string mm(double metres) {
  std::ostringstream s;
  s.precision(0);
  s << std::fixed << metres * 1000.0;
  return s.str();
}

/// The driver's door: a pose must be finite with an orthonormal rotation.
std::optional<std::string> bad_pose(const Pose& T) {
  if (!T.matrix().allFinite()) return "the pose is not finite (NaN or infinite values)";
  const Eigen::Matrix3d R = T.linear();
  if (!(R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-6) || !(R.determinant() > 0)) {
    return "the pose's rotation is not a rotation matrix";
  }
  return std::nullopt;
}

const char* kHeldName = "held object";

std::vector<fs::path> scene_files(const fs::path& p) {
  if (!fs::is_directory(p)) return {p};
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(p)) {
    const auto ext = e.path().extension();
    if (e.is_regular_file() && (ext == ".yaml" || ext == ".yml")) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

StageSpec SimRobotDriver::spec() {
  return {
      .type = "robot_driver.sim",
      .description = "6-DoF arm with parallel gripper and wrist D435i in the simulated world: IK and joint paths "
                     "planned against the arm, the table and the map it is given, executed in the true world "
                     "(an unexpected contact stops the arm), Bullet grasp execution",
      .params = {
          param_path("scene", "", "scene file or folder of scene files; empty: the built-in default scene"),
          param_path("urdf", "", "robot URDF (a 6-DoF arm); empty: the project's arm (share/bcse/models/bcse_arm.urdf)"),
          // Six values, checked at validate: this driver drives 6-DoF arms (configure refuses another URDF).
          param_list_fixed("home", {0.0, -0.6, 1.6, -1.0, 1.5708, 0.0},
                           "IK seed for the scene's observation pose: one value per arm joint (6)"),
          param_double("path_resolution", 0.02, 0.001, 0.2, "rad between checked samples of a joint path"),
          param_double("scene_padding", 0.005, 0.0, 0.02, "safety distance to the scene (m)"),
          param_int("planner_attempts", 1, 0, 10,
                    "IK solutions per command for which a blocked straight path is planned around (RRT-Connect)"),
          param_int("planner_iterations", 800, 10, 100000, "RRT-Connect iteration budget per attempt"),
          param_double("approach_distance", 0.08, 0.0, 0.3, "pre-grasp offset back along the approach (m)"),
          param_double("lift_height", 0.15, 0.10, 0.4, "lift after closing (m)"),
          param_double("finger_force", 20.0, 1.0, 50.0, "closing force per finger (N)"),
          param_double("history_speed", 1.0, 0.1, 10.0, ">1 plays the person's motions faster (fewer frames)"),
          param_bool("render_noise", true, "D435-like depth noise and holes"),
          param_bool("unknown_blocks_arm", false,
                     "unknown map space inside the map's bounds blocks the arm's links too, not only the gripper"),
          param_double("rest_overhang", 0.03, -1.0, 0.2,
                       "objects rest on supports: unknown map space above observed free space blocks nothing farther "
                       "than this sideways from unknown space that stands on a support (m); negative: all unknown blocks"),
      },
  };
}

void SimRobotDriver::configure(const Params& p, Context& ctx) {
  // The built-in scene: share/bcse/scenes of the install or the build tree (bcse/framework/data_dir.hpp).
  default_scene_ = p.get_string("scene").empty() ? data_file("scenes/default.yaml").string() : p.get_string("scene");
  const std::string urdf = p.get_string("urdf").empty() ? robot::default_robot_urdf() : p.get_string("urdf");
  model_ = robot::RobotModel::load(urdf);
  if (model_->camera_link().empty()) throw std::runtime_error("URDF '" + urdf + "' has no camera_color_optical_frame");
  gripper_ = robot::GripperSpec::from_model(*model_);
  rigid_with_camera_.clear();
  for (const auto& link : model_->link_names()) {
    try {
      (void)model_->T_flange(link);  // throws when the link moves relative to the flange
      rigid_with_camera_.insert(link);
    } catch (const std::exception&) {
    }
  }
  home_ = p.get_list("home");
  // `home` is declared (and checked at validate) with 6 values, the shipped arm's joints.
  if (model_->dof() != home_.size())
    throw std::runtime_error("URDF '" + urdf + "' has an arm of " + std::to_string(model_->dof()) +
                             " joints, but robot_driver.sim drives 6-DoF arms (its param home has 6 values)");
  motion_.path_resolution = p.get_double("path_resolution");
  motion_.ik.solutions_to_compare = 3;  // prefer short joint motions
  motion_.planner_attempts = static_cast<int>(p.get_int("planner_attempts"));
  motion_.planner.max_iterations = static_cast<int>(p.get_int("planner_iterations"));
  checker_options_.padding = p.get_double("scene_padding");
  grasp_options_.approach_distance = p.get_double("approach_distance");
  grasp_options_.lift_height = p.get_double("lift_height");
  grasp_options_.finger_force = p.get_double("finger_force");
  history_speed_ = p.get_double("history_speed");
  render_noise_ = p.get_bool("render_noise");
  unknown_blocks_arm_ = p.get_bool("unknown_blocks_arm");
  rest_overhang_ = p.get_double("rest_overhang");
  checker_ = std::make_shared<robot::CollisionChecker>(model_, checker_options_);
  robot::CollisionCheckerOptions contact = checker_options_;
  contact.padding = 0;  // execution: touching is what counts
  truth_ = std::make_unique<robot::CollisionChecker>(model_, contact);
  for (const auto& [a, b] : checker_->zero_pose_self_collisions()) {
    ctx.log(LogLevel::Warn, "robot model: " + a + " and " + b + " collide at the zero pose");
  }
}

std::vector<EpisodeSpec> SimRobotDriver::episodes(const std::string& scene, Context&) {
  std::vector<EpisodeSpec> out;
  for (const auto& file : scene_files(scene.empty() ? default_scene_ : scene)) {
    const world::Scene s = world::load_scene(file);
    for (const auto& q : s.queries) {
      EpisodeSpec e;
      e.scene = file.string();
      e.query = q.id;
      e.instruction = q.instruction;
      out.push_back(std::move(e));
    }
  }
  return out;
}

std::vector<Pose> SimRobotDriver::world_poses() const { return world_->poses(); }

void SimRobotDriver::sync_truth_scene() { truth_->set_scene(collision_scene(*scene_, world_poses(), held_)); }

void SimRobotDriver::use_planning_scene(const Map* map, const std::vector<OrientedBox3>& ignore_in) {
  std::vector<OrientedBox3> ignore = ignore_in;
  if (map) {
    // What the gripper holds is seen in the map where it is: not an obstacle to itself.
    if (auto b = held_box_now()) {
      b->extents.array() += 2 * map->voxel_size();
      ignore.push_back(*b);
    }
  }
  PlanningKey key{map, map ? map->revision() : 0, map ? swept_.size() : 0, !ignore.empty()};
  if (ignore.empty() && planning_key_ && *planning_key_ == key) return;  // cached by map revision
  robot::CollisionScene scene = known_;
  if (map) {
    // The map's blocking cells, once per revision: every grasp checked against it
    // differs only in the cells between its fingers.
    const PlanningKey cells_key{map, map->revision(), swept_.size(), false};
    if (!map_cells_ || map_cells_->first != cells_key) {
      const CollisionPolicy policy{map->bounds(), unknown_blocks_arm_};
      robot::MapObstacleOptions o;
      // A cell the arm's boxes (with the safety distance) touch was swept, not only one whose centre they hold.
      const double grow = 2 * (checker_options_.padding + map->voxel_size());
      o.known_free = swept_;
      for (auto& b : o.known_free) b.extents.array() += grow;
      o.rest_overhang = rest_overhang_;
      map_cells_.emplace(cells_key, robot::map_obstacle_cells(map->grid(), policy, o));
    }
    auto obstacles = robot::map_obstacles(map_cells_->second, ignore);
    scene.insert(scene.end(), obstacles.objects.begin(), obstacles.objects.end());
  }
  checker_->set_scene(scene);
  planning_key_ = ignore.empty() ? std::optional<PlanningKey>(key) : std::nullopt;
}

OrientedBox3 SimRobotDriver::between_fingers(const Grasp& g, const Map& map) const {
  // The finger boxes' span along the approach, the opening plus a voxel each side.
  const double v = map.voxel_size();
  OrientedBox3 b;
  b.rotation = g.T_base_grasp.linear();
  b.center = g.T_base_grasp * Vec3(0, 0, gripper_.finger_centre_z);
  b.extents = Vec3(gripper_.finger_size.x() + 2 * v, g.width + 2 * v, gripper_.finger_size.z() + 2 * v);
  return b;
}

OrientedBox3 SimRobotDriver::held_box(const Pose& G, double width, const Map* map) const {
  const double margin = map ? map->voxel_size() : 0.005;
  // Without a map the object is known only by the opening the fingers closed to.
  // Never behind the fingers' base: the palm is there.
  const double finger_base = gripper_.finger_centre_z - 0.5 * gripper_.finger_size.z();
  Vec3 lo(-0.5 * std::max(width, gripper_.finger_size.x()), -0.5 * width,
          std::max(finger_base, gripper_.finger_centre_z - 0.5 * width));
  Vec3 hi(-lo.x(), -lo.y(), gripper_.finger_centre_z + 0.5 * std::max(width, gripper_.finger_size.z()));
  if (map) {
    // The map's surface in the closing region's column, beyond the fingertips
    // along the approach (what hangs below the fingers), above the table.
    const Pose Gi = G.inverse();
    const double half_y = 0.5 * width + margin, half_x = 0.5 * std::max(width, gripper_.finger_size.x()) + margin;
    const double z0 = finger_base, z1 = z0 + 0.3;
    bool any = false;
    for (const Vec3& p : map->surface().points) {
      if (!(p.z() > table_top_ + margin)) continue;
      const Vec3 q = Gi * p;
      if (std::abs(q.y()) > half_y || std::abs(q.x()) > half_x || q.z() < z0 || q.z() > z1) continue;
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
      any = true;
    }
    // Surface cells just above the table are left out (they are the table's):
    // an object whose lowest surface is that close stood on it and reaches down to it.
    const double down = -G.linear().col(2).z();
    if (any && down > 0.5) {
      const double z_table = (G.translation().z() - table_top_) / down;  // along the approach
      if (hi.z() + 3 * margin >= z_table) hi.z() = std::max(hi.z(), z_table);
    }
  }
  OrientedBox3 b;
  b.center = 0.5 * (lo + hi);
  b.extents = (hi - lo).array() + 2 * margin;
  b.rotation = Eigen::Matrix3d::Identity();
  return b;
}

std::optional<OrientedBox3> SimRobotDriver::held_box_now() const {
  if (!held_local_ || !arm_) return std::nullopt;
  const Pose T = model_->fk(arm_->joints(), model_->grasp_link());
  OrientedBox3 b = *held_local_;
  b.center = T * held_local_->center;
  b.rotation = T.linear() * held_local_->rotation;
  return b;
}

void SimRobotDriver::apply_allowances() {
  checker_->clear_allowed_contacts();
  if (!unknown_blocks_arm_) {
    for (const auto& l : model_->link_names())
      if (std::find(kGripperLinks.begin(), kGripperLinks.end(), l) == kGripperLinks.end())
        checker_->allow_contact(l, robot::kUnknownMapSpace);
  }
}

void SimRobotDriver::remember_swept(const std::vector<JointVector>& path) {
  // Space the arm's body has been in holds nothing (else the motion would have
  // stopped): map cells there are free. Sampled every ~0.1 rad.
  const auto names = model_->link_names();
  for (size_t k = 0; k < path.size(); ++k) {
    const JointVector& q = path[k];
    if (!last_swept_.empty() && k + 1 < path.size()) {
      double d = 0;
      for (size_t j = 0; j < q.size(); ++j) d = std::max(d, std::abs(q[j] - last_swept_[j]));
      if (d < 0.1) continue;
    }
    last_swept_ = q;
    const auto poses = model_->fk_all(q, checker_->gripper_value());
    for (const auto& g : model_->collision_geometry()) {
      const auto it = std::find(names.begin(), names.end(), g.link);
      if (it == names.end()) continue;
      const Pose& T = poses[static_cast<size_t>(it - names.begin())];
      for (const auto& o : g.shapes) {
        if (o.shape.type != robot::CollisionShape::Type::Box) continue;
        const Pose P = T * o.pose;
        swept_.push_back({P.translation(), P.linear(), o.shape.size});
      }
    }
  }
}

void SimRobotDriver::reset(const EpisodeSpec& episode, Context&) {
  episode_ = episode;
  const std::string file = episode.scene.empty() ? default_scene_ : episode.scene;
  scene_ = std::make_shared<world::Scene>(world::load_scene(file));
  if (episode_.query.empty() && !scene_->queries.empty()) episode_.query = scene_->queries.front().id;
  world_ = std::make_unique<world::World>(*scene_);  // settles the scene; renders the history from its pose
  const JointVector q_obs = observation_configuration(file);
  held_.assign(scene_->bodies.size(), false);
  held_local_.reset();
  checker_->detach_all();
  truth_->detach_all();
  clock_ = 0;
  frames_rendered_ = 0;
  // The robot knows the table it stands at and the furniture the scene declares
  // known (a shelf's model, as shelf picking gives it); everything else only
  // through a map. Refusals name them "table" and "known furniture", never by name.
  known_.clear();
  for (auto& o : collision_scene(*scene_, world_->poses(), {})) {  // the scene's solids, converted once
    const int i = scene_->find(o.name);
    if (i < 0) continue;
    const world::Body& body = scene_->bodies[size_t(i)];
    if (body.kind == world::BodyKind::Occluder && body.known) {
      o.name = "known furniture";
      known_.push_back(std::move(o));
    } else if (body.kind == world::BodyKind::Table) {
      o.name = "table";
      known_.push_back(std::move(o));
      const auto box = world::part_box(body, -1, world_->poses()[size_t(i)]);
      table_top_ = box.center.z() + 0.5 * (box.rotation.cwiseAbs() * box.extents).z();
    }
  }
  planning_key_.reset();
  map_cells_.reset();
  swept_.clear();
  last_swept_.clear();
  stopped_ = false;
  checker_->set_gripper_value(model_->gripper_open_value());
  truth_->set_gripper_value(model_->gripper_open_value());
  use_planning_scene(nullptr);
  apply_allowances();
  arm_ = std::make_unique<robot::SafeArm>(model_, checker_, q_obs, nullptr, motion_);
  remember_swept({q_obs});

  // The history video: the arm holds the observation pose while the person acts.
  world::HistoryOptions h;
  h.speed = history_speed_;
  h.render.seed = episode.seed;
  h.render.depth_noise = render_noise_;
  h.render.depth_holes = render_noise_;
  h.frame_camera = model_->fk_camera(q_obs);  // the camera pose the arm really holds
  history_ = std::make_shared<world::History>(world_->play_history(h));
  clock_ = history_->video.frames.empty() ? 0.0 : history_->video.frames.back()->stamp;
  ground_truth_ = std::make_unique<SimGroundTruth>(scene_, history_, episode_.query);
  sync_truth_scene();  // objects moved during the history
}

JointVector SimRobotDriver::observation_configuration(const std::string& file) {
  // The arm is placed (not moved) at the observation pose: IK, limits and collisions checked
  // against the scene at rest (the episode's world, settled, before the history).
  checker_->set_scene(collision_scene(*scene_, world_poses()));
  // The scene's pose is used as it is: an unreachable one is the scene's error
  // (`bcse scene check --reach` finds it; robot::find_observation_pose proposes one).
  const robot::IkResult obs = robot::reach_observation_pose(
      *model_, scene_->T_base_camera, home_, [&](const JointVector& q) { return checker_->check_configuration(q).ok; });
  if (obs.ok) return obs.q;
  throw std::runtime_error("scene '" + file + "': the observation pose is not reachable (" + obs.reason +
                           "); the driver does not move it: fix the scene's camera (bcse scene check --reach " + file +
                           ")");
}

Video SimRobotDriver::history(Context&) {
  if (!history_) throw std::logic_error("robot_driver.sim: history() before reset()");
  return history_->video;
}

RgbdFrame SimRobotDriver::observe(Context&) {
  if (!world_) throw std::logic_error("robot_driver.sim: observe() before reset()");
  const Pose T = model_->fk_camera(arm_->joints());
  world::RenderOptions ro;
  ro.seed = episode_.seed;
  ro.frame_index = 1000000 + frames_rendered_++;
  ro.depth_noise = render_noise_;
  ro.depth_holes = render_noise_;
  world::RenderResult r = world_->render(T, ro);
  RgbdFrame f;
  clock_ += 1.0;  // one simulated second per observation after the history
  f.stamp = clock_;
  f.color = std::move(r.color);
  f.depth = std::move(r.depth);
  f.intrinsics = scene_->intrinsics;
  f.T_base_camera = T;
  ground_truth_->add_observation(f.stamp, std::move(r.instance), std::move(r.part));
  return f;
}

std::optional<JointVector> SimRobotDriver::reach_camera(const Pose& T_base_camera, const Map* map, Context&) {
  if (stopped_ || bad_pose(T_base_camera)) return std::nullopt;
  // Beyond the arm's reach no seed converges (the most expensive IK failure: every
  // seed runs out of iterations); the bound never refuses a reachable camera.
  if (!robot::may_reach(*model_, model_->camera_link(), T_base_camera)) return std::nullopt;
  use_planning_scene(map);
  apply_allowances();
  // View generators ask this for many candidates, most of them out of reach or
  // in collision: a free goal configuration first (IK + one check per seed),
  // only then the path to it (where the planner may run).
  robot::IkOptions goal = motion_.ik;
  goal.solutions_to_compare = 1;
  goal.accept = [&](const JointVector& q) { return checker_->check_configuration(q).ok; };
  // A link rigid with the camera (wrist, gripper, camera) is where the pose puts
  // it in every solution, give or take the IK tolerances (none of these links
  // lies 1 m from the camera): when it comes closer to the scene than the padding
  // by more than they could move it, no other seed can pass, and the search ends
  // with the answer it would have reached after every seed.
  const double slack = goal.position_tolerance + 1.0 * goal.orientation_tolerance + 1e-3;
  goal.give_up = [&](const JointVector& q) {
    for (const auto& c : checker_->contacts(q))
      if (!c.self && c.distance < checker_options_.padding - slack && rigid_with_camera_.count(c.link)) return true;
    return false;
  };
  if (!model_->ik_camera(T_base_camera, arm_->joints(), goal).ok) return std::nullopt;
  auto r = arm_->plan_link_to(model_->camera_link(), T_base_camera);
  if (!r.ok) return std::nullopt;
  const JointVector goal_q = r.path.back();
  // A generator asks for the view it will request: move_camera runs this motion (planning is deterministic).
  camera_plan_cache_ = CachedCameraPlan{camera_plan_key(T_base_camera, map), std::move(r)};
  return goal_q;
}

SimRobotDriver::GraspPlanKey SimRobotDriver::camera_plan_key(const Pose& T_base_camera, const Map* map) const {
  return {T_base_camera, checker_->gripper_value(), scene_, map, map ? map->revision() : 0, arm_->joints(),
          swept_.size(), held_local_.has_value()};
}

namespace {
const char* kStopped = "refused: the arm is stopped after an unexpected contact (protective stop)";
}

bcse::MotionResult SimRobotDriver::execute(const robot::MotionResult& plan, bool gripper_may_touch_objects) {
  if (!plan.ok) return {false, plan.reason};
  sync_truth_scene();
  truth_->set_gripper_value(checker_->gripper_value());
  truth_->clear_allowed_contacts();
  if (gripper_may_touch_objects) {
    for (const auto& b : scene_->bodies)
      if (b.kind == world::BodyKind::Object)
        for (const auto& l : kGripperLinks) truth_->allow_contact(l, b.name);
  }
  const auto check = truth_->check_waypoints(plan.waypoints, motion_.path_resolution);
  if (check.ok || check.first_bad_index < 0) {
    const auto r = arm_->execute(plan);
    if (r.ok) remember_swept(r.path);
    return {r.ok, r.reason};
  }
  // The arm's collision detection: it runs up to the contact and stops there.
  const auto samples = truth_->samples(plan.waypoints, motion_.path_resolution);
  const auto bad = static_cast<size_t>(check.first_bad_index);
  const auto contacts = truth_->contacts(samples[bad]);
  if (bad > 0) {
    robot::MotionResult partial;
    partial.ok = true;
    partial.waypoints.assign(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(bad));
    if (partial.waypoints.size() == 1) partial.waypoints.push_back(partial.waypoints.front());
    if (const auto r = arm_->execute(partial); r.ok) remember_swept(r.path);
  }
  stopped_ = true;
  const std::string link = contacts.empty() ? std::string("the arm") : contacts.front().link;
  ground_truth_->set_collided(contacts.empty() ? std::string("unknown") : link + " with " + contacts.front().other);
  return {false,
          "stopped: unexpected contact at " + link + " after " + std::to_string(bad) + " of " +
              std::to_string(samples.size()) + " path samples (collision detection); the arm is stopped",
          true};
}

bcse::MotionResult SimRobotDriver::move_camera(const Pose& T_base_camera, const Map* map, Context& ctx) {
  if (stopped_) return {false, kStopped};
  if (const auto bad = bad_pose(T_base_camera)) return {false, "refused: " + *bad};
  use_planning_scene(map);
  apply_allowances();
  std::optional<robot::MotionResult> plan;
  if (camera_plan_cache_ && camera_plan_cache_->key == camera_plan_key(T_base_camera, map)) {
    plan = std::move(camera_plan_cache_->plan);  // reach_camera planned exactly this
    ++camera_plans_reused_;
  } else {
    plan = arm_->plan_camera_to(T_base_camera);
  }
  camera_plan_cache_.reset();
  const auto r = execute(*plan, false);
  if (!r.ok) ctx.log(LogLevel::Info, "move_camera " + r.reason);
  return r;
}

bcse::MotionResult SimRobotDriver::move_joints(const std::vector<JointVector>& path, const Map* map, Context& ctx) {
  if (stopped_) return {false, kStopped};
  use_planning_scene(map);
  apply_allowances();
  const auto r = execute(arm_->plan_along(path), false);
  if (!r.ok) ctx.log(LogLevel::Info, "move_joints " + r.reason);
  return r;
}

JointVector SimRobotDriver::joints(Context&) { return arm_->joints(); }

std::optional<SimRobotDriver::GraspPlan> SimRobotDriver::plan_grasp(const Grasp& g, const Map* map, std::string& reason) {
  const std::string& link = model_->grasp_link();
  checker_->set_gripper_value(model_->gripper_value_for_width(g.width));
  Pose T_pre = g.T_base_grasp;
  T_pre.translation() -= grasp_options_.approach_distance * g.T_base_grasp.linear().col(2);
  GraspPlan plan;
  use_planning_scene(map);
  apply_allowances();
  plan.pre = arm_->plan_link_to(link, T_pre);
  if (!plan.pre.ok) {
    reason = "pre-grasp " + plan.pre.reason;
    return std::nullopt;
  }
  // Approach and lift: the map's cells between the fingers are what is grasped
  // (and lifted with the gripper), not an obstacle; the rest of the map is.
  if (map) use_planning_scene(map, {between_fingers(g, *map)});
  plan.approach = arm_->plan_link_from(plan.pre.path.back(), link, g.T_base_grasp);
  if (!plan.approach.ok) {
    reason = "approach " + plan.approach.reason;
    return std::nullopt;
  }
  Pose T_lift = g.T_base_grasp;
  T_lift.translation().z() += grasp_options_.lift_height;
  plan.lift = arm_->plan_link_from(plan.approach.path.back(), link, T_lift);
  if (!plan.lift.ok) {
    reason = "lift " + plan.lift.reason;
    return std::nullopt;
  }
  return plan;
}

std::optional<SimRobotDriver::GraspPlan> SimRobotDriver::plan_either(const Grasp& requested, const Map* map, Grasp& g,
                                                                     std::string& first_reason, Context& ctx,
                                                                     std::vector<std::string>* logged) {
  // A parallel-jaw grasp turned half a turn about its approach is the same grasp.
  Grasp flipped = requested;
  flipped.T_base_grasp.linear() = requested.T_base_grasp.linear() * Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitZ()).toRotationMatrix();
  std::string reason;
  for (const Grasp& candidate : {requested, flipped}) {
    auto plan = plan_grasp(candidate, map, reason);
    if (plan) {
      g = candidate;
      return plan;
    }
    if (first_reason.empty()) first_reason = reason;
    const Vec3 t = candidate.T_base_grasp.translation(), a = candidate.T_base_grasp.linear().col(2),
               y = candidate.T_base_grasp.linear().col(1);
    std::ostringstream s;
    s.precision(3);
    s << "grasp at (" << t.x() << ", " << t.y() << ", " << t.z() << ") approach (" << a.x() << ", " << a.y() << ", "
      << a.z() << ") closing (" << y.x() << ", " << y.y() << ", " << y.z() << "): " << reason;
    ctx.log(LogLevel::Debug, s.str());
    if (logged) logged->push_back(s.str());
  }
  return std::nullopt;
}

SimRobotDriver::GraspPlanKey SimRobotDriver::grasp_plan_key(const Grasp& requested, const Map* map) const {
  return {requested.T_base_grasp, requested.width, scene_, map, map ? map->revision() : 0, arm_->joints(),
          swept_.size(), held_local_.has_value()};
}

namespace {
/// Why a grasp is refused before any planning: a non-finite or non-rigid pose,
/// an object already held, an opening the gripper does not have. Empty: none.
std::string grasp_refusal(const Grasp& g, bool holding, const robot::GripperSpec& gripper) {
  if (const auto bad = bad_pose(g.T_base_grasp)) return "refused: the grasp " + *bad;
  if (holding) return "refused: the gripper already holds an object";
  if (g.width > 0 && g.width <= gripper.max_opening) return {};
  return "refused: opening " + mm(g.width) + " mm is outside (0, " + mm(gripper.max_opening) + "] mm";
}
}  // namespace

bcse::MotionResult SimRobotDriver::check_grasp(const Grasp& requested, const Map* map, Context& ctx) {
  if (stopped_) return {false, kStopped};
  if (auto r = grasp_refusal(requested, held_local_.has_value(), gripper_); !r.empty()) return {false, r};
  const double gripper_value = checker_->gripper_value();
  Grasp g = requested;
  std::string reason;
  CachedGraspPlan found{grasp_plan_key(requested, map), {}, {}, {}};
  auto plan = plan_either(requested, map, g, reason, ctx, &found.log);
  checker_->set_gripper_value(gripper_value);  // a check leaves the arm's planning state as it was
  if (plan) {  // grasp() of this request in this state runs this plan
    found.planned = g;
    found.plan = std::move(*plan);
    grasp_plan_cache_ = std::move(found);
  }
  return {plan.has_value(), plan ? std::string() : reason};
}

GraspResult SimRobotDriver::grasp(const Grasp& requested, const Map* map, Context& ctx) {
  if (stopped_) return {false, false, kStopped};
  if (auto r = grasp_refusal(requested, held_local_.has_value(), gripper_); !r.empty()) return {false, false, r};
  // The whole grasp is planned before anything moves: pre-grasp, approach, lift.
  std::string first_reason;
  Grasp g = requested;
  std::optional<GraspPlan> plan;
  if (grasp_plan_cache_ && grasp_plan_cache_->key == grasp_plan_key(requested, map)) {
    // check_grasp planned exactly this (planning is deterministic): its motion, not a second planning.
    for (const auto& line : grasp_plan_cache_->log) ctx.log(LogLevel::Debug, line);
    g = grasp_plan_cache_->planned;
    plan = std::move(grasp_plan_cache_->plan);
    ++grasp_plans_reused_;
  } else {
    plan = plan_either(requested, map, g, first_reason, ctx);
  }
  grasp_plan_cache_.reset();  // the grasp changes the arm's state
  if (!plan) return {false, false, first_reason};
  checker_->set_gripper_value(model_->gripper_value_for_width(g.width));

  // Execute in the true world: each move is checked again by SafeArm against
  // the planning scene and stops at an unexpected contact. Pre-grasp in the
  // full map; approach and lift with the grasped cells left out, as planned.
  use_planning_scene(map);
  apply_allowances();
  if (const auto r = execute(plan->pre, false); !r.ok) return {r.collision, false, "pre-grasp " + r.reason, r.collision};
  if (map) use_planning_scene(map, {between_fingers(g, *map)});
  // The fingers may push objects while approaching: the grasp simulation handles that.
  if (const auto r = execute(plan->approach, true); !r.ok) return {true, false, "approach " + r.reason, r.collision};

  const std::vector<Pose> before = world_poses();
  Grasp at_arm = g;
  at_arm.T_base_grasp = model_->fk_grasp(arm_->joints());  // where the gripper really is
  // The lift runs first (the fingers may touch what they hold); a refused or
  // stopped lift leaves the fingers closed where they are and nothing rises.
  const auto lifted_move = execute(plan->lift, true);
  robot::GraspSimOptions o = grasp_options_;
  o.seed = static_cast<unsigned>(episode_.seed);
  o.lift = lifted_move.ok;
  const auto out = robot::simulate_grasp(physics_bodies(*scene_, before, held_), "", at_arm, gripper_, o);

  // The world takes the simulated outcome.
  for (const auto& [name, T] : out.final_poses) {
    const int i = scene_->find(name);
    if (i >= 0) world_->physics().set_pose(i, T);
  }
  std::string grasped;
  if (!out.lifted_body.empty()) {
    const int i = scene_->find(out.lifted_body);
    held_[static_cast<size_t>(i)] = true;
    world_->physics().hold(i);
    // From now on the held object moves with the gripper in both collision
    // models: as the robot knows it for planning, as it is for execution.
    const double opening = out.final_opening > 1e-3 ? out.final_opening : g.width;
    held_local_ = held_box(at_arm.T_base_grasp, opening, map);
    auto as_object = [](const OrientedBox3& b) {
      Pose P = Pose::Identity();
      P.linear() = b.rotation;
      P.translation() = b.center;
      return robot::CollisionObject{kHeldName, P, robot::CollisionShape::box(b.extents)};
    };
    checker_->attach(model_->grasp_link(), as_object(*held_local_), kGripperLinks);
    const Pose link_inv = model_->fk_grasp(arm_->joints()).inverse();
    OrientedBox3 truth = world::part_box(scene_->bodies[static_cast<size_t>(i)], -1, world_->pose(i));
    truth.center = link_inv * truth.center;
    truth.rotation = link_inv.linear() * truth.rotation;
    truth_->attach(model_->grasp_link(), as_object(truth), kGripperLinks);
    planning_key_.reset();
    // The part the fingers touch (physics parts are named body.part).
    grasped = scene_->bodies[static_cast<size_t>(i)].parts.size() > 1 && !out.held_part.empty() ? out.held_part
                                                                                                : out.lifted_body;
  }
  ground_truth_->set_grasped(grasped);
  ctx.log(LogLevel::Debug, "grasp simulation: " + out.reason);

  GraspResult r;
  r.executed = true;
  r.lifted = !out.lifted_body.empty();
  r.collision = lifted_move.collision;
  // The method learns what a real gripper would tell it, not the object's name.
  if (r.lifted) {
    r.reason = "an object is held and was lifted " + mm(out.lifted_height) +
               " mm (finger opening " + mm(out.final_opening) + " mm)";
  } else if (out.final_opening < 1e-3) {
    r.reason = "fingers closed on air: nothing between the fingers";
  } else {
    r.reason = "nothing held after the lift: the object slipped (finger opening " + mm(out.final_opening) + " mm)";
  }
  if (!lifted_move.ok) r.reason += "; the lift " + lifted_move.reason;
  return r;
}

}  // namespace bcse::robot_sim
