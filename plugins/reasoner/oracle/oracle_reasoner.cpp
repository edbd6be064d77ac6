#include "oracle_reasoner.hpp"

#include "instruction.hpp"

#include <bcse/ground_truth.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

namespace bcse::oracle {

namespace {

const GroundTruth& truth(Context& ctx) {
  const GroundTruth* gt = ctx.ground_truth();
  if (!gt)
    throw std::runtime_error("reasoner.oracle reads simulation ground truth, and this episode's driver has none; "
                             "use a learned reasoner on real or replayed data");
  return *gt;
}

// The target's mask in a frame: part masks for "object.part", instance masks otherwise.
MaskImage target_mask(const GroundTruth& gt, const std::string& target, const RgbdFrame& frame) {
  const bool part = target.find('.') != std::string::npos;
  auto mask = part ? gt.part_mask(frame.stamp) : gt.instance_mask(frame.stamp);
  if (!mask) throw std::runtime_error("no ground-truth masks for the frame at t=" + std::to_string(frame.stamp) + " s");
  return std::move(*mask);
}

std::string object_of(const std::string& target) { return target.substr(0, target.find('.')); }

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string t; in >> t;) w.push_back(t);
  return w;
}

// Select's cue names the referred object after "->"; a cue from elsewhere is searched for any
// word that names a scene object.
std::string cue_object(const std::string& cue, const GroundTruth& gt) {
  const auto arrow = cue.find("->");
  if (arrow != std::string::npos) {
    const auto w = words(cue.substr(arrow + 2));
    if (!w.empty() && gt.mask_id(object_of(w.front())) != 0) return object_of(w.front());
  }
  for (const auto& w : words(cue))
    if (gt.mask_id(object_of(w)) != 0) return object_of(w);
  throw std::runtime_error("reasoner.oracle: the cue '" + cue + "' names no object of the scene");
}

}  // namespace

StageSpec OracleReasoner::spec() {
  auto rate = [](const char* name, double def, const char* what) { return param_double(name, def, 0.0, 1.0, what); };
  return {.type = "reasoner.oracle",
          .description = "simulation-only reasoner reading ground truth through a seeded error model in every stage "
                         "(record, select, locate, point, verify); perfect: true turns the errors off",
          .params = {param_bool("perfect", false, "turn every error below off (exact answers from ground truth)"),
                     rate("record_drop_rate", 0.03, "probability that Record leaves out an event"),
                     rate("record_swap_rate", 0.03, "probability that Record swaps the order of two neighbouring events"),
                     rate("select_error_rate", 0.05, "probability that Select picks another object of the record"),
                     rate("locate_miss_rate", 0.05, "probability that Locate finds no box for a visible object"),
                     param_double("box_jitter", 0.1, 0.0, 1.0, "standard deviation of each box edge, as a share of the box size"),
                     param_int("box_margin", 8, 0, 200, "pixels added around the located box"),
                     rate("miss_rate", 0.05, "probability that Point reports a visible target as not visible"),
                     param_double("pixel_noise", 2.0, 0.0, 50.0, "standard deviation of the pointed pixel, pixels"),
                     param_int("min_pixels", 100, 1, 100000,
                               "fewest visible target pixels that count as visible (100: about 1 cm^2 at 0.5 m)"),
                     rate("verify_false_reject_rate", 0.05, "probability that the appearance check rejects the target"),
                     rate("verify_false_accept_rate", 0.05, "probability that it accepts something else")}};
}

void OracleReasoner::configure(const Params& p, Context&) {
  min_pixels_ = static_cast<int>(p.get_int("min_pixels"));
  box_margin_ = static_cast<int>(p.get_int("box_margin"));
  if (p.get_bool("perfect")) {
    err_ = {};
    return;
  }
  err_.record_drop = p.get_double("record_drop_rate");
  err_.record_swap = p.get_double("record_swap_rate");
  err_.select_wrong = p.get_double("select_error_rate");
  err_.locate_miss = p.get_double("locate_miss_rate");
  err_.box_jitter = p.get_double("box_jitter");
  err_.point_miss = p.get_double("miss_rate");
  err_.pixel_noise = p.get_double("pixel_noise");
  err_.verify_false_reject = p.get_double("verify_false_reject_rate");
  err_.verify_false_accept = p.get_double("verify_false_accept_rate");
}

void OracleReasoner::reset(const EpisodeSpec&, Context& ctx) { rng_.seed(ctx.seed()); }

