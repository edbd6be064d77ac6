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
std::vector<OpSpec> ViewGenerator::role_ops() {
  return {{"generate", "feasible candidate views",
           {in_port("belief", "Belief", "b_t"), in_port("map", "Map", "map"),
            out_port("views", "ViewList", "feasible candidates")}}};
}
void ViewGenerator::run(std::string_view op, Io& io, Context& ctx) {
  if (op != "generate") unknown_op(role, op);
  io.out("views", generate(io.in<Belief>("belief"), io.in<Map>("map"), ctx));
}

std::vector<OpSpec> ViewScorer::role_ops() {
  return {{"score", "score candidates, best first",
           {in_port("views", "ViewList", "candidates"), in_port("belief", "Belief", "b_t"),
            in_port("map", "Map", "map"), out_port("ranked", "ViewList", "candidates, best first"),
            out_port("best", "ViewCandidate", "the best candidate"),
            out_port("any", "bool", "whether any candidate exists")}}};
}
void ViewScorer::run(std::string_view op, Io& io, Context& ctx) {
  if (op != "score") unknown_op(role, op);
  ViewList views = io.in<ViewList>("views");
  score(views, io.in<Belief>("belief"), io.in<Map>("map"), ctx);
  // Stable sort keeps generation order among equal scores: deterministic.
  std::stable_sort(views.begin(), views.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  io.out("any", !views.empty());
  io.out("best", views.empty() ? ViewCandidate{} : views.front());
  io.out("ranked", std::move(views));
}

// ---- grasps
std::vector<OpSpec> GraspGenerator::role_ops() {
  return {{"generate", "grasps associated with the target",
           {in_port("map", "Map", "map"), in_port("target", "Point3", "action point p*"),
            out_port("grasps", "GraspList", "grasps, best first"),
            out_port("complete", "bool", "target geometry is complete enough")}}};
}
void GraspGenerator::run(std::string_view op, Io& io, Context& ctx) {
  if (op != "generate") unknown_op(role, op);
  GraspProposal p = generate(io.in<Map>("map"), io.in<Vec3>("target"), ctx);
  io.out("complete", p.complete);
  io.out("grasps", std::move(p.grasps));
}

// ---- robot driver
std::vector<OpSpec> RobotDriver::role_ops() {
  return {
      {"history", "the event-history video and the initial observation (its last frame)",
       {out_port("video", "Video", "history video"), out_port("initial", "RgbdFrame", "initial observation")}},
      {"observe", "an observation from the current camera pose", {out_port("frame", "RgbdFrame", "observation")}},
      {"move_camera", "move the wrist camera to a view (refused if unsafe)",
       {in_port("view", "ViewCandidate", "target view"), out_port("moved", "bool", "whether the arm moved"),
        out_port("reason", "string", "why it did not")}},
      {"grasp", "execute the first feasible grasp: approach, close, lift, hold",
       {in_port("grasps", "GraspList", "grasps, best first"), out_port("lifted", "bool", "target held and lifted"),
        out_port("reason", "string", "what happened")}},
  };
}
void RobotDriver::run(std::string_view op, Io& io, Context& ctx) {
  if (op == "history") {
    Video v = history(ctx);
    if (v.frames.empty()) throw std::runtime_error("driver returned an empty history video");
    io.out("initial", *v.frames.back());
    io.out("video", std::move(v));
  } else if (op == "observe") {
    io.out("frame", observe(ctx));
  } else if (op == "move_camera") {
    MotionResult r = move_camera(io.in<ViewCandidate>("view").T_base_camera, ctx);
    io.out("moved", r.ok);
    io.out("reason", r.reason);
  } else if (op == "grasp") {
    const auto& grasps = io.in<GraspList>("grasps");
    // Refused grasps (infeasible) fall through to the next; the first executed one counts.
    GraspResult r{false, false, "no grasp candidates"};
    for (const Grasp& g : grasps) {
      r = grasp(g, ctx);
      if (r.executed) break;
    }
    io.out("lifted", r.lifted);
    io.out("reason", r.reason);
  } else {
    unknown_op(role, op);
  }
}

}  // namespace bcse
