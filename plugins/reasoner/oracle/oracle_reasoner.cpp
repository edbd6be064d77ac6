#include "oracle_reasoner.hpp"

#include <bcse/ground_truth.hpp>

#include <cmath>
#include <limits>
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

}  // namespace

StageSpec OracleReasoner::spec() {
  return {.type = "reasoner.oracle",
          .description = "simulation-only reasoner reading ground truth through an error model (miss rate, pixel noise)",
          .params = {param_double("miss_rate", 0.0, 0.0, 1.0, "probability that Point misses a visible target"),
                     param_double("pixel_noise", 0.0, 0.0, 50.0, "standard deviation of the pointed pixel, pixels"),
                     param_int("min_pixels", 20, 1, 100000, "fewest visible target pixels that count as visible"),
                     param_int("box_margin", 8, 0, 200, "pixels added around the located box")}};
}

void OracleReasoner::configure(const Params& p, Context&) {
  miss_rate_ = p.get_double("miss_rate");
  pixel_noise_ = p.get_double("pixel_noise");
  min_pixels_ = static_cast<int>(p.get_int("min_pixels"));
  box_margin_ = static_cast<int>(p.get_int("box_margin"));
}

void OracleReasoner::reset(const EpisodeSpec&, Context& ctx) { rng_.seed(ctx.seed()); }

// From raw 64-bit draws: the standard distributions are not bit-exact across libraries.
double OracleReasoner::uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
double OracleReasoner::normal() {
  const double u1 = std::max(uniform(), std::numeric_limits<double>::min()), u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

EventRecord OracleReasoner::record(const Video&, Context& ctx) { return truth(ctx).events(); }

Selection OracleReasoner::select(const EventRecord& events, const std::string&, Context& ctx) {
  const std::string target = truth(ctx).target();
  const std::string object = object_of(target);
  std::string cue;
  for (const Event& e : events)
    if (e.object == object || e.other == object) {
      cue = e.action + " " + e.object + (e.other.empty() ? "" : " " + e.other);
      break;
    }
  return {target, cue.empty() ? "no event involves " + object : cue};
}

std::optional<Box2D> OracleReasoner::locate(const Video&, const std::string&, const RgbdFrame& frame, Context& ctx) {
  const GroundTruth& gt = truth(ctx);
  const std::string object = object_of(gt.target());
  auto mask = gt.instance_mask(frame.stamp);
  if (!mask) throw std::runtime_error("no ground-truth masks for the frame at t=" + std::to_string(frame.stamp) + " s");
  const int id = gt.mask_id(object);
  int x0 = mask->width, y0 = mask->height, x1 = -1, y1 = -1, n = 0;
  for (int y = 0; y < mask->height; ++y)
    for (int x = 0; x < mask->width; ++x)
      if (mask->at(x, y) == id) {
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y), ++n;
      }
  if (n < min_pixels_) return std::nullopt;
  return Box2D{double(std::max(0, x0 - box_margin_)), double(std::max(0, y0 - box_margin_)),
               double(std::min(mask->width, x1 + 1 + box_margin_)), double(std::min(mask->height, y1 + 1 + box_margin_))};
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
  if (n < min_pixels_) return std::nullopt;
  if (uniform() < miss_rate_) return std::nullopt;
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
  if (pixel_noise_ > 0) {
    px.u = std::clamp(px.u + pixel_noise_ * normal(), 0.0, mask.width - 1.0);
    px.v = std::clamp(px.v + pixel_noise_ * normal(), 0.0, mask.height - 1.0);
  }
  return px;
}

bool OracleReasoner::verify(const std::string& target, const RgbdFrame& frame, const Pixel& pixel, Context& ctx) {
  const GroundTruth& gt = truth(ctx);
  const MaskImage mask = target_mask(gt, target, frame);
  const int x = static_cast<int>(pixel.u), y = static_cast<int>(pixel.v);
  if (x < 0 || y < 0 || x >= mask.width || y >= mask.height) return false;
  return mask.at(x, y) == gt.mask_id(target);
}

}  // namespace bcse::oracle
