// bcse run [PIPELINE] [--scene FILE] [--seed N] [--out DIR] [--set k=v]...
#include "commands.hpp"
#include "common.hpp"

#include "bcse/framework/episode_log.hpp"
#include "bcse/framework/scheduler.hpp"

#include <nlohmann/json.hpp>

#include <cctype>
#include <iostream>

namespace bcse::cli {

namespace {
/// A file name from a pipeline's name: letters, digits, '-', '_' and '.' kept,
/// anything else (a '/', "..") replaced by '_', never hidden or empty.
std::string safe_folder_name(const std::string& name) {
  std::string out;
  for (unsigned char c : name) out += std::isalnum(c) || c == '-' || c == '_' || c == '.' ? char(c) : '_';
  while (!out.empty() && out.front() == '.') out.front() = '_';
  if (out.size() > 100) out.resize(100);
  return out.empty() ? std::string("run") : out;
}

const char* status_word(EpisodeResult::Status s) {
  return s == EpisodeResult::Status::Success ? "success" : s == EpisodeResult::Status::Failed ? "failed" : "error";
}
}  // namespace

Command add_run_command(CLI::App& app, PluginOptions& plugins) {
  auto* sub = app.add_subcommand("run", "Run a pipeline on every episode of a scene; write run records");
  struct Opts {
    std::string pipeline, scene, out, query;
    int trial = 0;
    bool list = false;
    std::uint64_t seed = 0;
    int episodes = 0;
    std::vector<std::string> sets;
    std::vector<std::string> plugin_files;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  sub->add_option("pipeline", o->pipeline, "pipeline file (default: the main job, pipelines/main.yaml)")
      ->check(CLI::ExistingFile);
  sub->add_option("--scene", o->scene, "scene file, scene folder or recording (default: the driver's built-in scene)");
  sub->add_option("--seed", o->seed, "run seed; the same seed gives the same results")->check(seed_error);
  sub->add_option("--out", o->out, "folder for run.json and results.json (default: runs/<pipeline name>)");
  sub->add_option("--episodes", o->episodes, "run at most this many episodes")->check(CLI::NonNegativeNumber);
  sub->add_option("--set", o->sets, "override stage.param=value, loop.budget=N or PARAM=value (a pipeline param; repeatable)");
  sub->add_flag("--json", o->json, "print results.json on stdout");
  sub->add_option("--query", o->query, "run only the episodes of this query id");
  sub->add_option("--trial", o->trial, "trial number, part of each episode's seed (bcse bench sets it)")
      ->check(CLI::NonNegativeNumber);
  // For bcse bench: print the episodes (scene, query, instruction) as JSON lines; run nothing.
  sub->add_flag("--list-episodes", o->list)->group("");
  // For bcse bench: load only these libraries (those the pipeline's stages come from, which the
  // bench has loaded and checked): opening every plugin with its dependencies costs each
  // episode process about 0.3 s of symbol binding.
  sub->add_option("--plugin-file", o->plugin_files)->group("")->check(CLI::ExistingFile);
  return {sub, [&plugins, o]() {
            std::vector<Override> overrides;
            if (!parse_overrides(o->sets, overrides)) return int(kInputError);
            const std::filesystem::path file = o->pipeline.empty() ? default_pipeline() : std::filesystem::path(o->pipeline);
            Registry reg;
            Pipeline p;
            PluginOptions only = plugins;
            only.files = o->plugin_files;
            if (!load_runnable(file, overrides, only, reg, p)) return int(kInputError);
            RunOptions ro;
            ro.seed = o->seed;
            ro.scene = o->scene;
            ro.max_episodes = o->episodes;
            ro.trial = o->trial;
            std::vector<EpisodeSpec> listed;
            if (o->list) {
              ro.select = [&listed](const EpisodeSpec& e) {
                listed.push_back(e);
                return false;
              };
              try {
                run_pipeline(p, reg, ro);
              } catch (const SetupError& e) {
                std::cerr << "error: " << e.what() << "\n";
                return int(kInputError);
              }
              for (const auto& e : listed)
                std::cout << nlohmann::json{{"scene", e.scene}, {"query", e.query}, {"instruction", e.instruction}}.dump()
                          << "\n";
              return int(kOk);
            }
            if (!o->query.empty()) ro.select = [q = o->query](const EpisodeSpec& e) { return e.query == q; };
            // The default folder stays inside runs/ whatever the pipeline's name says.
            ro.out_dir = o->out.empty() ? std::filesystem::path("runs") /
                                              safe_folder_name(p.name.empty() ? file.stem().string() : p.name)
                                        : std::filesystem::path(o->out);
            ro.guard_process = true;
            RunSummary s;
            try {
              // One line per finished episode, as bcse bench writes them.
              s = run_pipeline(p, reg, ro, [&](const EpisodeResult& r) {
                const EpisodeLine line = episode_line(p, r, ro.trial);
                append_line(ro.out_dir / "episodes.jsonl", to_jsonl(line));
                append_line(ro.out_dir / "timings.jsonl",
                            timing_line(line.key, r, ro.out_dir / ("episode-" + std::to_string(r.spec.index))));
                std::cerr << "episode " << r.spec.index << " " << (r.spec.query.empty() ? "" : r.spec.query + " ")
                          << status_word(r.status) << (r.cause.empty() ? "" : ": " + r.cause) << "\n";
              });
            } catch (const SetupError& e) {
              std::cerr << "error: " << e.what() << "\n";
              return int(kInputError);
            }
            if (o->json) std::cout << s.results_json;
            else
              std::cout << p.name << ": " << s.succeeded << " of " << s.episodes.size() << " episodes succeeded, "
                        << s.failed << " failed, " << s.errors << " errors; records in " << ro.out_dir.string() << "\n";
            return s.succeeded == static_cast<int>(s.episodes.size()) ? int(kOk) : int(kEpisodeFailed);
          }};
}

}  // namespace bcse::cli
