// Experiment files (pipelines/experiments/*.yaml) and the episode plan of a bench.
#pragma once

#include "bcse/framework/episode_log.hpp"
#include "bcse/framework/pipeline.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace bcse::bench {

/// What a bench runs: every pipeline on every scene query for `trials` trials.
struct Experiment {
  std::filesystem::path file;  ///< empty when given on the command line
  std::string name, description;
  std::vector<std::filesystem::path> pipelines;
  std::vector<Loc> pipeline_locs;
  std::vector<std::string> scenes;  ///< scene files or folders; empty = each driver's default
  int trials = 1;
  std::uint64_t seed = 0;
  double timeout = 0;  ///< seconds per episode; 0 = the command line's (or 600)
};

/// True if the YAML file's top level has a `pipelines` key (an experiment, not a pipeline).
bool is_experiment_file(const std::filesystem::path& file);

/// Parses an experiment file; paths are relative to its folder. Throws LoadError
/// with every problem found (file:line:column).
Experiment parse_experiment(const std::filesystem::path& file);

/// Parses and validates every pipeline of `e` against `reg`; pipelines must have
/// distinct names. Throws LoadError with every problem found.
std::vector<Pipeline> load_experiment_pipelines(const Experiment& e, const Registry& reg);

/// One episode of the plan.
struct Planned {
  EpisodeKey key;
  std::string pipeline_file;  ///< absolute
  std::string scene_path;     ///< what `bcse run --scene` gets; empty: none
  std::string instruction;
  std::string condition;  ///< visible, occluded or unknown (from the scene's query metadata or set)
  std::uint64_t seed = 0;
};

struct Plan {
  std::string name;
  std::uint64_t seed = 0;
  int trials = 1;
  std::vector<std::string> scenes;
  std::vector<std::string> scene_order;  ///< scene names in first-seen order (table columns)
  std::vector<std::string> pipelines;    ///< names in experiment order
  std::vector<Planned> episodes;         ///< the whole plan, every shard
  nlohmann::json to_json() const;
  static Plan from_json(const nlohmann::json& j);
  /// Same episodes, seed and trials (paths may differ between machines).
  bool same_as(const Plan& o) const;
};

/// visible / occluded / unknown for a query of a scene: the query's `expect`
/// (hidden, occluded or visible), else the scene set's folder name.
std::string condition_of(const std::string& scene_path, const std::string& query);

}  // namespace bcse::bench
