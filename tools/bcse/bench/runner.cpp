#include "runner.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <variant>

namespace bcse::bench {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string pipeline_key(const fs::path& file) { return fs::absolute(file).lexically_normal().string(); }

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_stop(int) { g_stop = 1; }

// Starts `argv` with stdout/stderr to `log` (or stdout to `out_fd`), in its own
// process group so a timeout can kill the whole episode.
pid_t spawn(const std::vector<std::string>& argv, const fs::path& log, int out_fd = -1) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    setpgid(0, 0);
    // The episode dies with the bench (a killed bench leaves no episode writing on).
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() == 1) _exit(127);
    int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(out_fd >= 0 ? out_fd : fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
    }
    int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, STDIN_FILENO);
    execv(args[0], args.data());
    _exit(127);
  }
  setpgid(pid, pid);
  return pid;
}

std::string last_line_of(const fs::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

std::string signal_cause(int sig) {
  const char* abbrev = sigabbrev_np(sig);
  const char* desc = sigdescr_np(sig);
  return std::string("crashed: SIG") + (abbrev ? abbrev : std::to_string(sig)) + " (" + (desc ? desc : "signal") + ")";
}

std::string fmt_duration(double s) {
  char b[32];
  if (s < 60) std::snprintf(b, sizeof b, "%.0fs", s);
  else if (s < 3600) std::snprintf(b, sizeof b, "%dm%02ds", int(s) / 60, int(s) % 60);
  else std::snprintf(b, sizeof b, "%dh%02dm", int(s) / 3600, (int(s) % 3600) / 60);
  return b;
}

// Progress: a bar redrawn in place on a terminal, one plain line per episode otherwise.
class Progress {
 public:
  Progress(size_t total, size_t done) : total_(total), done_(done), start_done_(done), tty_(isatty(STDERR_FILENO)) {}
  void finished(const EpisodeKey& k, const std::string& status, double secs) {
    ++done_;
    const double el = std::chrono::duration<double>(Clock::now() - t0_).count();
    const double rate = (done_ - start_done_) / std::max(el, 1e-9);
    const double left = rate > 0 ? (total_ - done_) / rate : 0;
    if (tty_) {
      const int width = 30, fill = total_ ? int(width * done_ / total_) : width;
      std::fprintf(stderr, "\r[%s%s] %zu/%zu episodes, %.2f/s, %s left   ", std::string(fill, '#').c_str(),
                   std::string(width - fill, '.').c_str(), done_, total_, rate, fmt_duration(left).c_str());
      if (done_ == total_) std::fprintf(stderr, "\n");
    } else {
      std::fprintf(stderr, "bench: %zu/%zu %s %s (%.1f s), %s left\n", done_, total_, k.str().c_str(), status.c_str(),
                   secs, fmt_duration(left).c_str());
    }
    std::fflush(stderr);
  }

 private:
  size_t total_, done_, start_done_;
  bool tty_;
  Clock::time_point t0_ = Clock::now();
};

std::string safe(std::string s) {
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  return s.empty() ? "-" : s;
}

fs::path record_dir(const fs::path& out, const EpisodeKey& k) {
  return out / "episodes" / safe(k.pipeline) / safe(fs::path(k.scene).stem().string()) / safe(k.query) /
         ("trial-" + std::to_string(k.trial));
}

// A stable description of a pipeline's robot driver (plugin and params): pipelines
// with the same driver configuration list the same episodes.
std::string driver_signature(const Pipeline& p) {
  for (const auto& d : p.stages)
    if (d.type && d.type->spec.role == "robot_driver") {
      std::ostringstream s;
      s << d.plugin;
      for (const auto& [k, v] : d.resolved.values()) {
        s << ";" << k << "=";
        std::visit(
            [&](const auto& x) {
              using T = std::decay_t<decltype(x)>;
              if constexpr (std::is_same_v<T, std::vector<double>>)
                for (double e : x) s << e << ",";
              else
                s << x;
            },
            v);
      }
      return s.str();
    }
  return {};
}

std::vector<nlohmann::json> list_episodes(const Self& self, const Pipeline& p, const std::string& scene) {
  std::vector<std::string> argv = {self.exe};
  argv.insert(argv.end(), self.global.begin(), self.global.end());
  argv.insert(argv.end(), {"run", fs::absolute(p.file).string(), "--list-episodes"});
  if (!scene.empty()) argv.insert(argv.end(), {"--scene", scene});
  if (auto f = self.plugin_files.find(pipeline_key(p.file)); f != self.plugin_files.end())
    for (const auto& lib : f->second) argv.insert(argv.end(), {"--plugin-file", lib});
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  fs::path log = fs::temp_directory_path() / ("bcse-bench-list-" + std::to_string(getpid()) + ".log");
  pid_t pid = spawn(argv, log, fds[1]);
  close(fds[1]);
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    out.append(buf, static_cast<size_t>(n));
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::string err = last_line_of(log);
  fs::remove(log);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("cannot list the episodes of pipeline '" + p.name + "'" +
                             (scene.empty() ? "" : " on '" + scene + "'") + ": " +
                             (WIFSIGNALED(status) ? signal_cause(WTERMSIG(status)) : err));
  std::vector<nlohmann::json> eps;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) eps.push_back(nlohmann::json::parse(line));
  return eps;
}

}  // namespace

