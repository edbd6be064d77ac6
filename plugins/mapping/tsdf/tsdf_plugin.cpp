// The plugin entry of mapping.tsdf (apart, so tests can link the map without it).
#include "tsdf_map.hpp"

namespace bcse::mapping {

static void register_stages(Registrar& r) { r.add<TsdfBackend>(TsdfBackend::spec()); }

}  // namespace bcse::mapping

BCSE_PLUGIN("bcse_mapping_tsdf", "0.1.0", bcse::mapping::register_stages)
