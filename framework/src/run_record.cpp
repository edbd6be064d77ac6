#include "run_record.hpp"

#include "value_json.hpp"

#include <nlohmann/json.hpp>

#include "bcse/framework/episode_log.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <set>
#include <stdexcept>
#include <sys/file.h>
#include <unistd.h>

namespace bcse {
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const char* status_name(EpisodeResult::Status s) {
  switch (s) {
    case EpisodeResult::Status::Success: return "success";
    case EpisodeResult::Status::Failed: return "failed";
    case EpisodeResult::Status::Error: return "error";
  }
  return "?";
}

json episode_json(const EpisodeResult& e, bool with_timing) {
  json j = {{"index", e.spec.index},
            {"scene", fs::path(e.spec.scene).filename().string()},
            {"query", e.spec.query},
            {"instruction", e.spec.instruction},
            {"seed", e.spec.seed},
            {"status", status_name(e.status)},
            {"cause", e.cause},
            {"used_ground_truth", !e.ground_truth_readers.empty()},
            {"method_ground_truth", e.ground_truth_readers},
            {"evaluation_ground_truth", e.evaluation_ground_truth_readers},
            {"values", json::parse(e.values_json)}};
  json steps = json::array();
  for (const auto& s : e.steps) {
    json sj = {{"step", s.path}, {"stage", s.stage}, {"op", s.op}, {"iteration", s.iteration}, {"ok", s.ok}};
    if (!s.iterations.empty()) sj["iterations"] = s.iterations;
    if (!s.ok) sj["error"] = s.error;
    if (with_timing) sj["ms"] = s.millis;
    steps.push_back(sj);
  }
  j["steps"] = steps;
  json loops = json::array();
  for (const auto& l : e.loops)
    loops.push_back({{"step", l.path}, {"loop", l.name}, {"iterations", l.iterations}, {"stopped", l.stopped}});
  j["loops"] = loops;
  if (with_timing) {
    j["scene_path"] = e.spec.scene;
    j["ms"] = e.millis;
  }
  return j;
}

json stages_json(const Pipeline& p) {
  json st = json::object();
  for (const auto& d : p.stages) {
    json params = json::object();
    for (const auto& [k, v] : d.resolved.values()) params[k] = param_to_json(v);
    st[d.name] = {{"plugin", d.plugin}, {"params", params}};
  }
  return st;
}

}  // namespace

std::string results_json(const Pipeline& p, const RunOptions& opt, const RunSummary& s) {
  json j = {{"pipeline", p.name}, {"seed", opt.seed}, {"stages", stages_json(p)}};
  json eps = json::array();
  for (const auto& e : s.episodes) eps.push_back(episode_json(e, false));
  j["episodes"] = eps;
  j["summary"] = {{"episodes", s.episodes.size()}, {"succeeded", s.succeeded}, {"failed", s.failed}, {"errors", s.errors}};
  return j.dump(2) + "\n";
}

namespace {

// ---- the process guard: async-signal-safe state for the handlers below.
char g_marked[4096];   // run.json.interrupted
char g_target[4096];   // run.json
std::atomic<bool> g_armed{false};
bool g_installed = false;
constexpr int kGuardedSignals[] = {SIGTERM, SIGINT, SIGHUP, SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL};

void mark_interrupted() {
  if (g_armed.exchange(false)) (void)::rename(g_marked, g_target);
}
void on_signal(int sig) {
  mark_interrupted();
  // SA_RESETHAND restored the default action: end as the signal would have.
  ::raise(sig);
}
void on_exit() {
  // A stage called exit() in the middle of the run: records say so, and so does the exit code.
  if (g_armed.load()) {
    mark_interrupted();
    ::_exit(kRunInterruptedExit);
  }
}
void install_guard() {
  if (g_installed) return;
  g_installed = true;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND | SA_NODEFER;
  for (int s : kGuardedSignals) ::sigaction(s, &sa, nullptr);
  std::atexit(on_exit);
}
void copy_path(char* dst, const fs::path& p) {
  const std::string s = p.string();
  if (s.size() >= sizeof(g_marked)) throw std::runtime_error("output path too long: " + s);
  std::memcpy(dst, s.c_str(), s.size() + 1);
}

}  // namespace

