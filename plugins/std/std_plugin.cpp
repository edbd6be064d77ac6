#include "stages.hpp"

namespace bcse::std_stages {

void register_stages(Registrar& r) {
  r.add<Lift>(Lift::spec());
  r.add<Chance>(Chance::spec());
  r.add<Counter>(Counter::spec());
  r.add<Flag>(Flag::spec());
  r.add<Text>(Text::spec());
}

}  // namespace bcse::std_stages

BCSE_PLUGIN("bcse_std", "0.1.0", bcse::std_stages::register_stages)
