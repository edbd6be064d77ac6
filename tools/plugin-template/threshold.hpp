// An example stage: is a count above a threshold?
#pragma once

#include <bcse/plugin.hpp>

namespace my_plugin {

class Threshold : public bcse::Stage {
 public:
  static bcse::StageSpec spec();
  void configure(const bcse::Params& params, bcse::Context& ctx) override;
  void run(std::string_view op, bcse::Io& io, bcse::Context& ctx) override;

 private:
  std::int64_t threshold_ = 0;
};

}  // namespace my_plugin
