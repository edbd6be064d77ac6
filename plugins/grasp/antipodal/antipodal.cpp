#include "antipodal.hpp"

#include "search_map_clearance.hpp"

#include <bcse/robot/grasp_simulator.hpp>
#include <bcse/robot/map_obstacles.hpp>
#include <bcse/robot/robot_model.hpp>
#include <bcse/roles/robot_driver.hpp>
#include <bcse/robot/observation_pose.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

namespace bcse::grasp {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
// Fewer local surface points: nothing around p* was observed (the sampler needs 10).
constexpr std::size_t kMinLocalCloud = 10;

// Fibonacci sphere: evenly spread unit directions, deterministic.
std::vector<Vec3> sphere_directions(int n) {
  std::vector<Vec3> out;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - z * z);
    out.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return out;
}
}  // namespace

StageSpec Antipodal::spec() {
  return {
      .type = "grasp_generator.antipodal",
      .description = "antipodal parallel-jaw grasps on a fine local map around p* (friction cone, finger support, "
                     "collision under the shared policy, NMS over virtual views), associated with the target, the "
                     "first with a feasible motion as the plan; a target-centred refinement view or abstention",
      .params = {
          param_path("urdf", "", "robot URDF with the gripper's links; empty: the project's arm"),
          param_double("fine_voxel", 0.003, 0.001, 0.02, "voxel of the fine local map around p* (m)"),
          param_double("fine_size", 0.2, 0.05, 0.5, "side of the fine local map's cube (m)"),
          param_double("truncation", 0.012, 0.002, 0.1, "truncation of the fine local map (m)"),
          param_int("virtual_views", 6, 1, 32, "K virtual depth views around p* whose samples are pooled"),
          param_int("view_pixels", 64, 16, 512, "side of each virtual depth image (px)"),
          param_double("normal_radius", 0.01, 0.002, 0.05, "neighbourhood of PCL's normal estimation on the virtual views (m)"),
          param_double("target_radius", 0.03, 0.005, 0.2, "r: target surface within r of p* (m)"),
          param_double("friction_cone", 20.0, 1.0, 60.0, "half-angle of the friction cone (deg)"),
          param_int("seeds", 120, 1, 10000, "contact seeds per virtual view"),
          param_int("approaches", 8, 1, 36, "gripper orientations about each closing axis"),
          param_int("min_support", 6, 1, 1000, "observed target points under each finger"),
          param_double("finger_clearance", 0.015, 0.0, 0.05, "free opening beyond each contact (m)"),
          param_int("max_checks", 20, 1, 1000, "grasps checked for motion feasibility, in rank order"),
          param_int("min_target_points", 60, 1, 100000, "fewer target points: geometry incomplete"),
          param_double("max_unknown", 0.35, 0.0, 1.0, "larger unknown share around the target: geometry incomplete"),
          param_int("refinements", 2, 0, 8, "target-centred refinement views per episode (each counts as a view)"),
          param_double("refine_distance", 0.3, 0.1, 1.0, "camera distance of a refinement view from p* (m)"),
          param_double("rest_overhang", 0.03, -1.0, 0.2,
                       "objects rest on supports: unknown search-map space above observed free space blocks the "
                       "gripper only within this sideways of unknown space standing on a support (m); negative: all "
                       "unknown blocks (keep it equal to the driver's)"),
          param_double("planning_padding", 0.005, 0.0, 0.02,
                       "the driver's safety distance to the map (robot_driver.sim's scene_padding): grasps are opened "
                       "until fingers and palm clear the search map's cells by this on the approach (m; keep it equal "
                       "to the driver's)"),
          param_double("approach_distance", 0.08, 0.0, 0.3,
                       "the driver's pre-grasp offset back along the approach, swept clear of the search map (m; keep "
                       "it equal to the driver's)"),
          param_bool("picture", true, "write grasps_<n>.png per call: target surface, candidates by score, the plan"),
      },
  };
}

