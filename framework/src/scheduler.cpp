#include "bcse/framework/scheduler.hpp"

#include "bcse/framework/episode_log.hpp"
#include "bcse/ground_truth.hpp"
#include "bcse/roles/robot_driver.hpp"
#include "run_record.hpp"
#include "value_json.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <set>

namespace bcse {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::uint64_t fnv1a(std::string_view s, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}
std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

struct Episode;

/// Who read ground truth in an episode: method stages, evaluation (metric) stages.
struct TruthReaders {
  std::set<std::string> method, evaluation;
};

class StageContext : public Context {
 public:
  StageContext(std::string name, std::uint64_t run_seed, bool evaluation)
      : name_(std::move(name)), run_seed_(run_seed), evaluation_(evaluation) {}
  const std::string& instance_name() const override { return name_; }
  std::uint64_t seed() const override { return splitmix(fnv1a(name_, run_seed_ ^ splitmix(episode_seed_ + 1))); }
  void log(LogLevel level, std::string_view msg) const override {
    auto lv = level == LogLevel::Debug  ? spdlog::level::debug
              : level == LogLevel::Info ? spdlog::level::info
              : level == LogLevel::Warn ? spdlog::level::warn
                                        : spdlog::level::err;
    spdlog::log(lv, "[{}] {}", name_, msg);
  }
  fs::path output_dir() const override { return out_dir_; }
  const GroundTruth* ground_truth() override {
    const GroundTruth* gt = driver_ ? driver_->ground_truth() : nullptr;
    if (gt && gt_readers_) (evaluation_ ? gt_readers_->evaluation : gt_readers_->method).insert(name_);
    return gt;
  }
  RobotDriver* robot() override { return driver_; }

  // Stage seeds follow the episode's seed, not its position in the run.
  void begin(std::uint64_t episode_seed, fs::path out, TruthReaders* readers) {
    episode_seed_ = episode_seed;
    out_dir_ = std::move(out);
    gt_readers_ = readers;
  }
  void set_driver(RobotDriver* d) { driver_ = d; }

 private:
  std::string name_;
  std::uint64_t run_seed_;
  bool evaluation_ = false;
  std::uint64_t episode_seed_ = 0;
  fs::path out_dir_;
  TruthReaders* gt_readers_ = nullptr;
  RobotDriver* driver_ = nullptr;
};

struct Instance {
  const StageDecl* decl;
  std::unique_ptr<Stage> stage;
  std::unique_ptr<StageContext> ctx;
};

class StepIo : public Io {
 public:
  StepIo(const Step& s, const OpSpec& op, std::map<std::string, Value>& values) : step_(s), op_(op), values_(values) {}
  const Value* input(std::string_view port) const override {
    for (const auto& b : step_.in)
      if (b.port == port) {
        auto it = values_.find(b.value);
        return it == values_.end() ? nullptr : &it->second;
      }
    return nullptr;
  }
  void output(std::string_view port, Value v) override {
    for (const auto& p : op_.ports)
      if (p.dir == PortDir::Out && p.name == port && p.type != v.type())
        throw std::logic_error("stage wrote output '" + p.name + "' as " + v.type() + ", but declares it " + p.type);
    for (const auto& b : step_.out)
      if (b.port == port) {
        written_.insert(std::string(port));
        pending_[b.value] = std::move(v);
        return;
      }
    throw std::logic_error("stage wrote unknown output port '" + std::string(port) + "'");
  }
  // Outputs become visible only when the step succeeded and wrote them all.
  void commit(const std::string& where) {
    for (const auto& b : step_.out)
      if (!written_.count(b.port)) throw std::logic_error(where + " did not write its output '" + b.port + "'");
    for (auto& [k, v] : pending_) values_[k] = std::move(v);
  }

 private:
  const Step& step_;
  const OpSpec& op_;
  std::map<std::string, Value>& values_;
  std::map<std::string, Value> pending_;
  std::set<std::string> written_;
};

struct StepFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs program steps. Each sub-program call gets its own scope of values;
// `prefix` places its steps under the call site in the records.
class Interpreter {
 public:
  Interpreter(const Pipeline& p, std::map<std::string, Instance>& inst, EpisodeResult& result)
      : p_(p), inst_(inst), result_(result) {}
  std::map<std::string, Value> values;

