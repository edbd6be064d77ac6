// The paper's localization metric: the action point p* lies in the target's
// annotated 3D oriented box (base frame). Reads ground truth, so episodes that
// use it are marked as such.
#pragma once

#include <bcse/plugin.hpp>

namespace bcse::metric {

class Localization : public Stage {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  void run(std::string_view op, Io& io, Context& ctx) override;

 private:
  double margin_ = 0;
};

}  // namespace bcse::metric
