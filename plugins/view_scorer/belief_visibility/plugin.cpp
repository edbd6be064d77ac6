#include "belief_visibility.hpp"

static void register_stages(bcse::Registrar& r) { r.add<bcse::views::BeliefVisibility>(bcse::views::BeliefVisibility::spec()); }

BCSE_PLUGIN("bcse_view_scorer_belief_visibility", "0.1.0", register_stages)
