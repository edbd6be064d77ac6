// The bench's tables, plots and HTML page, from plan.json and episodes.jsonl.
#pragma once

#include "experiment.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace bcse::bench {

/// Wilson score interval (95%: z = 1.96) of k successes in n trials.
struct Interval {
  double lo = 0, hi = 0;
};
Interval wilson(int k, int n, double z = 1.959963984540054);

/// Which episodes the tables count, by a method stage's use of ground truth.
enum class GroundTruthFilter { All, None, Only };

struct ReportOptions {
  GroundTruthFilter filter = GroundTruthFilter::All;
  std::string plot_script;  ///< python script drawing the plots; empty: no plots
};

/// Writes summary.csv, summary.md, plot_data.json, the plots (through
/// python3 and matplotlib, when there) and index.html into `dir`. Returns
/// summary.md's text.
std::string write_report(const Plan& plan, const std::filesystem::path& dir, const ReportOptions& opt);

/// The plot script next to the binary (installed) or in the source tree; empty if neither.
std::string default_plot_script();

}  // namespace bcse::bench