Plan make_plan(const Experiment& e, const std::vector<Pipeline>& pipelines, const Self& self) {
  Plan plan;
  plan.name = e.name.empty() ? (e.file.empty() ? std::string("bench") : e.file.stem().string()) : e.name;
  plan.seed = e.seed;
  plan.trials = e.trials;
  plan.scenes = e.scenes;
  std::map<std::pair<std::string, std::string>, std::vector<nlohmann::json>> cache;
  for (const auto& p : pipelines) {
    plan.pipelines.push_back(p.name);
    const std::string sig = driver_signature(p);
    std::vector<nlohmann::json> eps;
    if (sig.empty()) {
      eps.push_back({{"scene", ""}, {"query", ""}, {"instruction", ""}});  // no driver: one episode per trial
    } else {
      const std::vector<std::string> scenes = e.scenes.empty() ? std::vector<std::string>{""} : e.scenes;
      for (const auto& s : scenes) {
        auto key = std::make_pair(sig, s);
        if (!cache.count(key)) cache[key] = list_episodes(self, p, s);
        const auto& l = cache[key];
        eps.insert(eps.end(), l.begin(), l.end());
      }
    }
    for (const auto& ep : eps) {
      const std::string scene_path = ep.at("scene");
      const std::string scene = scene_path.empty() ? "" : fs::path(scene_path).filename().string();
      if (std::find(plan.scene_order.begin(), plan.scene_order.end(), scene) == plan.scene_order.end())
        plan.scene_order.push_back(scene);
      for (int t = 0; t < e.trials; ++t) {
        Planned x;
        x.key = {p.name, scene, ep.at("query"), t};
        x.pipeline_file = pipeline_key(p.file);
        x.scene_path = scene_path.empty() ? "" : fs::absolute(scene_path).lexically_normal().string();
        x.instruction = ep.at("instruction");
        x.condition = condition_of(x.scene_path, x.key.query);
        x.seed = episode_seed(e.seed, scene, x.key.query, t);
        plan.episodes.push_back(std::move(x));
      }
    }
  }
  return plan;
}

std::vector<size_t> shard_indices(const Plan& plan, int shard, int shards) {
  std::vector<size_t> idx;
  for (size_t i = 0; i < plan.episodes.size(); ++i)
    if (static_cast<int>(i % static_cast<size_t>(shards)) == shard - 1) idx.push_back(i);
  return idx;
}

size_t write_in_plan_order(const Plan& plan, const fs::path& out, const std::vector<std::string>& episode_lines,
                           const std::vector<std::string>& timing_lines) {
  std::map<EpisodeKey, std::string> eps, tim;
  for (const auto& l : episode_lines)
    if (auto k = key_of_line(l)) eps.emplace(*k, l);
  for (const auto& l : timing_lines)
    if (auto k = key_of_line(l)) tim.emplace(*k, l);
  std::string e_text, t_text;
  size_t n = 0;
  for (const auto& p : plan.episodes) {
    if (auto it = eps.find(p.key); it != eps.end()) {
      e_text += it->second;
      ++n;
    }
    if (auto it = tim.find(p.key); it != tim.end()) t_text += it->second;
  }
  write_file_atomic(out / "episodes.jsonl", e_text);
  write_file_atomic(out / "timings.jsonl", t_text);
  return n;
}

