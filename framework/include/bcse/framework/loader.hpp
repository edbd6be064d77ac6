// Finds and opens plugin shared objects.
#pragma once

#include "bcse/framework/registry.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace bcse {

struct PluginLoadError {
  std::filesystem::path path;
  std::string reason;
  std::string str() const { return path.string() + ": " + reason; }
};

/// The default search path, in order: the build tree or install prefix beside
/// the running executable (../lib/bcse/plugins), the configured install
/// directory, then every entry of BCSE_PLUGIN_PATH (colon-separated).
std::vector<std::filesystem::path> default_plugin_path();

/// Opens one plugin (RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE; never closed),
/// checks its ABI version and build fingerprint, then registers its stages.
/// Returns false and fills `error` on any failure; the registry is unchanged
/// for stages of a failed plugin.
bool load_plugin(const std::filesystem::path& file, Registry& registry, PluginLoadError& error);

/// Loads every *.so in the given folders (a file entry is loaded itself).
/// Folders that do not exist are skipped; a library already loaded is not
/// loaded twice. Returns the failures.
std::vector<PluginLoadError> load_plugins(const std::vector<std::filesystem::path>& dirs, Registry& registry);

/// Opening a library runs its code (static constructors, then the entry and
/// the registration). With `probe`, each library is first opened in a child
/// process (as GStreamer's plugin scanner does): one that crashes, calls exit()
/// or hangs there is reported by name and never opened in this process.
struct LoadOptions {
  bool probe = false;
  int probe_timeout_ms = 20000;
};
std::vector<PluginLoadError> load_plugins(const std::vector<std::filesystem::path>& dirs, Registry& registry,
                                          const LoadOptions& options);

/// Opens `file` in a forked child up to its registration; why the child did
/// not finish ("crashed ...", "called exit(0) ...", "hung ..."), or nothing.
std::optional<std::string> probe_plugin(const std::filesystem::path& file, int timeout_ms = 20000);

}  // namespace bcse