// From raw 64-bit draws: the standard distributions are not bit-exact across libraries.
double OracleReasoner::uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
double OracleReasoner::normal() {
  const double u1 = std::max(uniform(), std::numeric_limits<double>::min()), u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

EventRecord OracleReasoner::record(const Video&, Context& ctx) {
  EventRecord out;
  for (const Event& e : truth(ctx).events())
    if (!chance(err_.record_drop)) out.push_back(e);
  // A swap exchanges two events' places and keeps the times in order: the record then says the
  // later one happened first.
  for (std::size_t i = 0; i + 1 < out.size(); ++i)
    if (chance(err_.record_swap)) {
      std::swap(out[i].action, out[i + 1].action);
      std::swap(out[i].object, out[i + 1].object);
      std::swap(out[i].other, out[i + 1].other);
      ++i;  // the same event is not carried further along
    }
  return out;
}

Selection OracleReasoner::select(const EventRecord& events, const std::string& instruction, Context& ctx) {
  const GroundTruth& gt = truth(ctx);
  auto has_part = [&](const std::string& name) { return gt.mask_id(name) != 0; };
  const auto ref = resolve_instruction(instruction, events, has_part);
  if (!ref)
    throw std::runtime_error("reasoner.oracle: no event of the record (" + std::to_string(events.size()) +
                             " events) matches the instruction '" + instruction + "'");
  std::string target = ref->target;
  const Event* cue_event = &events[static_cast<std::size_t>(ref->event)];
  if (chance(err_.select_wrong)) {
    // Another object of the record, preferably one of the same kind (the distractor).
    const std::string right = object_of(target);
    const std::string kind = right.substr(right.rfind('_') + 1);
    std::set<std::string> same, any;
    for (const Event& e : events)
      for (const auto* n : {&e.object, &e.other})
        if (!n->empty() && *n != right && gt.mask_id(*n) != 0) {
          any.insert(*n);
          if (n->substr(n->rfind('_') + 1) == kind) same.insert(*n);
        }
    const auto& pool = same.empty() ? any : same;
    if (!pool.empty()) {
      auto it = pool.begin();
      std::advance(it, static_cast<long>(uniform() * static_cast<double>(pool.size())) % static_cast<long>(pool.size()));
      const auto dot = target.find('.');
      const std::string part = dot == std::string::npos ? "" : target.substr(dot);
      target = !part.empty() && has_part(*it + part) ? *it + part : *it;
      for (const Event& e : events)
        if (e.object == *it || e.other == *it) {
          cue_event = &e;
          break;
        }
    }
  }
  return {target, describe(*cue_event) + " -> " + target};
}

std::optional<Box2D> OracleReasoner::locate(const Video&, const std::string& cue, const RgbdFrame& frame, Context& ctx) {
  const GroundTruth& gt = truth(ctx);
  const std::string object = cue_object(cue, gt);
  auto mask = gt.instance_mask(frame.stamp);
  if (!mask) throw std::runtime_error("no ground-truth masks for the frame at t=" + std::to_string(frame.stamp) + " s");
  const int id = gt.mask_id(object);
  int x0 = mask->width, y0 = mask->height, x1 = -1, y1 = -1, n = 0;
  for (int y = 0; y < mask->height; ++y)
    for (int x = 0; x < mask->width; ++x)
      if (mask->at(x, y) == id) {
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y), ++n;
      }
  if (n < min_pixels_ || chance(err_.locate_miss)) return std::nullopt;
  double b[4] = {double(x0 - box_margin_), double(y0 - box_margin_), double(x1 + 1 + box_margin_), double(y1 + 1 + box_margin_)};
  if (err_.box_jitter > 0) {
    const double w = b[2] - b[0], h = b[3] - b[1];
    for (int k = 0; k < 4; ++k) b[k] += err_.box_jitter * (k % 2 ? h : w) * normal();
  }
  const double W = mask->width, H = mask->height;
  Box2D box{std::clamp(std::min(b[0], b[2]), 0.0, W), std::clamp(std::min(b[1], b[3]), 0.0, H),
            std::clamp(std::max(b[0], b[2]), 0.0, W), std::clamp(std::max(b[1], b[3]), 0.0, H)};
  if (box.x1 - box.x0 < 1 || box.y1 - box.y0 < 1) return std::nullopt;  // jittered out of the image
  return box;
}

std::optional<Pixel> OracleReasoner::point(const std::string& target, const RgbdFrame& frame, const Box2D* box,
                                           Context& ctx) {
  const GroundTruth& gt = truth(ctx);
  const MaskImage mask = target_mask(gt, target, frame);
  const int id = gt.mask_id(target);
  if (id == 0) throw std::runtime_error("the scene has no object or part named '" + target + "'");
  const int bx0 = box ? std::max(0, int(box->x0)) : 0, by0 = box ? std::max(0, int(box->y0)) : 0;
  const int bx1 = box ? std::min(mask.width, int(std::ceil(box->x1))) : mask.width;
  const int by1 = box ? std::min(mask.height, int(std::ceil(box->y1))) : mask.height;
  double sx = 0, sy = 0;
  int n = 0;
  for (int y = by0; y < by1; ++y)
    for (int x = bx0; x < bx1; ++x)
      if (mask.at(x, y) == id) sx += x, sy += y, ++n;
  if (n < min_pixels_ || chance(err_.point_miss)) return std::nullopt;
  // The target pixel nearest to the centroid: on the target even when it is concave (a handle).
  const double cx = sx / n, cy = sy / n;
  double best = std::numeric_limits<double>::max();
  Pixel px;
  for (int y = by0; y < by1; ++y)
    for (int x = bx0; x < bx1; ++x)
      if (mask.at(x, y) == id) {
        const double d = (x - cx) * (x - cx) + (y - cy) * (y - cy);
        if (d < best) best = d, px = {x + 0.5, y + 0.5};
      }
  if (err_.pixel_noise > 0) {
    px.u = std::clamp(px.u + err_.pixel_noise * normal(), 0.0, mask.width - 1.0);
    px.v = std::clamp(px.v + err_.pixel_noise * normal(), 0.0, mask.height - 1.0);
  }
  return px;
}

bool OracleReasoner::verify(const std::string& target, const RgbdFrame& frame, const Pixel& pixel, Context& ctx) {
  const GroundTruth& gt = truth(ctx);
  const MaskImage mask = target_mask(gt, target, frame);
  const int x = static_cast<int>(pixel.u), y = static_cast<int>(pixel.v);
  const bool on = x >= 0 && y >= 0 && x < mask.width && y < mask.height && mask.at(x, y) == gt.mask_id(target);
  return on ? !chance(err_.verify_false_reject) : chance(err_.verify_false_accept);
}

}  // namespace bcse::oracle
