#include "lk_tracker.hpp"

#include <bcse/plugin.hpp>

static void register_stages(bcse::Registrar& r) { r.add<bcse::tracker_lk::LkTracker>(bcse::tracker_lk::LkTracker::spec()); }

BCSE_PLUGIN("bcse_tracker_lk", "1.0.0", register_stages)