  void run_main() { (void)exec(p_.program, values, ""); }

  bool truth(const Condition& c, const std::map<std::string, Value>& vals) const {
    return eval_in(*c.expr, vals, c.text()).b;
  }

 private:
  enum class Flow { Next, Break };

  Scalar eval_in(const Expr& e, const std::map<std::string, Value>& vals, const std::string& where) const {
    try {
      return eval(e, [&](const std::string& n) -> const Value* {
        auto it = vals.find(n);
        return it == vals.end() ? nullptr : &it->second;
      });
    } catch (const std::exception& ex) {
      throw StepFailure("'" + where + "': " + ex.what());
    }
  }

  Flow exec(const std::vector<Step>& steps, std::map<std::string, Value>& vals, const std::string& prefix) {
    for (const auto& s : steps) {
      switch (s.kind) {
        case Step::Kind::Call: call(s, vals, prefix); break;
        case Step::Kind::If:
          if (exec(truth(s.cond, vals) ? s.then_steps : s.else_steps, vals, prefix) == Flow::Break) return Flow::Break;
          break;
        case Step::Kind::Loop: loop(s, vals, prefix); break;
        case Step::Kind::For: for_each(s, vals, prefix); break;
        case Step::Kind::Set:
          for (const auto& a : s.sets) vals[a.value] = eval_in(*a.expr, vals, prefix + s.path + " set " + a.value).to_value();
          break;
        case Step::Kind::Run: run(s, vals, prefix); break;
        case Step::Kind::Break: return Flow::Break;
      }
    }
    return Flow::Next;
  }

  void loop(const Step& s, std::map<std::string, Value>& vals, const std::string& prefix) {
    LoopRecord rec{prefix + s.path, s.loop_name, 0, "budget"};
    iters_.push_back(0);
    for (std::int64_t i = 1; i <= s.budget; ++i) {
      iters_.back() = static_cast<int>(i);
      rec.iterations = static_cast<int>(i);
      if (exec(s.then_steps, vals, prefix) == Flow::Break) {
        rec.stopped = "break";
        break;
      }
      if (truth(s.cond, vals)) {
        rec.stopped = "until";
        break;
      }
    }
    iters_.pop_back();
    result_.loops.push_back(rec);
  }

  void for_each(const Step& s, std::map<std::string, Value>& vals, const std::string& prefix) {
    LoopRecord rec{prefix + s.path, "for " + s.var, 0, "end"};
    // Elements: a list value (copied first: the body may rebind its name) or an int range.
    Value list;
    std::int64_t start = 0, stop = 0, step = 1;
    std::size_t count = 0;
    if (s.over->op == Expr::Op::Name) {
      auto it = vals.find(s.over->name);
      if (it == vals.end()) throw StepFailure(prefix + s.path + ": 'for' list '" + s.over->name + "' was never written");
      list = it->second;
      count = list_size(list);
    } else {
      std::vector<std::int64_t> a;
      for (const auto& x : s.over->args) a.push_back(eval_in(*x, vals, prefix + s.path + " range").i);
      if (a.size() == 1) stop = a[0];
      else start = a[0], stop = a[1];
      if (a.size() == 3) step = a[2];
      if (step == 0) throw StepFailure(prefix + s.path + ": range step is 0");
      const long double n = (static_cast<long double>(stop) - start + step + (step > 0 ? -1 : 1)) / step;
      count = n > 0 ? static_cast<std::size_t>(n) : 0;
    }
    iters_.push_back(0);
    for (std::size_t k = 0; k < count; ++k) {
      if (s.budget > 0 && static_cast<std::int64_t>(k) >= s.budget) {
        rec.stopped = "budget";
        break;
      }
      iters_.back() = static_cast<int>(k + 1);
      rec.iterations = static_cast<int>(k + 1);
      const std::size_t pos = s.reverse ? count - 1 - k : k;
      if (s.over->op == Expr::Op::Name) vals[s.var] = list_element(list, pos);
      else vals[s.var] = Value::make(static_cast<std::int64_t>(start + static_cast<std::int64_t>(k) * step));
      if (!s.index_var.empty()) vals[s.index_var] = Value::make(static_cast<std::int64_t>(pos));
      if (exec(s.then_steps, vals, prefix) == Flow::Break) {
        rec.stopped = "break";
        break;
      }
      if (s.cond.expr && truth(s.cond, vals)) {
        rec.stopped = "until";
        break;
      }
    }
    iters_.pop_back();
    result_.loops.push_back(rec);
  }

