// Runs a bench plan: each episode in its own `bcse run` process, J at a time.
#pragma once

#include "experiment.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace bcse::bench {

/// How to start bcse itself for one episode (fork + exec).
struct Self {
  std::string exe;                  ///< /proc/self/exe
  std::vector<std::string> global;  ///< --plugin-path ... and --log-level before the subcommand
  /// Per pipeline file (absolute): the libraries its stages come from, given to its episodes as
  /// `run --plugin-file`; a pipeline without an entry loads every plugin.
  std::map<std::string, std::vector<std::string>> plugin_files;
};

/// A pipeline file as plans and Self::plugin_files key it: absolute, normalised.
std::string pipeline_key(const std::filesystem::path& file);

/// Lists every episode of the experiment (one `bcse run --list-episodes` per
/// driver configuration and scene argument) and expands trials. Throws
/// std::runtime_error naming the pipeline and scene that could not be listed.
Plan make_plan(const Experiment& e, const std::vector<Pipeline>& pipelines, const Self& self);

struct RunSettings {
  std::filesystem::path out;
  int jobs = 1;
  int shard = 1, shards = 1;  ///< run plan episodes with index % shards == shard - 1
  bool resume = false;
  double timeout = 600;  ///< seconds per episode
};

/// Runs the shard's episodes not yet in out/episodes.jsonl, appending one line
/// each as they finish, then rewrites episodes.jsonl and timings.jsonl in plan
/// order. Returns the number of episodes run now. Throws std::runtime_error for
/// a folder that holds another bench.
int run_plan(const Plan& plan, const RunSettings& s, const Self& self);

/// The plan's episodes of one shard (1-based), in plan order.
std::vector<size_t> shard_indices(const Plan& plan, int shard, int shards);

/// Rewrites out/episodes.jsonl and out/timings.jsonl with one line per planned
/// episode, in plan order (lines of unplanned keys are dropped; a key's first
/// line wins). Returns the number of planned episodes with a line.
size_t write_in_plan_order(const Plan& plan, const std::filesystem::path& out,
                           const std::vector<std::string>& episode_lines, const std::vector<std::string>& timing_lines);

}  // namespace bcse::bench