void Antipodal::configure(const Params& p, Context&) {
  const std::string urdf = p.get_string("urdf").empty() ? robot::default_robot_urdf() : p.get_string("urdf");
  const auto model = robot::RobotModel::load(urdf);
  const robot::GripperSpec g = robot::GripperSpec::from_model(*model);
  gripper_ = {g.palm_size, g.T_grasp_palm, g.finger_size, g.finger_centre_z, g.max_opening};
  fine_voxel_ = p.get_double("fine_voxel");
  fine_size_ = p.get_double("fine_size");
  truncation_ = p.get_double("truncation");
  options_.virtual_views = static_cast<int>(p.get_int("virtual_views"));
  options_.view_pixels = static_cast<int>(p.get_int("view_pixels"));
  options_.target_radius = p.get_double("target_radius");
  options_.normal_radius = p.get_double("normal_radius");
  options_.friction_cone_deg = p.get_double("friction_cone");
  options_.seeds = static_cast<int>(p.get_int("seeds"));
  options_.approaches = static_cast<int>(p.get_int("approaches"));
  options_.min_support = static_cast<int>(p.get_int("min_support"));
  options_.finger_clearance = p.get_double("finger_clearance");
  options_.crop_radius = std::min(0.5 * fine_size_, 0.12);
  max_checks_ = static_cast<int>(p.get_int("max_checks"));
  min_target_points_ = static_cast<int>(p.get_int("min_target_points"));
  max_unknown_ = p.get_double("max_unknown");
  max_refinements_ = static_cast<int>(p.get_int("refinements"));
  refine_distance_ = p.get_double("refine_distance");
  picture_ = p.get_bool("picture");
  rest_overhang_ = p.get_double("rest_overhang");
  planning_padding_ = p.get_double("planning_padding");
  approach_distance_ = p.get_double("approach_distance");
}

void Antipodal::reset(const EpisodeSpec&, Context& ctx) {
  fine_.reset();
  frames_.clear();
  refinements_ = calls_ = 0;
  seed_ = ctx.seed();
  last_ = {};
}

double Antipodal::unknown_around(const LocalGeometry& geo, const Vec3& p, double support) const {
  int n = 0, unknown = 0;
  const double radius = options_.target_radius + 0.02;
  for (const Vec3& d : sphere_directions(96)) {
    const Vec3 q = p + radius * d;
    if (q.z() < support + 0.01) continue;
    ++n;
    if (geo.state(q) == Cell::Unknown && geo.policy.workspace.contains(q)) ++unknown;
  }
  return n ? double(unknown) / n : 1.0;
}

std::optional<ViewCandidate> Antipodal::refinement_view(const LocalGeometry& geo, const Vec3& p, double support,
                                                        Context& ctx) const {
  RobotDriver* robot = ctx.robot();
  if (!robot) return std::nullopt;
  // Unknown points of the shell around the target: a view scores the ones it
  // would see, its line of sight to them clear of every observed surface (the
  // target itself, a front board, a roof); unknown space on the way is seen through.
  std::vector<Vec3> unknown_points;
  const double radius = options_.target_radius + 0.02;
  for (const Vec3& d : sphere_directions(96)) {
    const Vec3 q = p + radius * d;
    if (q.z() >= support + 0.01 && geo.state(q) == Cell::Unknown) unknown_points.push_back(q);
  }
  const double voxel = geo.map.voxel_size();
  struct Option {
    ViewCandidate view;
    int order;
  };
  std::vector<Option> options;
  int order = 0;
  // Farther views keep the wrist above the mapped volume, where unknown space does not block it.
  for (const double dist : {refine_distance_, refine_distance_ + 0.1, refine_distance_ + 0.2})
  for (const double el : {75.0, 60.0, 40.0})  // ties go to views from above (into cups, past handles)
    for (int a = 0; a < (el == 90.0 ? 1 : 12); ++a, ++order) {
      const double az = 2 * std::numbers::pi * a / 12;
      const Vec3 dir(std::cos(el * kDeg) * std::cos(az), std::cos(el * kDeg) * std::sin(az), std::sin(el * kDeg));
      const Vec3 eye = p + dist * dir;
      // Occupied space cannot hold the camera; the arm's path is the driver's check.
      if (geo.state(eye) == Cell::Occupied) continue;
      // A view already taken shows nothing new (its unknown points stay unknown behind what it saw).
      if (std::any_of(frames_.begin(), frames_.end(),
                      [&](const RgbdFrame& f) { return (f.T_base_camera.translation() - eye).norm() < 0.03; }))
        continue;
      ViewCandidate v;
      v.T_base_camera = robot::camera_look_at(eye, p);
      for (const Vec3& q : unknown_points) {
        const Vec3 ray = q - eye;
        const double len = ray.norm();
        const Map::Ray r = geo.map.cast(eye, ray / len, len);
        if (!r.hit || *r.hit > len - voxel) v.score += 1;
      }
      if (v.score > 0) options.push_back({v, order});
    }
  std::stable_sort(options.begin(), options.end(),
                   [](const Option& a, const Option& b) { return a.view.score > b.view.score; });
  int tried = 0;
  for (Option& o : options) {
    ++tried;
    if (auto q = robot->reach_camera(o.view.T_base_camera, &geo.map, ctx)) {
      o.view.joints = *q;
      const Vec3 eye = o.view.T_base_camera.translation();
      std::ostringstream at;
      at.precision(3);
      at << "grasp_generator.antipodal: refinement view " << tried << " of " << options.size() << " at (" << eye.x()
         << ", " << eye.y() << ", " << eye.z() << ") sees " << o.view.score << " of " << unknown_points.size()
         << " unknown points around p*";
      ctx.log(LogLevel::Debug, at.str());
      return o.view;
    }
  }
  ctx.log(LogLevel::Info, "grasp_generator.antipodal: none of " + std::to_string(tried) +
                              " target-centred views is reachable");
  return std::nullopt;
}

