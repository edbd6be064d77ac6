// Runs a validated pipeline: creates and configures its stages, asks the robot
// driver for episodes, runs the program once per episode and writes run records.
#pragma once

#include "bcse/framework/pipeline.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace bcse {

struct RunOptions {
  std::uint64_t seed = 0;
  std::string scene{};              ///< handed to the driver; empty = its default
  std::filesystem::path out_dir{};  ///< run records go here; empty = none written
  int max_episodes = 0;             ///< 0 = all
  int trial = 0;                    ///< trial number, part of every episode's seed (episode_seed)
  /// Keeps only the episodes it accepts (applied before max_episodes); unset = all.
  std::function<bool(const EpisodeSpec&)> select{};
  /// For a process that runs one pipeline (the CLI): a fatal signal (SIGSEGV,
  /// SIGABRT, SIGTERM, SIGINT, ...) or exit() while the run is on leaves
  /// run.json marked "interrupted"; exit() then ends with kRunInterruptedExit.
  bool guard_process = false;
};

/// Exit status of a process whose run was cut short by a stage calling exit().
constexpr int kRunInterruptedExit = 3;

struct StepRecord {
  std::string path, stage, op;
  int iteration = 0;   ///< loop iteration (1-based) of the innermost loop, 0 outside loops
  double millis = 0;
  bool ok = true;
  std::string error;
  std::vector<int> iterations{};  ///< every enclosing loop's iteration, outermost first, when loops nest
};

/// How a `loop` or `for` ended: after how many iterations, and why.
struct LoopRecord {
  std::string path;  ///< of the loop step, call sites of sub-programs included
  std::string name;  ///< the loop's name, or "for VAR"
  int iterations = 0;
  std::string stopped;  ///< "until", "budget", "break" or "end" (a `for` ran out of elements)
};

struct EpisodeResult {
  EpisodeSpec spec;
  enum class Status { Success, Failed, Error } status = Status::Failed;
  std::string cause;  ///< for Failed (the success value was false) or Error (a stage threw)
  std::vector<StepRecord> steps;
  std::vector<LoopRecord> loops;  ///< in the order the loops ended
  /// Method stages that read ground truth: only these mark the episode as having used it.
  std::vector<std::string> ground_truth_readers;
  /// Evaluation stages (type `metric.*`, see is_evaluation_stage) that read it to score.
  std::vector<std::string> evaluation_ground_truth_readers;
  std::string values_json;  ///< recorded values, as a JSON object
  double millis = 0;
  /// Wall time of each stage's reset (world loading, history rendering), in
  /// stage order; timings only, never in the deterministic records.
  std::vector<std::pair<std::string, double>> reset_millis;
};

struct RunSummary {
  std::vector<EpisodeResult> episodes;
  int succeeded = 0, failed = 0, errors = 0;
  std::string results_json;  ///< deterministic: no timings, no paths
};

/// Thrown when stages cannot be set up (configure threw, no episodes); the
/// message names the stage, its plugin and the library it came from.
class SetupError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Runs every episode. A stage that throws ends its episode (recorded with the
/// cause); the run goes on with the next one.
RunSummary run_pipeline(const Pipeline& p, const Registry& registry, const RunOptions& options,
                        const std::function<void(const EpisodeResult&)>& on_episode = {});

}  // namespace bcse
