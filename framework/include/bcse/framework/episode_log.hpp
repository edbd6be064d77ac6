// The episode log: one JSON line per finished episode (episodes.jsonl) and its
// timings (timings.jsonl). `bcse run` and `bcse bench` write lines through this
// one code path, so both files share one schema (docs/bench.md).
#pragma once

#include "bcse/framework/scheduler.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bcse {

/// The result keys every pipeline's line carries; a key the pipeline did not
/// record is written as null, never guessed.
inline const std::vector<std::string> kResultKeys = {"views", "localized", "planned", "success", "collision", "abstained"};

/// Seed of one episode: a hash of the run seed, the scene's file name, the query
/// and the trial, so it does not depend on the episode's position, on the
/// pipeline, or on how a run is sharded or resumed.
std::uint64_t episode_seed(std::uint64_t run_seed, std::string_view scene, std::string_view query, int trial);

/// Identifies an episode across runs, shards and resumes.
struct EpisodeKey {
  std::string pipeline, scene, query;
  int trial = 0;
  auto operator<=>(const EpisodeKey&) const = default;
  std::string str() const;  ///< "pipeline scene/query #trial"
};

/// Everything an episodes.jsonl line says.
struct EpisodeLine {
  EpisodeKey key;
  std::string instruction;
  std::uint64_t seed = 0;
  std::string status;  ///< success, failed, error
  std::string cause;
  std::string values_json = "{}";  ///< the recorded values, a JSON object
  std::vector<std::string> method_ground_truth;      ///< method stages that read ground truth
  std::vector<std::string> evaluation_ground_truth;  ///< metric stages that read it (scoring)
};

/// The line for a finished episode of `p` (one that ran in this process).
EpisodeLine episode_line(const Pipeline& p, const EpisodeResult& r, int trial);
/// The line for an episode that did not finish (its process crashed, hung or
/// could not start): status "error", every result key null.
EpisodeLine unfinished_line(EpisodeKey key, std::string instruction, std::uint64_t seed, std::string cause);

/// One JSON object and a newline; keys in a fixed order (same input, same bytes).
std::string to_jsonl(const EpisodeLine& l);
/// The key of a line as written; nullopt if it is not a complete episode line.
std::optional<EpisodeKey> key_of_line(std::string_view line);

/// The timings line of a finished episode: wall time, per-step times, camera
/// path length (when the pipeline records `camera_path_length`), record folder.
std::string timing_line(const EpisodeKey& key, const EpisodeResult& r, const std::filesystem::path& record_dir);

/// Appends `line` (ending in '\n') with a single write(2) on an O_APPEND file, so
/// a killed writer leaves whole lines or one trailing partial line, never a torn
/// line in the middle. Throws std::runtime_error on failure.
void append_line(const std::filesystem::path& file, std::string_view line);

/// The complete lines of a JSONL file (each with its '\n'); a trailing line
/// without '\n' (an interrupted write) is left out. Missing file: empty.
std::vector<std::string> read_complete_lines(const std::filesystem::path& file);

/// Cuts a trailing partial line off the file, if any; returns the bytes cut.
std::size_t drop_partial_tail(const std::filesystem::path& file);

/// Writes `text` to `file` through a temporary file and rename: readers see the
/// old or the new content, never half of it.
void write_file_atomic(const std::filesystem::path& file, std::string_view text);

}  // namespace bcse