  void run(const Step& s, std::map<std::string, Value>& vals, const std::string& prefix) {
    const SubProgram* sp = p_.subprogram(s.stage);
    std::map<std::string, Value> scope;
    for (const auto& b : s.in) {
      auto it = vals.find(b.value);
      if (it == vals.end()) throw StepFailure(prefix + s.path + ": input '" + b.port + "' of '" + s.stage + "' was never written");
      scope[b.port] = it->second;
    }
    (void)exec(sp->body, scope, prefix + s.path + "/");
    for (const auto& b : s.out) {
      auto it = scope.find(b.port);
      if (it == scope.end()) throw StepFailure(prefix + s.path + ": sub-program '" + s.stage + "' did not write '" + b.port + "'");
      vals[b.value] = it->second;
    }
  }

  void call(const Step& s, std::map<std::string, Value>& vals, const std::string& prefix) {
    Instance& in = inst_.at(s.stage);
    StepRecord rec{prefix + s.path, s.stage, s.op, iters_.empty() ? 0 : iters_.back(), 0, true, ""};
    if (iters_.size() > 1) rec.iterations = iters_;
    const auto& ops = in.decl->type->spec.ops;
    const auto op = std::find_if(ops.begin(), ops.end(), [&](const OpSpec& o) { return o.name == s.op; });
    StepIo io(s, *op, vals);
    auto start = Clock::now();
    try {
      in.stage->run(s.op, io, *in.ctx);
      io.commit(s.stage + "." + s.op);
    } catch (const std::exception& e) {
      rec.ok = false;
      rec.error = e.what();
    } catch (...) {
      rec.ok = false;
      rec.error = "non-standard exception";
    }
    rec.millis = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    result_.steps.push_back(rec);
    if (!rec.ok) throw StepFailure(rec.path + " (" + s.stage + "." + s.op + "): " + rec.error);
  }

  const Pipeline& p_;
  std::map<std::string, Instance>& inst_;
  EpisodeResult& result_;
  std::vector<int> iters_;  ///< iteration of each enclosing loop, outermost first
};

std::string library_of(const StageDecl& d) {
  const PluginLibrary* lib = d.type->library;
  return lib ? (lib->path.empty() ? lib->name : lib->path.string()) : "(static)";
}

}  // namespace

