// Shared pieces of the bcse subcommands.
#pragma once

#include "bcse/framework/loader.hpp"
#include "bcse/framework/pipeline.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace bcse::cli {

enum Exit { kOk = 0, kEpisodeFailed = 1, kInputError = 2 };

/// Extra plugin folders from --plugin-path.
struct PluginOptions {
  std::vector<std::string> dirs;
  /// When set, these libraries only: no folder is searched (`bcse run --plugin-file`, which
  /// bcse bench gives its episodes after loading and checking every plugin itself).
  std::vector<std::string> files;
};

/// Loads plugins from the default path plus `extra`; prints every broken plugin
/// (path and reason) to stderr. Returns false if any plugin failed.
/// `probe`: open each library in a child process first (validate, plugins), so a
/// library that crashes, exits or hangs while loading is named, not fatal.
bool load_all(Registry& reg, const PluginOptions& opts, const std::vector<std::filesystem::path>& extra = {},
              bool probe = false);

/// `--set key=value` strings to overrides; prints the bad ones and returns false.
bool parse_overrides(const std::vector<std::string>& sets, std::vector<Override>& out);

/// Parses `file` with `overrides`, loads the plugins it needs and validates it;
/// prints what is wrong (located) and returns false, the pipeline untouched.
bool load_runnable(const std::filesystem::path& file, const std::vector<Override>& overrides,
                   const PluginOptions& plugins, Registry& reg, Pipeline& out);

/// Why `text` is not a seed (a decimal integer in [0, 2^64)); empty when it is.
/// For CLI11's check(): its own integer parse wraps 2^64 and above.
std::string seed_error(const std::string& text);

/// The pipeline the main job runs when none is given.
std::filesystem::path default_pipeline();

}  // namespace bcse::cli
