#include "antipodal.hpp"

namespace bcse::grasp {
static void register_stages(Registrar& r) { r.add<Antipodal>(Antipodal::spec()); }
}  // namespace bcse::grasp

BCSE_PLUGIN("bcse_grasp_antipodal", "0.1.0", bcse::grasp::register_stages)