RunSummary run_pipeline(const Pipeline& p, const Registry& registry, const RunOptions& opt,
                        const std::function<void(const EpisodeResult&)>& on_episode) {
  (void)registry;
  std::map<std::string, Instance> inst;
  RobotDriver* driver = nullptr;
  std::string driver_name;
  for (const auto& d : p.stages) {
    if (!d.type) throw SetupError("stage '" + d.name + "' was not validated");
    Instance i{&d, nullptr, std::make_unique<StageContext>(d.name, opt.seed, is_evaluation_stage(d.type->spec.type))};
    TruthReaders no_readers;
    i.ctx->begin(0, opt.out_dir, &no_readers);
    try {
      i.stage = d.type->factory();
      i.stage->configure(d.resolved, *i.ctx);
    } catch (const std::exception& e) {
      throw SetupError("stage '" + d.name + "' (plugin '" + d.plugin + "' from " + library_of(d) +
                       "): configure failed: " + e.what());
    } catch (...) {
      throw SetupError("stage '" + d.name + "' (plugin '" + d.plugin + "' from " + library_of(d) +
                       "): configure failed: non-standard exception");
    }
    if (d.type->spec.role == "robot_driver") {
      driver = dynamic_cast<RobotDriver*>(i.stage.get());
      driver_name = d.name;
    }
    inst.emplace(d.name, std::move(i));
  }
  for (auto& [n, i] : inst) i.ctx->set_driver(driver);

  std::vector<EpisodeSpec> episodes;
  if (driver) {
    try {
      episodes = driver->episodes(opt.scene, *inst.at(driver_name).ctx);
    } catch (const std::exception& e) {
      throw SetupError("robot driver '" + driver_name + "' cannot list episodes of '" +
                       (opt.scene.empty() ? std::string("its default scene") : opt.scene) + "': " + e.what());
    } catch (...) {
      throw SetupError("robot driver '" + driver_name + "' cannot list episodes: non-standard exception");
    }
    if (episodes.empty()) throw SetupError("robot driver '" + driver_name + "' offers no episodes");
  } else {
    if (!opt.scene.empty()) throw SetupError("--scene given, but the pipeline has no robot driver stage to load it");
    episodes.push_back(EpisodeSpec{});
  }
  if (opt.select) std::erase_if(episodes, [&](const EpisodeSpec& e) { return !opt.select(e); });
  if (opt.max_episodes > 0 && static_cast<int>(episodes.size()) > opt.max_episodes) episodes.resize(opt.max_episodes);

  // Records as the run goes: run.json after every episode (atomically), marked
  // interrupted if the run never finishes; the output folder locked meanwhile.
  std::optional<RunRecorder> recorder;
  if (!opt.out_dir.empty()) recorder.emplace(p, opt);
  RunSummary summary;
  for (size_t k = 0; k < episodes.size(); ++k) {
    EpisodeResult r;
    r.spec = episodes[k];
    r.spec.index = static_cast<int>(k);
    TruthReaders readers;
    fs::path ep_dir = opt.out_dir.empty() ? fs::path() : opt.out_dir / ("episode-" + std::to_string(k));
    if (!ep_dir.empty()) fs::create_directories(ep_dir);
    auto t0 = Clock::now();
    Interpreter interp(p, inst, r);
    try {
      r.spec.seed = episode_seed(opt.seed, fs::path(r.spec.scene).filename().string(), r.spec.query, opt.trial);
      for (auto& [n, i] : inst) i.ctx->begin(r.spec.seed, ep_dir, &readers);
      for (auto& [n, i] : inst) {
        const auto reset_start = Clock::now();
        try {
          i.stage->reset(r.spec, *i.ctx);
          r.reset_millis.emplace_back(n, std::chrono::duration<double, std::milli>(Clock::now() - reset_start).count());
        } catch (const std::exception& e) {
          throw StepFailure("reset of stage '" + n + "': " + e.what());
        } catch (...) {
          throw StepFailure("reset of stage '" + n + "': non-standard exception");
        }
      }
      interp.values["instruction"] = Value::make(r.spec.instruction);
      for (const auto& a : p.params) interp.values[a.value] = eval(*a.expr, [](const std::string&) { return nullptr; }).to_value();
      interp.run_main();
      bool ok = interp.truth(*p.success, interp.values);
      r.status = ok ? EpisodeResult::Status::Success : EpisodeResult::Status::Failed;
      if (!ok) {
        r.cause = "'" + p.success->text() + "' is false";
        // The pipeline's own explanation, when the path taken wrote one.
        if (p.cause)
          if (auto it = interp.values.find(p.cause->value); it != interp.values.end() && !it->second.as<std::string>().empty())
            r.cause += ": " + it->second.as<std::string>();
      }
    } catch (const std::exception& e) {
      r.status = EpisodeResult::Status::Error;
      r.cause = e.what();
    } catch (...) {
      r.status = EpisodeResult::Status::Error;
      r.cause = "non-standard exception";
    }
    r.millis = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    r.ground_truth_readers.assign(readers.method.begin(), readers.method.end());
    r.evaluation_ground_truth_readers.assign(readers.evaluation.begin(), readers.evaluation.end());
    nlohmann::json vals = nlohmann::json::object();
    for (const auto& [name, loc] : p.record) {
      auto it = interp.values.find(name);
      vals[name] = it == interp.values.end() ? nlohmann::json() : value_to_json(it->second);
    }
    r.values_json = vals.dump();
    switch (r.status) {
      case EpisodeResult::Status::Success: ++summary.succeeded; break;
      case EpisodeResult::Status::Failed: ++summary.failed; break;
      case EpisodeResult::Status::Error: ++summary.errors; break;
    }
    if (on_episode) on_episode(r);
    summary.episodes.push_back(std::move(r));
    if (recorder) recorder->update(summary);
  }
  summary.results_json = results_json(p, opt, summary);
  if (recorder) recorder->finish(summary);
  return summary;
}

}  // namespace bcse
