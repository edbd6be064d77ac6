#include "stages.hpp"

namespace bcse::std_stages {

StageSpec Chance::spec() {
  return {"std.chance", "generic", "a seeded coin that comes up true with probability p",
          {param_double("p", 0.5, 0.0, 1.0, "probability of true")},
          {{"draw", "draw once", {out_port("hit", "bool", "the outcome")}}}};
}
void Chance::configure(const Params& params, Context&) { p_ = params.get_double("p"); }
void Chance::reset(const EpisodeSpec&, Context& ctx) { rng_.seed(ctx.seed()); }
void Chance::run(std::string_view, Io& io, Context&) {
  // Uniform from the raw 64-bit draw: std::uniform_real_distribution is not
  // specified bit-exactly across standard libraries.
  const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
  io.out("hit", u < p_);
}

StageSpec Counter::spec() {
  return {"std.counter", "generic", "counts its calls within an episode",
          {param_int("limit", 1, 1, {}, "count at which 'done' becomes true")},
          {{"next", "count one more", {out_port("count", "int", "calls so far, this one included"),
                                       out_port("done", "bool", "count >= limit")}}}};
}
void Counter::configure(const Params& params, Context&) { limit_ = params.get_int("limit"); }
void Counter::reset(const EpisodeSpec&, Context&) { count_ = 0; }
void Counter::run(std::string_view, Io& io, Context&) {
  ++count_;
  io.out("count", count_);
  io.out("done", count_ >= limit_);
}

}  // namespace bcse::std_stages

namespace bcse::std_stages {

StageSpec Flag::spec() {
  return {"std.flag", "generic", "a bool constant",
          {param_bool("value", false, "the constant")},
          {{"get", "the constant", {out_port("value", "bool", "the constant")}}}};
}
void Flag::configure(const Params& params, Context&) { value_ = params.get_bool("value"); }
void Flag::run(std::string_view, Io& io, Context&) { io.out("value", value_); }

}  // namespace bcse::std_stages

namespace bcse::std_stages {

StageSpec Text::spec() {
  return {"std.text", "generic", "a string constant",
          {param_string("text", "", {}, "the constant")},
          {{"get", "the constant", {out_port("value", "string", "the constant")}}}};
}
void Text::configure(const Params& params, Context&) { text_ = params.get_string("text"); }
void Text::run(std::string_view, Io& io, Context&) { io.out("value", text_); }

}  // namespace bcse::std_stages
