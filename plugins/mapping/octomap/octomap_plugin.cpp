// The plugin entry of mapping.octomap.
#include "octomap_map.hpp"

namespace bcse::mapping {

static void register_stages(Registrar& r) { r.add<OctomapBackend>(OctomapBackend::spec()); }

}  // namespace bcse::mapping

BCSE_PLUGIN("bcse_mapping_octomap", "0.1.0", bcse::mapping::register_stages)
