// bcse: list plugins, validate pipelines, run experiments.
#include "commands.hpp"
#include "common.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <iostream>

int main(int argc, char** argv) {
  using namespace bcse::cli;
  CLI::App app{"BeyondCSe: event-referential grasping with event-conditioned active perception"};
  app.set_version_flag("--version", std::string("bcse ") + BCSE_VERSION);
  app.require_subcommand(1);
  std::string log_level = "warn";
  app.add_option("--log-level", log_level, "debug, info, warn or error")
      ->check(CLI::IsMember({"debug", "info", "warn", "error"}));
  PluginOptions plugins;
  app.add_option("--plugin-path", plugins.dirs, "extra folder of plugins (repeatable)");

  std::vector<Command> commands = {add_plugins_command(app, plugins), add_validate_command(app, plugins),
                                   add_run_command(app, plugins), add_reason_command(app, plugins),
                                    add_bench_command(app, plugins)};
#ifdef BCSE_HAVE_WORLD
  commands.push_back(add_scene_command(app));
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);  // prints help or the error
    return code == 0 ? kOk : kInputError;
  }
  auto logger = spdlog::stderr_color_mt("bcse");
  logger->set_pattern("%^%l%$: %v");
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(log_level));
  for (const auto& c : commands)
    if (c.sub->parsed()) {
      try {
        return c.run();
      } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kInputError;
      }
    }
  return kInputError;
}
