#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace bcse::cli {

struct PluginOptions;
/// A subcommand and the function that runs it once parsed.
struct Command {
  CLI::App* sub;
  std::function<int()> run;
};
Command add_plugins_command(CLI::App& app, PluginOptions& plugins);
Command add_validate_command(CLI::App& app, PluginOptions& plugins);
Command add_run_command(CLI::App& app, PluginOptions& plugins);
Command add_reason_command(CLI::App& app, PluginOptions& plugins);
Command add_bench_command(CLI::App& app, PluginOptions& plugins);
#ifdef BCSE_HAVE_WORLD
Command add_scene_command(CLI::App& app);
#endif

}  // namespace bcse::cli
