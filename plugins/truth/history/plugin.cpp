#include "truth_history.hpp"

static void register_stages(bcse::Registrar& r) {
  r.add<bcse::truth::EventTrack>(bcse::truth::EventTrack::spec());
  r.add<bcse::truth::TargetBox>(bcse::truth::TargetBox::spec());
  r.add<bcse::truth::TargetBox>(bcse::truth::TargetBox::evaluation_spec());
}

BCSE_PLUGIN("bcse_truth_history", "0.1.0", register_stages)
