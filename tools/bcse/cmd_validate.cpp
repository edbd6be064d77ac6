// bcse validate FILE...: exit 0 only if every pipeline file is valid.
#include "commands.hpp"
#include "common.hpp"

#include "bench/experiment.hpp"

#include <iostream>

namespace bcse::cli {

Command add_validate_command(CLI::App& app, PluginOptions& plugins) {
  auto* sub = app.add_subcommand("validate", "Check pipeline and experiment files; report every error with file:line:column");
  struct Opts {
    std::vector<std::string> files;
    std::vector<std::string> sets;
    bool print = false;
  };
  auto o = std::make_shared<Opts>();
  sub->add_option("files", o->files, "pipeline files")->required()->check(CLI::ExistingFile);
  sub->add_option("--set", o->sets, "override stage.param=value, loop.budget=N or PARAM=value (a pipeline param)");
  sub->add_flag("--print", o->print, "print each resolved pipeline as YAML on stdout");
  return {sub, [&plugins, o]() {
            std::vector<Override> overrides;
            if (!parse_overrides(o->sets, overrides)) return int(kInputError);
            Registry reg;
            bool plugins_ok = load_all(reg, plugins, {}, true);
            bool all_ok = plugins_ok;
            for (const auto& f : o->files) {
              try {
                if (bench::is_experiment_file(f)) {  // an experiment: its own keys, then every pipeline it names
                  bench::load_experiment_pipelines(bench::parse_experiment(f), reg);
                  std::cerr << f << ": ok\n";
                  continue;
                }
                Pipeline p = parse_pipeline(f, overrides);
                if (!p.plugin_path.empty() && !load_all(reg, {}, p.plugin_path, true)) all_ok = false;
                validate_pipeline(p, reg);
                if (o->print) std::cout << to_yaml(p);
                std::cerr << f << ": ok\n";
              } catch (const LoadError& e) {
                std::cerr << e.what();
                all_ok = false;
              }
            }
            return all_ok ? int(kOk) : int(kInputError);
          }};
}

}  // namespace bcse::cli
