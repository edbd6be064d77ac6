#include "sim_driver.hpp"

#include "scene_conversion.hpp"

#include <bcse/robot/observation_pose.hpp>

#include <algorithm>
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
      .description = "6-DoF arm with parallel gripper and wrist D435i in the simulated world: collision-checked "
                     "IK and joint paths against the world's true geometry, Bullet grasp execution",
      .params = {
          param_path("scene", "", "scene file or folder of scene files; empty: the built-in default scene"),
          param_path("urdf", "", "robot URDF; empty: the project's arm (robot/models/bcse_arm.urdf)"),
          param_list("home", {0.0, -0.6, 1.6, -1.0, 1.5708, 0.0}, "IK seed for the scene's observation pose"),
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
      },
  };
}

void SimRobotDriver::configure(const Params& p, Context& ctx) {
  default_scene_ = p.get_string("scene").empty() ? std::string(BCSE_DEFAULT_SCENE) : p.get_string("scene");
  const std::string urdf = p.get_string("urdf").empty() ? robot::default_robot_urdf() : p.get_string("urdf");
  model_ = robot::RobotModel::load(urdf);
  if (model_->camera_link().empty()) throw std::runtime_error("URDF '" + urdf + "' has no camera_color_optical_frame");
  gripper_ = robot::GripperSpec::from_model(*model_);
  home_ = p.get_list("home");
  if (home_.size() != model_->dof()) throw std::runtime_error("param home needs " + std::to_string(model_->dof()) + " values");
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
  checker_ = std::make_shared<robot::CollisionChecker>(model_, checker_options_);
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

void SimRobotDriver::sync_checker_scene() {
  checker_->set_scene(collision_scene(*scene_, world_poses(), held_));
}

void SimRobotDriver::reset(const EpisodeSpec& episode, Context& ctx) {
  episode_ = episode;
  const std::string file = episode.scene.empty() ? default_scene_ : episode.scene;
  scene_ = std::make_shared<world::Scene>(world::load_scene(file));
  if (episode_.query.empty() && !scene_->queries.empty()) episode_.query = scene_->queries.front().id;
  world_ = std::make_unique<world::World>(*scene_);  // settles the scene; renders the history from its pose
  const JointVector q_obs = observation_configuration(file);
  held_.assign(scene_->bodies.size(), false);
  clock_ = 0;
  frames_rendered_ = 0;
  checker_->clear_allowed_contacts();
  checker_->set_gripper_value(model_->gripper_open_value());
  sync_checker_scene();
  arm_ = std::make_unique<robot::SafeArm>(model_, checker_, q_obs, nullptr, motion_);

  // The history video: the arm holds the observation pose while the person acts.
  world::HistoryOptions h;
  h.speed = history_speed_;
  h.render.seed = episode.seed;
  h.render.depth_noise = render_noise_;
  h.render.depth_holes = render_noise_;
  auto played = std::make_shared<world::History>(world_->play_history(h));
  const Pose T_cam = model_->fk_camera(q_obs);
  for (auto& f : played->video.frames) {  // the camera pose the arm really holds
    auto frame = std::make_shared<RgbdFrame>(*f);
    frame->T_base_camera = T_cam;
    f = std::move(frame);
  }
  history_ = played;
  clock_ = history_->video.frames.empty() ? 0.0 : history_->video.frames.back()->stamp;
  truth_ = std::make_unique<SimGroundTruth>(scene_, history_, episode_.query);
  sync_checker_scene();  // objects moved during the history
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
  truth_->add_observation(f.stamp, std::move(r.instance), std::move(r.part));
  return f;
}

std::optional<JointVector> SimRobotDriver::reach_camera(const Pose& T_base_camera, Context&) {
  const auto r = arm_->plan_link_to(model_->camera_link(), T_base_camera);
  if (!r.ok) return std::nullopt;
  return r.path.back();
}

bcse::MotionResult SimRobotDriver::move_camera(const Pose& T_base_camera, Context& ctx) {
  const auto r = arm_->move_camera_to(T_base_camera);
  if (!r.ok) ctx.log(LogLevel::Info, "move_camera " + r.reason);
  return {r.ok, r.reason};
}

bcse::MotionResult SimRobotDriver::move_joints(const std::vector<JointVector>& path, Context& ctx) {
  const auto r = arm_->move_along(path);
  if (!r.ok) ctx.log(LogLevel::Info, "move_joints " + r.reason);
  return {r.ok, r.reason};
}

JointVector SimRobotDriver::joints(Context&) { return arm_->joints(); }

std::optional<SimRobotDriver::GraspPlan> SimRobotDriver::plan_grasp(const Grasp& g, std::string& reason) {
  const std::string& link = model_->grasp_link();
  checker_->clear_allowed_contacts();
  checker_->set_gripper_value(model_->gripper_value_for_width(g.width));
  Pose T_pre = g.T_base_grasp;
  T_pre.translation() -= grasp_options_.approach_distance * g.T_base_grasp.linear().col(2);
  GraspPlan plan;
  plan.pre = arm_->plan_link_to(link, T_pre);
  if (!plan.pre.ok) {
    reason = "pre-grasp " + plan.pre.reason;
    return std::nullopt;
  }
  plan.approach = arm_->plan_link_from(plan.pre.path.back(), link, g.T_base_grasp);
  if (!plan.approach.ok) {
    reason = "approach " + plan.approach.reason;
    return std::nullopt;
  }
  Pose T_lift = g.T_base_grasp;
  T_lift.translation().z() += grasp_options_.lift_height;
  allow_holding();  // while lifting, the gripper touches what it holds
  plan.lift = arm_->plan_link_from(plan.approach.path.back(), link, T_lift);
  checker_->clear_allowed_contacts();
  if (!plan.lift.ok) {
    reason = "lift " + plan.lift.reason;
    return std::nullopt;
  }
  return plan;
}

void SimRobotDriver::allow_holding() {
  for (size_t i = 0; i < scene_->bodies.size(); ++i) {
    if (scene_->bodies[i].kind != world::BodyKind::Object) continue;
    for (const auto& l : kGripperLinks) checker_->allow_contact(l, scene_->bodies[i].name);
  }
}

GraspResult SimRobotDriver::grasp(const Grasp& requested, Context& ctx) {
  if (!(requested.width > 0) || requested.width > gripper_.max_opening) {
    return {false, false,
            "refused: opening " + mm(requested.width) + " mm is outside (0, " + mm(gripper_.max_opening) + "] mm"};
  }
  // The whole grasp is planned before anything moves: pre-grasp, approach, lift.
  // A parallel-jaw grasp turned half a turn about its approach is the same grasp.
  Grasp flipped = requested;
  flipped.T_base_grasp.linear() = requested.T_base_grasp.linear() * Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitZ()).toRotationMatrix();
  std::string reason, first_reason;
  std::optional<GraspPlan> plan;
  Grasp g = requested;
  for (const Grasp& candidate : {requested, flipped}) {
    plan = plan_grasp(candidate, reason);
    if (plan) {
      g = candidate;
      break;
    }
    if (first_reason.empty()) first_reason = reason;
    const Vec3 t = candidate.T_base_grasp.translation(), a = candidate.T_base_grasp.linear().col(2),
               y = candidate.T_base_grasp.linear().col(1);
    std::ostringstream s;
    s.precision(3);
    s << "grasp at (" << t.x() << ", " << t.y() << ", " << t.z() << ") approach (" << a.x() << ", " << a.y() << ", "
      << a.z() << ") closing (" << y.x() << ", " << y.y() << ", " << y.z() << "): " << reason;
    ctx.log(LogLevel::Debug, s.str());
  }
  if (!plan) return {false, false, first_reason};
  checker_->set_gripper_value(model_->gripper_value_for_width(g.width));

  // Execute: every move is checked again by SafeArm.
  if (const auto r = arm_->execute(plan->pre); !r.ok) return {false, false, "pre-grasp " + r.reason};
  if (const auto r = arm_->execute(plan->approach); !r.ok) return {true, false, "approach " + r.reason};

  const std::vector<Pose> before = world_poses();
  Grasp at_arm = g;
  at_arm.T_base_grasp = model_->fk_grasp(arm_->joints());  // where the gripper really is
  allow_holding();
  const auto lifted_move = arm_->execute(plan->lift);
  checker_->clear_allowed_contacts();
  robot::GraspSimOptions o = grasp_options_;
  o.seed = static_cast<unsigned>(episode_.seed);
  o.lift = lifted_move.ok;  // a refused lift leaves the fingers closed where they are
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
    // The part the fingers touch (physics parts are named body.part).
    grasped = scene_->bodies[static_cast<size_t>(i)].parts.size() > 1 && !out.held_part.empty() ? out.held_part
                                                                                                : out.lifted_body;
  }
  truth_->set_grasped(grasped);
  sync_checker_scene();
  ctx.log(LogLevel::Debug, "grasp simulation: " + out.reason);

  GraspResult r;
  r.executed = true;
  r.lifted = !out.lifted_body.empty();
  // The method learns what a real gripper would tell it, not the object's name.
  if (r.lifted) {
    r.reason = "an object is held and was lifted " + mm(out.lifted_height) +
               " mm (finger opening " + mm(out.final_opening) + " mm)";
  } else if (out.final_opening < 1e-3) {
    r.reason = "fingers closed on air: nothing between the fingers";
  } else {
    r.reason = "nothing held after the lift: the object slipped (finger opening " + mm(out.final_opening) + " mm)";
  }
  if (!lifted_move.ok) r.reason += "; the lift was refused: " + lifted_move.reason;
  return r;
}

}  // namespace bcse::robot_sim
