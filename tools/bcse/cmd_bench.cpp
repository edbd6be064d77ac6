// bcse bench [EXPERIMENT.yaml] [--pipelines P...] [--scenes S...] [--trials N] [--seed S] [--out DIR]
//            [--jobs J] [--shard I/N] [--resume] [--timeout SEC]
// bcse bench merge DIR... --out DIR
// bcse bench report DIR
#include "bench/experiment.hpp"
#include "bench/report.hpp"
#include "bench/runner.hpp"
#include "commands.hpp"
#include "common.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

namespace bcse::cli {
namespace fs = std::filesystem;
using namespace bcse::bench;

namespace {

struct Opts {
  std::string experiment, out, shard = "1/1", method_gt = "all";
  std::vector<std::string> pipelines, scenes, merge_dirs;
  int trials = 0, jobs = 1;
  std::uint64_t seed = 0;
  bool seed_given = false, resume = false;
  double timeout = 0;
  std::string report_dir;
};

Self self_of(const PluginOptions& plugins) {
  Self s;
  std::error_code ec;
  s.exe = fs::read_symlink("/proc/self/exe", ec).string();
  for (const auto& d : plugins.dirs) s.global.insert(s.global.end(), {"--plugin-path", fs::absolute(d).string()});
  return s;
}

ReportOptions report_options(const std::string& filter) {
  ReportOptions r;
  r.filter = filter == "none" ? GroundTruthFilter::None : filter == "only" ? GroundTruthFilter::Only : GroundTruthFilter::All;
  r.plot_script = default_plot_script();
  return r;
}

Plan read_plan(const fs::path& dir) {
  std::ifstream in(dir / "plan.json");
  if (!in) throw std::runtime_error(dir.string() + " holds no bench (no plan.json)");
  return Plan::from_json(nlohmann::json::parse(in));
}

int exit_code(const fs::path& dir) {
  for (const auto& l : read_complete_lines(dir / "episodes.jsonl"))
    if (nlohmann::json::parse(l).value("status", "") == "error") return kEpisodeFailed;
  return kOk;
}

int run_bench(const Opts& o, const PluginOptions& plugins) {
  Experiment e;
  if (!o.experiment.empty()) e = parse_experiment(o.experiment);
  if (!o.pipelines.empty()) {
    e.pipelines.clear();
    e.pipeline_locs.clear();
    for (const auto& p : o.pipelines) e.pipelines.emplace_back(p);
  }
  if (!o.scenes.empty()) e.scenes = o.scenes;
  if (o.trials > 0) e.trials = o.trials;
  if (o.seed_given) e.seed = o.seed;
  if (e.pipelines.empty()) {
    std::cerr << "error: bench: give an experiment file or --pipelines\n";
    return kInputError;
  }
  int shard = 0, shards = 0;
  if (std::sscanf(o.shard.c_str(), "%d/%d", &shard, &shards) != 2 || shards < 1 || shard < 1 || shard > shards) {
    std::cerr << "error: --shard " << o.shard << ": expected I/N with 1 <= I <= N\n";
    return kInputError;
  }
  Registry reg;
  if (!load_all(reg, plugins)) return kInputError;
  std::vector<Pipeline> pipelines = load_experiment_pipelines(e, reg);
  RunSettings s;
  s.out = o.out.empty() ? fs::path("runs") / "bench" / (e.name.empty() ? (e.file.empty() ? "bench" : e.file.stem().string()) : e.name)
                        : fs::path(o.out);
  s.jobs = std::max(1, o.jobs);
  s.shard = shard;
  s.shards = shards;
  s.resume = o.resume;
  s.timeout = o.timeout > 0 ? o.timeout : e.timeout > 0 ? e.timeout : 600;
  Self self = self_of(plugins);
  for (const auto& p : pipelines) {
    // The libraries of the pipeline's stages, as this process loaded them; a stage without
    // one (linked in) leaves the episodes to load every plugin.
    std::set<std::string> libs;
    bool all_found = true;
    for (const auto& s : p.stages) {
      const StageType* t = s.type;  // validation resolved it
      if (!t || !t->library || t->library->path.empty()) all_found = false;
      else libs.insert(fs::absolute(t->library->path).string());  // as the episodes would find it
    }
    if (all_found && !libs.empty())
      self.plugin_files[bench::pipeline_key(p.file)] = {libs.begin(), libs.end()};
  }
  Plan plan = make_plan(e, pipelines, self);
  const int ran = run_plan(plan, s, self);
  const std::string md = write_report(plan, s.out, report_options(o.method_gt));
  std::cout << md << "\n" << ran << " episode(s) run now; records, tables and index.html in " << s.out.string() << "\n";
  return exit_code(s.out);
}

int merge(const Opts& o) {
  if (o.out.empty()) {
    std::cerr << "error: bench merge: --out DIR is required\n";
    return kInputError;
  }
  Plan plan = read_plan(o.merge_dirs.at(0));
  std::vector<std::string> eps, tim;
  std::map<EpisodeKey, std::string> seen;
  const fs::path out = o.out;
  fs::create_directories(out);
  for (const auto& d : o.merge_dirs) {
    if (!read_plan(d).same_as(plan))
      throw std::runtime_error(d + " is a bench of other episodes than " + o.merge_dirs[0] + " (seed, trials, pipelines or scenes differ)");
    for (const auto& l : read_complete_lines(fs::path(d) / "episodes.jsonl"))
      if (auto k = key_of_line(l)) {
        auto [it, fresh] = seen.emplace(*k, l);
        if (!fresh && it->second != l) throw std::runtime_error("episode " + k->str() + " differs between shards");
        if (fresh) eps.push_back(l);
      }
    // Record folders stay where the shard wrote them; links point there.
    for (const auto& l : read_complete_lines(fs::path(d) / "timings.jsonl")) {
      auto j = nlohmann::ordered_json::parse(l);
      j["record"] = fs::relative(fs::absolute(fs::path(d) / j.value("record", "")), fs::absolute(out)).string();
      tim.push_back(j.dump() + "\n");
    }
  }
  nlohmann::json pj = plan.to_json();
  pj["shard"] = "1/1";
  write_file_atomic(out / "plan.json", pj.dump(1) + "\n");
  const size_t n = write_in_plan_order(plan, out, eps, tim);
  if (n < plan.episodes.size())
    std::cerr << "warning: " << plan.episodes.size() - n << " of " << plan.episodes.size()
              << " planned episodes are in none of the shards\n";
  std::cout << write_report(plan, out, report_options(o.method_gt)) << "\nmerged " << n << " episode(s) into "
            << out.string() << "\n";
  return n < plan.episodes.size() ? int(kEpisodeFailed) : exit_code(out);
}

}  // namespace

Command add_bench_command(CLI::App& app, PluginOptions& plugins) {
  auto* sub = app.add_subcommand("bench", "Run pipelines side by side on scenes and trials; tables, plots, index.html");
  auto o = std::make_shared<Opts>();
  sub->add_option("experiment", o->experiment, "experiment file (pipelines/experiments/*.yaml)")->check(CLI::ExistingFile);
  sub->add_option("--pipelines", o->pipelines, "pipeline files (instead of the experiment's)")->check(CLI::ExistingFile);
  sub->add_option("--scenes", o->scenes, "scene files or folders (instead of the experiment's)")->check(CLI::ExistingPath);
  sub->add_option("--trials", o->trials, "trials per scene query")->check(CLI::PositiveNumber);
  sub->add_option("--seed", o->seed, "run seed; each episode's seed hashes it with scene, query and trial")
      ->check(seed_error)
      ->each([o](const std::string&) { o->seed_given = true; });
  sub->add_option("--out", o->out, "output folder (default: runs/bench/<experiment name>)");
  sub->add_option("--jobs,-j", o->jobs, "episodes run in parallel, one process each")->check(CLI::PositiveNumber);
  sub->add_option("--shard", o->shard, "run slice I of N (1-based) of the episodes, e.g. a Slurm array task");
  sub->add_flag("--resume", o->resume, "finish an interrupted bench in --out without repeating episodes");
  sub->add_option("--timeout", o->timeout, "seconds per episode before its process is killed (default 600)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--method-gt", o->method_gt, "count all episodes, only those where no method stage read ground truth "
                                               "(none), or only those where one did (only)")
      ->check(CLI::IsMember({"all", "none", "only"}));
  sub->require_subcommand(0, 1);
  auto* m = sub->add_subcommand("merge", "Join the output folders of a bench's shards");
  m->add_option("dirs", o->merge_dirs, "shard output folders")->required()->check(CLI::ExistingDirectory);
  m->add_option("--out", o->out, "folder for the merged bench")->required();
  m->add_option("--method-gt", o->method_gt, "as for bench")->check(CLI::IsMember({"all", "none", "only"}));
  auto* r = sub->add_subcommand("report", "Rewrite the tables, plots and index.html of a bench folder");
  r->add_option("dir", o->report_dir, "bench output folder")->required()->check(CLI::ExistingDirectory);
  r->add_option("--method-gt", o->method_gt, "as for bench")->check(CLI::IsMember({"all", "none", "only"}));
  return {sub, [&plugins, o, m, r]() {
            try {
              if (m->parsed()) return merge(*o);
              if (r->parsed()) {
                std::cout << write_report(read_plan(o->report_dir), o->report_dir, report_options(o->method_gt));
                return int(kOk);
              }
              return run_bench(*o, plugins);
            } catch (const LoadError& e) {
              std::cerr << e.what();
              return int(kInputError);
            } catch (const std::exception& e) {
              std::cerr << "error: bench: " << e.what() << "\n";
              return int(kInputError);
            }
          }};
}

}  // namespace bcse::cli
