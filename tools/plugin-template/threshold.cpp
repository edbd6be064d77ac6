#include "threshold.hpp"

namespace my_plugin {

bcse::StageSpec Threshold::spec() {
  using namespace bcse;
  return {.type = "my.threshold",
          .description = "true when the count is above the threshold",
          .params = {param_int("threshold", 2, {}, {}, "the threshold")},
          .ops = {{"check", "compare x with the threshold",
                   {in_port("x", "int", "the count"), out_port("above", "bool", "x > threshold")}}}};
}

void Threshold::configure(const bcse::Params& params, bcse::Context&) { threshold_ = params.get_int("threshold"); }

void Threshold::run(std::string_view, bcse::Io& io, bcse::Context&) { io.out("above", io.in<std::int64_t>("x") > threshold_); }

static void register_stages(bcse::Registrar& r) { r.add<Threshold>(Threshold::spec()); }

}  // namespace my_plugin

BCSE_PLUGIN("my_plugin", "0.1.0", my_plugin::register_stages)
