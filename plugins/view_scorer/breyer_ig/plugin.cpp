#include "breyer_ig.hpp"

static void register_stages(bcse::Registrar& r) { r.add<bcse::views::BreyerIg>(bcse::views::BreyerIg::spec()); }

BCSE_PLUGIN("bcse_view_scorer_breyer_ig", "0.1.0", register_stages)