int run_plan(const Plan& plan, const RunSettings& s, const Self& self) {
  fs::create_directories(s.out);
  const fs::path plan_file = s.out / "plan.json";
  const fs::path ep_file = s.out / "episodes.jsonl", tm_file = s.out / "timings.jsonl";
  if (fs::exists(plan_file)) {
    Plan old = Plan::from_json(nlohmann::json::parse(std::ifstream(plan_file)));
    if (!s.resume)
      throw std::runtime_error(s.out.string() + " already holds a bench: add --resume to finish it, or choose another --out");
    if (!old.same_as(plan))
      throw std::runtime_error(s.out.string() + " holds a bench of other episodes (seed, trials, pipelines or scenes differ); "
                               "--resume needs the same experiment");
  } else {
    fs::remove(ep_file);
    fs::remove(tm_file);
  }
  nlohmann::json pj = plan.to_json();
  pj["shard"] = std::to_string(s.shard) + "/" + std::to_string(s.shards);
  write_file_atomic(plan_file, pj.dump(1) + "\n");
  // An interrupted writer leaves at most one partial line at the end: cut it.
  drop_partial_tail(ep_file);
  drop_partial_tail(tm_file);
  std::set<EpisodeKey> done;
  for (const auto& l : read_complete_lines(ep_file))
    if (auto k = key_of_line(l)) done.insert(*k);

  std::vector<size_t> todo;
  size_t total = 0, already = 0;
  for (size_t i : shard_indices(plan, s.shard, s.shards)) {
    ++total;
    if (done.count(plan.episodes[i].key)) ++already;
    else todo.push_back(i);
  }

  struct Running {
    size_t index;
    fs::path dir;
    Clock::time_point start;
    bool timed_out = false;
  };
  std::map<pid_t, Running> running;
  Progress progress(total, already);
  auto old_int = std::signal(SIGINT, on_stop);
  auto old_term = std::signal(SIGTERM, on_stop);
  size_t next = 0;
  int ran = 0;

  auto finish = [&](pid_t pid, int status) {
    Running r = running.at(pid);
    running.erase(pid);
    const Planned& p = plan.episodes[r.index];
    const double secs = std::chrono::duration<double>(Clock::now() - r.start).count();
    std::string line, timing;
    auto child_lines = read_complete_lines(r.dir / "episodes.jsonl");
    if (r.timed_out) {
      char b[64];
      std::snprintf(b, sizeof b, "timed out after %g s (episode process killed)", s.timeout);
      line = to_jsonl(unfinished_line(p.key, p.instruction, p.seed, b));
    } else if (WIFSIGNALED(status)) {
      line = to_jsonl(unfinished_line(p.key, p.instruction, p.seed, signal_cause(WTERMSIG(status))));
    } else if (child_lines.size() == 1 && key_of_line(child_lines[0]) == p.key) {
      line = child_lines[0];
    } else {
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      std::string why = last_line_of(r.dir / "log.txt");
      line = to_jsonl(unfinished_line(p.key, p.instruction, p.seed,
                                      "episode process exited with code " + std::to_string(code) +
                                          (why.empty() ? "" : ": " + why)));
    }
    nlohmann::ordered_json t;
    auto child_t = read_complete_lines(r.dir / "timings.jsonl");
    if (child_t.size() == 1 && !WIFSIGNALED(status) && !r.timed_out)
      t = nlohmann::ordered_json::parse(child_t[0]);
    else
      t = {{"pipeline", p.key.pipeline}, {"scene", p.key.scene}, {"query", p.key.query}, {"trial", p.key.trial}};
    t["wall_ms"] = secs * 1000.0;
    t["record"] = fs::relative(r.dir, s.out).string();
    append_line(ep_file, line);
    append_line(tm_file, t.dump() + "\n");
    ++ran;
    progress.finished(p.key, nlohmann::json::parse(line).value("status", "?"), secs);
  };

  while ((next < todo.size() || !running.empty()) && !g_stop) {
    while (next < todo.size() && static_cast<int>(running.size()) < std::max(1, s.jobs)) {
      const Planned& p = plan.episodes[todo[next]];
      fs::path dir = record_dir(s.out, p.key);
      fs::remove_all(dir);  // what a killed run left of this episode
      fs::create_directories(dir);
      std::vector<std::string> argv = {self.exe};
      argv.insert(argv.end(), self.global.begin(), self.global.end());
      argv.insert(argv.end(), {"run", p.pipeline_file, "--seed", std::to_string(plan.seed), "--trial",
                               std::to_string(p.key.trial), "--out", dir.string()});
      if (!p.scene_path.empty()) argv.insert(argv.end(), {"--scene", p.scene_path});
      if (!p.key.query.empty()) argv.insert(argv.end(), {"--query", p.key.query});
      if (auto f = self.plugin_files.find(p.pipeline_file); f != self.plugin_files.end())
        for (const auto& lib : f->second) argv.insert(argv.end(), {"--plugin-file", lib});
      pid_t pid = spawn(argv, dir / "log.txt");
      running[pid] = {todo[next], dir, Clock::now()};
      ++next;
    }
    int status = 0;
    pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      finish(pid, status);
      continue;
    }
    for (auto& [cpid, r] : running)
      if (!r.timed_out && std::chrono::duration<double>(Clock::now() - r.start).count() > s.timeout) {
        r.timed_out = true;
        kill(-cpid, SIGKILL);
      }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (g_stop) {
    for (auto& [cpid, r] : running) kill(-cpid, SIGKILL);
    for (auto& [cpid, r] : running) waitpid(cpid, nullptr, 0);
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
    throw std::runtime_error("interrupted; finish with --resume");
  }
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
  write_in_plan_order(plan, s.out, read_complete_lines(ep_file), read_complete_lines(tm_file));
  return ran;
}

}  // namespace bcse::bench
