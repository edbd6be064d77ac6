#include "belief_topdown.hpp"

static void register_stages(bcse::Registrar& r) { r.add<bcse::viz::BeliefTopdown>(bcse::viz::BeliefTopdown::spec()); }

BCSE_PLUGIN("bcse_viz_belief_topdown", "0.1.0", register_stages)