GraspProposal Antipodal::generate(const GraspRequest& req, Context& ctx) {
  ++calls_;
  const Vec3& p = req.target;
  // The fine local map around p*, fused from every view this episode has handed in.
  if (req.frame) {
    const bool seen = std::any_of(frames_.begin(), frames_.end(), [&](const RgbdFrame& f) {
      return f.stamp == req.frame->stamp && f.T_base_camera.isApprox(req.frame->T_base_camera);
    });
    if (!seen) frames_.push_back(*req.frame);
  }
  if (!frames_.empty() && (!fine_ || (fine_->lattice().box().center - p).norm() > 0.25 * fine_size_)) {
    fine_ = std::make_unique<FineMap>(p, fine_size_, fine_voxel_, truncation_);
    for (const RgbdFrame& f : frames_) fine_->integrate(f);
  } else if (fine_ && req.frame && fine_->frames() < int(frames_.size())) {
    fine_->integrate(frames_.back());
  }

  LocalGeometry geo{req.map, fine_.get(), CollisionPolicy{req.map.bounds(), false}};
  const VoxelGrid grid = req.map.grid();
  if (rest_overhang_ >= 0) {  // the driver's rule (robot_driver.sim's rest_overhang): the same cells block
    geo.rest_lattice = grid.lattice;
    geo.resting = resting_unknown(grid, rest_overhang_);
  }
  // The search map's cells as the driver plans the approach against them.
  const SearchMapClearance search =
      SearchMapClearance::of(grid, geo.policy, geo.resting, planning_padding_, approach_distance_);
  geo.search = &search;
  const bool may_refine = req.may_refine && refinements_ < max_refinements_;
  const std::uint64_t seed = seed_ ^ (0x9E37ull * calls_);
  // Incomplete geometry with a refinement view to come: the grasps would be
  // sampled on surface the next view changes, so only the surface is found.
  const auto incomplete = [&](const SampleResult& r) {
    return int(r.target.size()) < min_target_points_ || unknown_around(geo, p, r.support_height) > max_unknown_;
  };
  last_ = sample_grasps(geo, p, req.box, gripper_, options_, seed, [&](const SampleResult& r) {
    return may_refine && ctx.robot() && incomplete(r);
  });
  const SampleResult& s = last_;

  GraspProposal out;
  for (const Candidate& c : s.ranked) out.grasps.push_back(c.grasp);
  const double unknown = unknown_around(geo, p, s.support_height);
  out.complete = int(s.target.size()) >= min_target_points_ && unknown <= max_unknown_;
  std::ostringstream why;

  std::string no_refine;
  const auto try_refine = [&](const std::string& because) {
    if (!may_refine) {
      no_refine = req.may_refine ? "; refinement views used up" : "; view budget spent";
      return false;
    }
    if (auto v = refinement_view(geo, p, s.support_height, ctx)) {
      out.refine = *v;
      ++refinements_;
      out.reason = "refinement view requested: " + because;
      return true;
    }
    no_refine = ctx.robot() ? "; no target-centred view is reachable" : "; no robot driver for a refinement view";
    return false;
  };

  if (s.target.empty()) {
    const std::string mm = std::to_string(int(std::lround(options_.target_radius * 1000)));
    // Surface around p* but none on it: the target was seen too little (a thin
    // handle whose depth the sensor lost at its edges), so a closer view may
    // show it; with nothing observed around p* at all it is unobserved.
    if (s.cloud.size() >= kMinLocalCloud &&
        try_refine("no observed target surface within " + mm + " mm of p* (" + std::to_string(s.cloud.size()) +
                   " surface points around it)")) {
      picture(out, p, ctx);
      return out;
    }
    out.reason = "abstain: no observed surface within " + mm + " mm of p* (the target is unobserved)" +
                 (s.cloud.size() >= kMinLocalCloud ? no_refine : std::string());
    picture(out, p, ctx);
    return out;
  }
  std::ostringstream geometry;
  geometry << s.target.size() << " target points, " << std::lround(unknown * 100) << "% unknown around the target";
  if (!out.complete && try_refine("incomplete target geometry (" + geometry.str() + ")")) {
    picture(out, p, ctx);
    return out;
  }
  if (s.surface_only) {  // no refinement view after all: the grasps on what was seen
    last_ = sample_grasps(geo, p, req.box, gripper_, options_, seed);
    for (const Candidate& c : s.ranked) out.grasps.push_back(c.grasp);
  }

  RobotDriver* robot = ctx.robot();
  std::string first_refusal;
  int checked = 0;
  if (robot) {
    // Each grasp as ranked, then its twin turned a half turn about the approach:
    // the same finger contacts with the wrist (camera, link6) on the other side,
    // which is what a tight opening decides. The sampler's suppression keeps one.
    const Mat3 half_turn = Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitZ()).toRotationMatrix();
    for (const Grasp& g : out.grasps) {
      if (checked++ >= max_checks_) break;
      Grasp twin = g;
      twin.T_base_grasp.linear() = g.T_base_grasp.linear() * half_turn;
      for (const Grasp* h : std::array<const Grasp*, 2>{&g, &twin}) {
        const MotionResult r = robot->check_grasp(*h, &req.map, ctx);
        if (r.ok) {
          out.plan = *h;
          break;
        }
        if (first_refusal.empty()) first_refusal = r.reason;
      }
      if (out.plan) break;
    }
  }
  if (out.plan) {
    out.reason = "grasp " + std::to_string(checked) + " of " + std::to_string(out.grasps.size()) + " is feasible (" +
                 geometry.str() + ")";
    const Vec3 t = out.plan->T_base_grasp.translation(), a = out.plan->T_base_grasp.linear().col(2),
               y = out.plan->T_base_grasp.linear().col(1);
    std::ostringstream at;
    at.precision(3);
    at << "grasp_generator.antipodal: the plan at (" << t.x() << ", " << t.y() << ", " << t.z() << ") approach ("
       << a.x() << ", " << a.y() << ", " << a.z() << ") closing (" << y.x() << ", " << y.y() << ", " << y.z()
       << ") opening " << std::lround(out.plan->width * 1000) << " mm, score " << out.plan->score;
    ctx.log(LogLevel::Debug, at.str());
  } else if (out.grasps.empty()) {
    why << "no collision-free grasp on the target surface (" << geometry.str() << "; " << s.seeds << " seeds, "
        << s.pairs << " antipodal pairs, " << s.one_sided << " seeds with an axis to an unobserved far side; poses "
        << "rejected: " << s.rejected_neighbour << " neighbour between the fingers, " << s.rejected_support
        << " too little target under a finger, " << s.rejected_faces
        << " straight-down grasps meeting faces outside the friction cone, " << s.rejected_collision << " fingers or palm in the map:";
    for (const auto& [what, n] : s.blocked_by) why << " " << n << " " << what;
    why << ")";
    if (!try_refine(why.str())) out.reason = "abstain: " + why.str() + no_refine;
  } else if (!robot) {
    out.reason = "abstain: no robot driver to check the grasps' motion";
  } else {
    why << "none of the first " << std::min<int>(max_checks_, int(out.grasps.size())) << " of " << out.grasps.size()
        << " grasps has a feasible motion (first: " << first_refusal << ")";
    if (!try_refine(why.str())) out.reason = "abstain: " + why.str() + no_refine;
  }
  ctx.log(LogLevel::Info, "grasp_generator.antipodal: " + out.reason);
  picture(out, p, ctx);
  return out;
}

}  // namespace bcse::grasp