RunRecorder::RunRecorder(const Pipeline& p, const RunOptions& opt) : p_(p), opt_(opt) {
  const fs::path& dir = opt.out_dir;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw std::runtime_error("cannot create the output folder " + dir.string() + ": " +
                                                             (ec ? ec.message() : std::string("not a folder")));
  const fs::path lock = dir / ".bcse-run.lock";
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) throw std::runtime_error("cannot open " + lock.string() + ": " + std::strerror(errno));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw SetupError("the output folder " + dir.string() + " is in use by another run (locked); choose another --out");
  }
  // The folder describes this run only.
  for (const char* f : {"episodes.jsonl", "timings.jsonl", "run.json", "results.json", "run.json.interrupted"}) {
    fs::remove(dir / f, ec);
    if (ec) throw std::runtime_error("cannot remove the previous run's " + (dir / f).string() + ": " + ec.message());
  }
  update(RunSummary{});
  if (opt.guard_process) {
    copy_path(g_marked, dir / "run.json.interrupted");
    copy_path(g_target, dir / "run.json");
    install_guard();
    g_armed = true;
  }
}

RunRecorder::~RunRecorder() {
  if (!finished_) {
    if (opt_.guard_process) mark_interrupted();
    else {
      std::error_code ec;
      fs::rename(opt_.out_dir / "run.json.interrupted", opt_.out_dir / "run.json", ec);
    }
  }
  g_armed = false;
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the lock
}

std::string RunRecorder::record(const RunSummary& s, const char* status) const {
  const Pipeline& p = p_;
  json j;
  j["bcse_version"] = BCSE_SDK_VERSION;
  j["status"] = status;
  j["pipeline"] = {{"name", p.name}, {"description", p.description}, {"file", p.file.string()}};
  json chain = json::array();
  for (const auto& c : p.chain) chain.push_back(c.string());
  j["pipeline"]["chain"] = chain;
  j["pipeline"]["stages"] = stages_json(p);
  j["pipeline"]["resolved_yaml"] = to_yaml(p);
  json plugins = json::object();
  std::set<const PluginLibrary*> libs;
  for (const auto& d : p.stages)
    if (d.type && d.type->library) libs.insert(d.type->library);
  for (const auto* lib : libs)
    plugins[lib->name] = {{"version", lib->version}, {"fingerprint", lib->fingerprint}, {"path", lib->path.string()}};
  j["plugins"] = plugins;
  j["seed"] = opt_.seed;
  j["scene"] = opt_.scene;
  json eps = json::array();
  for (const auto& e : s.episodes) eps.push_back(episode_json(e, true));
  j["episodes"] = eps;
  j["summary"] = {{"episodes", s.episodes.size()}, {"succeeded", s.succeeded}, {"failed", s.failed}, {"errors", s.errors}};
  return j.dump(2) + "\n";
}

void RunRecorder::update(const RunSummary& so_far) {
  // The interrupted copy first: whenever run.json exists, its successor does too.
  write_file_atomic(opt_.out_dir / "run.json.interrupted", record(so_far, "interrupted"));
  write_file_atomic(opt_.out_dir / "run.json", record(so_far, "running"));
}

void RunRecorder::finish(const RunSummary& s) {
  write_file_atomic(opt_.out_dir / "results.json", s.results_json);
  g_armed = false;
  write_file_atomic(opt_.out_dir / "run.json", record(s, "complete"));
  finished_ = true;
  std::error_code ec;
  fs::remove(opt_.out_dir / "run.json.interrupted", ec);
}

}  // namespace bcse
