// Role interfaces as ops with ports: the bridge between typed C++ methods and the
// name-and-type dataflow of pipeline programs.
#include "bcse/roles/belief.hpp"
#include "bcse/roles/grasp_generator.hpp"
#include "bcse/roles/mapping.hpp"
#include "bcse/roles/reasoner.hpp"
#include "bcse/roles/robot_driver.hpp"
#include "bcse/roles/tracker.hpp"
#include "bcse/roles/views.hpp"

#include <algorithm>
#include <stdexcept>

namespace bcse {
namespace {
[[noreturn]] void unknown_op(const char* role, std::string_view op) {
  throw std::logic_error(std::string(role) + " has no op '" + std::string(op) + "'");
}
}  // namespace

// ---- reasoner
std::vector<OpSpec> Reasoner::role_ops() {
  return {
      {"record", "video -> time-ordered event record",
       {in_port("video", "Video", "event-history video"), out_port("events", "EventRecord", "events e_i")}},
      {"select", "events + instruction -> target and cue",
       {in_port("events", "EventRecord", "event record"), in_port("instruction", "string", "the instruction"),
        out_port("target", "string", "appearance description of the target"),
        out_port("cue", "string", "event description that distinguishes it")}},
      {"locate", "video + cue -> box in the frame",
       {in_port("video", "Video", "event-history video"), in_port("cue", "string", "distinguishing cue"),
        in_port("frame", "RgbdFrame", "frame to locate in"), out_port("box", "Box2D", "box (full image if none)"),
        out_port("found", "bool", "whether a usable box was found")}},
      {"point", "target + frame (+ box) -> action pixel or NOT_VISIBLE",
       {in_port("target", "string", "target description"), in_port("frame", "RgbdFrame", "frame to point in"),
        in_port("box", "Box2D", "crop to point in", true), out_port("pixel", "Pixel", "action pixel"),
        out_port("visible", "bool", "false for NOT_VISIBLE")}},
      {"verify", "appearance check of a pixel against the target",
       {in_port("target", "string", "target description"), in_port("frame", "RgbdFrame", "frame"),
        in_port("pixel", "Pixel", "candidate pixel"), out_port("match", "bool", "whether it shows the target")}},
  };
}

void Reasoner::run(std::string_view op, Io& io, Context& ctx) {
  if (op == "record") {
    io.out("events", record(io.in<Video>("video"), ctx));
  } else if (op == "select") {
    Selection s = select(io.in<EventRecord>("events"), io.in<std::string>("instruction"), ctx);
    io.out("target", s.target);
    io.out("cue", s.cue);
  } else if (op == "locate") {
    const auto& frame = io.in<RgbdFrame>("frame");
    auto box = locate(io.in<Video>("video"), io.in<std::string>("cue"), frame, ctx);
    io.out("found", box.has_value());
    io.out("box", box.value_or(Box2D{0, 0, double(frame.intrinsics.width), double(frame.intrinsics.height)}));
  } else if (op == "point") {
    auto px = point(io.in<std::string>("target"), io.in<RgbdFrame>("frame"), io.in_opt<Box2D>("box"), ctx);
    io.out("visible", px.has_value());
    io.out("pixel", px.value_or(Pixel{}));
  } else if (op == "verify") {
    io.out("match", verify(io.in<std::string>("target"), io.in<RgbdFrame>("frame"), io.in<Pixel>("pixel"), ctx));
  } else {
    unknown_op(role, op);
  }
}

// ---- tracker
std::vector<OpSpec> Tracker::role_ops() {
  return {{"track", "track query pixels through the video",
           {in_port("video", "Video", "video"), in_port("query_frame", "int", "frame index of the queries"),
            in_port("queries", "PixelList", "query pixels"), out_port("tracks", "PixelTracks", "tracks")}}};
}
void Tracker::run(std::string_view op, Io& io, Context& ctx) {
  if (op != "track") unknown_op(role, op);
  io.out("tracks", track(io.in<Video>("video"), io.in<std::int64_t>("query_frame"), io.in<PixelList>("queries"), ctx));
}

// ---- mapping
std::vector<OpSpec> MappingBackend::role_ops() {
  return {{"create", "a new map from a first frame",
           {in_port("frame", "RgbdFrame", "first frame"),
            in_port("exclude", "MaskImage", "pixels to drop where nonzero (the robot's own links)", true),
            out_port("map", "Map", "the map M_0")}},
          {"integrate", "integrate a frame into the map (in place) if it is a new keyframe",
           {in_port("map", "Map", "the map"), in_port("frame", "RgbdFrame", "frame to integrate"),
            in_port("exclude", "MaskImage", "pixels to drop where nonzero (the robot's own links)", true),
            out_port("keyframe", "bool", "whether the frame was taken as a keyframe and integrated")}}};
}
void MappingBackend::run(std::string_view op, Io& io, Context& ctx) {
  if (op == "create") {
    io.output("map", Value::share<Map>(create(io.in<RgbdFrame>("frame"), io.in_opt<MaskImage>("exclude"), ctx)));
  } else if (op == "integrate") {
    const bool taken = integrate(io.input("map") ? io.input("map")->mut<Map>() : throw std::logic_error("no map"),
                                 io.in<RgbdFrame>("frame"), io.in_opt<MaskImage>("exclude"), ctx);
    io.out("keyframe", taken);
  } else {
    unknown_op(role, op);
  }
}

// ---- belief
std::vector<OpSpec> BeliefModel::role_ops() {
  return {{"init", "b_0 from the map and the event track",
           {in_port("map", "Map", "map M_0"), in_port("track", "Track3D", "event track P (uniform b_0 if unbound)", true),
            out_port("belief", "Belief", "b_0")}},
          {"update", "b_{t+1} from a new frame (in place)",
           {in_port("belief", "Belief", "b_t"), in_port("map", "Map", "map after integration"),
            in_port("frame", "RgbdFrame", "new frame"), in_port("missed", "bool", "Point returned NOT_VISIBLE")}}};
}
void BeliefModel::run(std::string_view op, Io& io, Context& ctx) {
  if (op == "init") {
    const Track3D* track = io.in_opt<Track3D>("track");
    io.output("belief", Value::share(std::make_shared<Belief>(
                            init(io.in<Map>("map"), track ? *track : Track3D{}, ctx))));
  } else if (op == "update") {
    update(io.input("belief") ? io.input("belief")->mut<Belief>() : throw std::logic_error("no belief"),
           io.in<Map>("map"), io.in<RgbdFrame>("frame"), io.in<bool>("missed"), ctx);
  } else {
    unknown_op(role, op);
  }
}

// ---- views
namespace {
ViewRequest view_request(Io& io, bool with_camera) {
  return ViewRequest{io.in<Map>("map"), io.in_opt<Belief>("belief"), io.in_opt<OrientedBox3>("box"),
                     with_camera ? &io.in<RgbdFrame>("frame") : nullptr};
}
}  // namespace

std::vector<OpSpec> ViewGenerator::role_ops() {
  return {{"generate", "feasible candidate views",
           {in_port("map", "Map", "map"), in_port("belief", "Belief", "b_t (belief-guided generators)", true),
            in_port("box", "OrientedBox3", "target box (box-centred generators)", true),
            out_port("views", "ViewList", "feasible candidates"),
            out_port("none", "bool", "true when no feasible view exists")}}};
}
void ViewGenerator::run(std::string_view op, Io& io, Context& ctx) {
  if (op != "generate") unknown_op(role, op);
  ViewList views = generate(view_request(io, false), ctx);
  io.out("none", views.empty());
  io.out("views", std::move(views));
}

std::vector<OpSpec> ViewScorer::role_ops() {
  return {{"score", "score candidates, best first",
           {in_port("views", "ViewList", "candidates"), in_port("map", "Map", "map"),
            in_port("belief", "Belief", "b_t (belief scorers)", true),
            in_port("box", "OrientedBox3", "target box (box scorers)", true),
            in_port("frame", "RgbdFrame", "a frame of the camera that takes the views (its intrinsics)"),
            out_port("ranked", "ViewList", "candidates, best first"),
            out_port("best", "ViewCandidate", "the best candidate"),
            out_port("best_score", "double", "the best candidate's score (0 when none)"),
            out_port("any", "bool", "whether any candidate exists"),
            out_port("none", "bool", "true when no candidate exists")}}};
}
void ViewScorer::run(std::string_view op, Io& io, Context& ctx) {
  if (op != "score") unknown_op(role, op);
  ViewList views = io.in<ViewList>("views");
  score(views, view_request(io, true), ctx);
  // Stable sort keeps generation order among equal scores: deterministic.
  std::stable_sort(views.begin(), views.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  io.out("any", !views.empty());
  io.out("none", views.empty());
  io.out("best_score", views.empty() ? 0.0 : views.front().score);
  io.out("best", views.empty() ? ViewCandidate{} : views.front());
  io.out("ranked", std::move(views));
}

// ---- grasps
std::vector<OpSpec> GraspGenerator::role_ops() {
  return {{"generate", "grasps associated with the target, checked for a feasible motion (nothing moves)",
           {in_port("map", "Map", "map"), in_port("target", "Point3", "action point p*"),
            in_port("box", "OrientedBox3", "target box: association inside it (the Breyer baseline)", true),
            in_port("frame", "RgbdFrame", "the latest view (for a fine local map around p*)", true),
            in_port("may_refine", "bool", "whether a refinement view may be requested (unbound: true)", true),
            out_port("grasps", "GraspList", "grasps associated with the target, best first"),
            out_port("plan", "GraspList", "the first feasible grasp alone (empty when none): what robot.grasp executes"),
            out_port("feasible", "bool", "a feasible grasp was found"),
            out_port("refine", "bool", "a target-centred refinement view is requested"),
            out_port("view", "ViewCandidate", "the refinement view (meaningful when refine)"),
            out_port("complete", "bool", "target geometry is complete enough"),
            out_port("reason", "string", "why there is no plan (abstention) or why a view is requested")}}};
}
void GraspGenerator::run(std::string_view op, Io& io, Context& ctx) {
  if (op != "generate") unknown_op(role, op);
  const bool* may_refine = io.in_opt<bool>("may_refine");
  const GraspRequest request{io.in<Map>("map"), io.in<Vec3>("target"), io.in_opt<OrientedBox3>("box"),
                             io.in_opt<RgbdFrame>("frame"), may_refine ? *may_refine : true};
  GraspProposal p = generate(request, ctx);
  if (p.plan && p.refine) throw std::logic_error("grasp generator returned both a plan and a refinement view");
  io.out("feasible", p.plan.has_value());
  io.out("plan", p.plan ? GraspList{*p.plan} : GraspList{});
  io.out("refine", p.refine.has_value());
  io.out("view", p.refine.value_or(ViewCandidate{}));
  io.out("complete", p.complete);
  io.out("reason", std::move(p.reason));
  io.out("grasps", std::move(p.grasps));
}

// ---- robot driver
namespace {
PortSpec map_port() {
  return in_port("map", "Map", "map the arm must keep clear of (unbound: the arm and the table only)", true);
}
PortSpec collision_port() {
  return out_port("collision", "bool", "the motion stopped at an unexpected contact (the arm is stopped)");
}
}  // namespace

MotionResult RobotDriver::check_grasp(const Grasp&, const Map*, Context&) {
  return {false, "refused: this robot driver offers no grasp planning check"};
}

std::vector<OpSpec> RobotDriver::role_ops() {
  return {
      {"history", "the event-history video and the initial observation (its last frame)",
       {out_port("video", "Video", "history video"), out_port("initial", "RgbdFrame", "initial observation")}},
      {"observe", "an observation from the current camera pose", {out_port("frame", "RgbdFrame", "observation")}},
      {"reach_camera", "whether the wrist camera can reach a view (a check; nothing moves)",
       {in_port("view", "ViewCandidate", "target view"), map_port(),
        out_port("reachable", "bool", "reachable on a collision-free path"),
        out_port("joints", "JointVector", "the configuration (empty when not reachable)")}},
      {"move_camera", "move the wrist camera to a view (refused if unsafe)",
       {in_port("view", "ViewCandidate", "target view"), map_port(),
        out_port("moved", "bool", "whether the arm reached the view"),
        out_port("reason", "string", "why it did not"), collision_port()}},
      {"grasp", "execute the first feasible grasp: approach, close, lift, hold",
       {in_port("grasps", "GraspList", "grasps, best first"), map_port(),
        out_port("lifted", "bool", "an object held and lifted"), out_port("reason", "string", "what happened"),
        collision_port()}},
  };
}
void RobotDriver::run(std::string_view op, Io& io, Context& ctx) {
  const Map* map = io.in_opt<Map>("map");
  if (op == "history") {
    Video v = history(ctx);
    if (v.frames.empty()) throw std::runtime_error("driver returned an empty history video");
    io.out("initial", *v.frames.back());
    io.out("video", std::move(v));
  } else if (op == "observe") {
    io.out("frame", observe(ctx));
  } else if (op == "reach_camera") {
    auto q = reach_camera(io.in<ViewCandidate>("view").T_base_camera, map, ctx);
    io.out("reachable", q.has_value());
    io.out("joints", q.value_or(JointVector{}));
  } else if (op == "move_camera") {
    MotionResult r = move_camera(io.in<ViewCandidate>("view").T_base_camera, map, ctx);
    io.out("moved", r.ok);
    io.out("reason", r.reason);
    io.out("collision", r.collision);
  } else if (op == "grasp") {
    const auto& grasps = io.in<GraspList>("grasps");
    // Refused grasps (infeasible) fall through to the next; the first executed one counts.
    GraspResult r{false, false, "no grasp candidates"};
    for (const Grasp& g : grasps) {
      r = grasp(g, map, ctx);
      if (r.executed || r.collision) break;
    }
    io.out("lifted", r.lifted);
    io.out("reason", r.reason);
    io.out("collision", r.collision);
  } else {
    unknown_op(role, op);
  }
}

}  // namespace bcse
