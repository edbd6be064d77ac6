#include "oracle_tracker.hpp"

#include <bcse/plugin.hpp>

static void register_stages(bcse::Registrar& r) {
  r.add<bcse::tracker_oracle::OracleTracker>(bcse::tracker_oracle::OracleTracker::spec());
}

BCSE_PLUGIN("bcse_tracker_oracle", "1.0.0", register_stages)
