#include "spherical.hpp"

static void register_stages(bcse::Registrar& r) {
  r.add<bcse::views::BeliefGuided>(bcse::views::BeliefGuided::spec());
  r.add<bcse::views::TargetSphere>(bcse::views::TargetSphere::spec());
}

BCSE_PLUGIN("bcse_view_generator_spherical", "0.1.0", register_stages)
