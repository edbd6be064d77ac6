// bcse run [PIPELINE] [--scene FILE] [--seed N] [--out DIR] [--set k=v]...
#include "commands.hpp"
#include "common.hpp"

#include "bcse/framework/scheduler.hpp"

#include <iostream>

namespace bcse::cli {

namespace {
const char* status_word(EpisodeResult::Status s) {
  return s == EpisodeResult::Status::Success ? "success" : s == EpisodeResult::Status::Failed ? "failed" : "error";
}
}  // namespace

Command add_run_command(CLI::App& app, PluginOptions& plugins) {
  auto* sub = app.add_subcommand("run", "Run a pipeline on every episode of a scene; write run records");
  struct Opts {
    std::string pipeline, scene, out;
    std::uint64_t seed = 0;
    int episodes = 0;
    std::vector<std::string> sets;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  sub->add_option("pipeline", o->pipeline, "pipeline file (default: the main job, pipelines/main.yaml)")
      ->check(CLI::ExistingFile);
  sub->add_option("--scene", o->scene, "scene file, scene folder or recording (default: the driver's built-in scene)");
  sub->add_option("--seed", o->seed, "run seed; the same seed gives the same results");
  sub->add_option("--out", o->out, "folder for run.json and results.json (default: runs/<pipeline name>)");
  sub->add_option("--episodes", o->episodes, "run at most this many episodes")->check(CLI::NonNegativeNumber);
  sub->add_option("--set", o->sets, "override stage.param=value, loop.budget=N or PARAM=value (a pipeline param; repeatable)");
  sub->add_flag("--json", o->json, "print results.json on stdout");
  return {sub, [&plugins, o]() {
            std::vector<Override> overrides;
            if (!parse_overrides(o->sets, overrides)) return int(kInputError);
            const std::filesystem::path file = o->pipeline.empty() ? default_pipeline() : std::filesystem::path(o->pipeline);
            Registry reg;
            Pipeline p;
            try {
              p = parse_pipeline(file, overrides);
              bool ok = load_all(reg, plugins, p.plugin_path);
              validate_pipeline(p, reg);
              if (!ok) return int(kInputError);
            } catch (const LoadError& e) {
              std::cerr << e.what();
              return int(kInputError);
            }
            RunOptions ro;
            ro.seed = o->seed;
            ro.scene = o->scene;
            ro.max_episodes = o->episodes;
            ro.out_dir = o->out.empty() ? std::filesystem::path("runs") / (p.name.empty() ? file.stem().string() : p.name)
                                        : std::filesystem::path(o->out);
            RunSummary s;
            try {
              s = run_pipeline(p, reg, ro, [](const EpisodeResult& r) {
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
