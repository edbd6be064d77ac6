// Run records: run.json (everything, with timings) and results.json (the
// deterministic part: same seed, same bytes).
#pragma once

#include "bcse/framework/scheduler.hpp"

namespace bcse {

std::string results_json(const Pipeline& p, const RunOptions& opt, const RunSummary& s);

/// The records of one run in opt.out_dir, kept current as the run goes:
/// - the folder is locked (flock on .bcse-run.lock): a second writer is refused;
/// - the previous run's records go when this one starts;
/// - run.json is rewritten atomically after every episode with "status":
///   "running", and at the end with "complete" beside results.json;
/// - a run that never finishes (a stage that crashes, aborts, calls exit(), a
///   SIGTERM or SIGINT, an exception) leaves run.json with "interrupted": a copy
///   so marked is written beside it each time and renamed over it by the
///   process guard (RunOptions::guard_process) or the destructor.
/// Every write error throws std::runtime_error naming the file.
class RunRecorder {
 public:
  RunRecorder(const Pipeline& p, const RunOptions& opt);
  ~RunRecorder();
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;
  void update(const RunSummary& so_far);
  void finish(const RunSummary& s);

 private:
  std::string record(const RunSummary& s, const char* status) const;
  const Pipeline& p_;
  RunOptions opt_;
  int lock_fd_ = -1;
  bool finished_ = false;
};

}  // namespace bcse
