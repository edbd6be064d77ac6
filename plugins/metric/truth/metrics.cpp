#include "metrics.hpp"

#include <bcse/ground_truth.hpp>
#include <bcse/roles/belief.hpp>

#include <stdexcept>

namespace bcse::metric {

StageSpec Localization::spec() {
  return {.type = "metric.localization",
          .description = "whether the action point lies in the target's annotated 3D box",
          .params = {param_double("margin", 0.0, 0.0, 0.2, "metres added to each side of the box")},
          .ops = {{"check", "score one action point",
                   {in_port("point", "Point3", "action point p* in the base frame"),
                    in_port("valid", "bool", "whether a point was found at all"),
                    out_port("inside", "bool", "valid and inside the box"),
                    out_port("distance", "double", "distance from the box centre, metres (-1 when not valid)")}}}};
}

void Localization::configure(const Params& p, Context&) { margin_ = p.get_double("margin"); }

void Localization::run(std::string_view, Io& io, Context& ctx) {
  const GroundTruth* gt = ctx.ground_truth();
  if (!gt) throw std::runtime_error("metric.localization needs the episode's ground truth (a simulated scene)");
  OrientedBox3 box = gt->target_box();
  box.extents.array() += 2 * margin_;
  const Vec3& p = io.in<Vec3>("point");
  const bool valid = io.in<bool>("valid");
  io.out("inside", valid && box.contains(p));
  io.out("distance", valid ? (p - box.center).norm() : -1.0);
}

StageSpec GraspSuccess::spec() {
  return {.type = "metric.grasp",
          .description = "whether the lifted object is the target (its requested part, for a part target)",
          .params = {},
          .ops = {{"check", "score the episode's grasp",
                   {in_port("lifted", "bool", "the driver held and lifted something"),
                    in_port("reason", "string", "the driver's account of the grasp", true),
                    out_port("success", "bool", "the target was lifted"),
                    out_port("grasped", "string", "what was lifted (\"object\" or \"object.part\"), empty if nothing"),
                    out_port("collided", "string",
                             "what an unexpected contact of the arm hit this episode (\"link5 with wall\"), empty if nothing"),
                    out_port("cause", "string",
                             "what a failure means for the user: what was lifted instead of the target, else `reason`")}}}};
}

bool GraspSuccess::matches(const std::string& target, const std::string& grasped) {
  if (grasped.empty()) return false;
  const auto obj = [](const std::string& s) { return s.substr(0, s.find('.')); };
  if (obj(target) != obj(grasped)) return false;
  return target.find('.') == std::string::npos || target == grasped;
}

void GraspSuccess::run(std::string_view, Io& io, Context& ctx) {
  const GroundTruth* gt = ctx.ground_truth();
  if (!gt) throw std::runtime_error("metric.grasp needs the episode's ground truth (a simulated scene)");
  const std::string grasped = io.in<bool>("lifted") ? gt->grasped() : std::string();
  const bool success = matches(gt->target(), grasped);
  const std::string* reason = io.in_opt<std::string>("reason");
  io.out("success", success);
  io.out("grasped", grasped);
  io.out("collided", gt->collided());
  // The driver only knows something rose; the metric knows what.
  io.out("cause", !success && !grasped.empty() ? "lifted " + grasped + ", not the target " + gt->target()
                                              : reason ? *reason : std::string());
}

StageSpec BeliefMass::spec() {
  return {.type = "metric.belief_mass",
          .description = "belief mass inside the target's true box, and whether it rose at every step of the episode",
          .params = {},
          .ops = {{"track", "measure b_t after b_0 or an update",
                   {in_port("belief", "Belief", "b_t"),
                    out_port("mass", "double", "mass of b_t inside the target's true box"),
                    out_port("rising", "bool",
                             "every call this episode after the first found more mass than the call before it")}}}};
}

void BeliefMass::reset(const EpisodeSpec&, Context&) {
  last_ = -1;
  rising_ = true;
}

void BeliefMass::run(std::string_view, Io& io, Context& ctx) {
  const GroundTruth* gt = ctx.ground_truth();
  if (!gt) throw std::runtime_error("metric.belief_mass needs the episode's ground truth (a simulated scene)");
  const double mass = io.in<Belief>("belief").mass_in(gt->target_box());
  if (last_ >= 0 && !(mass > last_)) rising_ = false;
  last_ = mass;
  io.out("mass", mass);
  io.out("rising", rising_);
}

static void register_stages(Registrar& r) {
  r.add<Localization>(Localization::spec());
  r.add<GraspSuccess>(GraspSuccess::spec());
  r.add<BeliefMass>(BeliefMass::spec());
}

}  // namespace bcse::metric

BCSE_PLUGIN("bcse_metric", "0.1.0", bcse::metric::register_stages)
