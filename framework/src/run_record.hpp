// Run records: run.json (everything, with timings) and results.json (the
// deterministic part: same seed, same bytes).
#pragma once

#include "bcse/framework/scheduler.hpp"

namespace bcse {

std::string results_json(const Pipeline& p, const RunOptions& opt, const RunSummary& s);
void write_run_record(const Pipeline& p, const Registry& registry, const RunOptions& opt, const RunSummary& s);

}  // namespace bcse
