#include "oracle_reasoner.hpp"

#include <bcse/plugin.hpp>

static void register_stages(bcse::Registrar& r) { r.add<bcse::oracle::OracleReasoner>(bcse::oracle::OracleReasoner::spec()); }

BCSE_PLUGIN("bcse_reasoner_oracle", "0.1.0", register_stages)
