#include "bcse/framework/loader.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <dlfcn.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <sstream>

#ifndef BCSE_INSTALL_PLUGIN_DIR
#define BCSE_INSTALL_PLUGIN_DIR "/usr/local/lib/bcse/plugins"
#endif

namespace bcse {
namespace fs = std::filesystem;

namespace {

// Collects a plugin's registrations so that a plugin that fails halfway adds nothing.
class Staging : public Registrar {
 public:
  void add_stage(StageSpec spec, StageFactory factory) override {
    entries.emplace_back(std::move(spec), std::move(factory));
  }
  std::vector<std::pair<StageSpec, StageFactory>> entries;
};

fs::path executable_dir() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}


}  // namespace

std::vector<fs::path> default_plugin_path() {
  std::vector<fs::path> dirs;
  if (fs::path exe = executable_dir(); !exe.empty()) dirs.push_back(exe.parent_path() / "lib" / "bcse" / "plugins");
  dirs.emplace_back(BCSE_INSTALL_PLUGIN_DIR);
  if (const char* env = std::getenv("BCSE_PLUGIN_PATH")) {
    std::stringstream ss(env);
    for (std::string item; std::getline(ss, item, ':');)
      if (!item.empty()) dirs.emplace_back(item);
  }
  return dirs;
}

bool load_plugin(const fs::path& file, Registry& registry, PluginLoadError& error) {
  error = {file, ""};
  // Never unloaded: stages, their vtables and factories stay valid for the process.
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (!handle) {
    const char* e = dlerror();
    error.reason = std::string("cannot open: ") + (e ? e : "unknown error");
    return false;
  }
  using Entry = const bcse_plugin_descriptor* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(handle, "bcse_plugin_entry"));
  if (!entry) {
    error.reason = "not a BeyondCSe plugin: no symbol 'bcse_plugin_entry' (use BCSE_PLUGIN in one source file)";
    return false;
  }
  const bcse_plugin_descriptor* d = nullptr;
  try {
    d = entry();
  } catch (...) {
    error.reason = "bcse_plugin_entry threw an exception";
    return false;
  }
  if (!d) {
    error.reason = "bcse_plugin_entry returned no descriptor";
    return false;
  }
  // Only the first field is read before the version is known to match.
  if (d->abi_version != BCSE_ABI_VERSION) {
    error.reason = "plugin ABI version " + std::to_string(d->abi_version) + ", but this core speaks version " +
                   std::to_string(BCSE_ABI_VERSION) + "; rebuild the plugin against this SDK";
    return false;
  }
  const std::string fp = d->build_fingerprint ? d->build_fingerprint : "";
  if (fp != BCSE_BUILD_FINGERPRINT) {
    error.reason = "build fingerprint '" + fp + "' does not match the core's '" BCSE_BUILD_FINGERPRINT
                   "'; rebuild the plugin against this SDK";
    return false;
  }
  if (!d->name || !*d->name || !d->register_stages) {
    error.reason = "descriptor has no name or no register function";
    return false;
  }
  Staging staging;
  try {
    d->register_stages(&staging);
  } catch (const std::exception& e) {
    error.reason = std::string("registering stages threw: ") + e.what();
    return false;
  } catch (...) {
    error.reason = "registering stages threw a non-standard exception";
    return false;
  }
  // All or nothing: every stage is checked before the first is registered.
  std::set<std::string> staged;
  for (const auto& [spec, f] : staging.entries) {
    try {
      Registry::check_spec(spec, f);
    } catch (const std::exception& e) {
      error.reason = e.what();
      return false;
    }
    if (!staged.insert(spec.type).second) {
      error.reason = "stage type '" + spec.type + "' is registered twice by this library";
      return false;
    }
    if (const StageType* prev = registry.find(spec.type)) {
      std::string other = prev->library && !prev->library->path.empty() ? prev->library->path.string()
                                                                         : std::string("a statically linked library");
      error.reason = "stage type '" + spec.type + "' is already registered by " + other +
                     "; two plugins cannot register the same name";
      return false;
    }
  }
  registry.begin_library({d->name, d->version ? d->version : "", fp, file});
  try {
    for (auto& [spec, f] : staging.entries) registry.add_stage(std::move(spec), std::move(f));
  } catch (const std::exception& e) {
    registry.end_library();
    error.reason = e.what();
    return false;
  }
  registry.end_library();
  return true;
}

std::optional<std::string> probe_plugin(const fs::path& file, int timeout_ms) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return std::nullopt;  // cannot probe: load as before
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return std::nullopt;
  }
  if (pid == 0) {
    ::close(fds[0]);
    Registry scratch;
    PluginLoadError ignored;
    (void)load_plugin(file, scratch, ignored);  // a refusal is reported by the parent's own load
    const char ok = 'k';
    (void)!::write(fds[1], &ok, 1);
    ::_exit(0);  // no exit handlers, no static destructors of the library
  }
  ::close(fds[1]);
  char got = 0;
  pollfd pfd{fds[0], POLLIN, 0};
  const int ready = ::poll(&pfd, 1, timeout_ms);
  const bool finished = ready > 0 && ::read(fds[0], &got, 1) == 1 && got == 'k';
  ::close(fds[0]);
  if (ready == 0) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (finished) return std::nullopt;
  if (ready == 0) return "hung while loading (killed after " + std::to_string(timeout_ms / 1000) + " s); not opened";
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return "crashed while loading (signal " + std::to_string(sig) + ", " + ::strsignal(sig) +
           ") in its static constructors or registration; not opened";
  }
  if (WIFEXITED(status)) {
    return "called exit(" + std::to_string(WEXITSTATUS(status)) +
           ") while loading (in its static constructors or registration); not opened";
  }
  return "ended abnormally while loading; not opened";
}

std::vector<PluginLoadError> load_plugins(const std::vector<fs::path>& dirs, Registry& registry) {
  return load_plugins(dirs, registry, LoadOptions{});
}

std::vector<PluginLoadError> load_plugins(const std::vector<fs::path>& dirs, Registry& registry,
                                          const LoadOptions& options) {
  std::vector<PluginLoadError> errors;
  for (const auto& dir : dirs) {
    std::error_code ec;
    std::vector<fs::path> files;
    if (fs::is_regular_file(dir, ec)) {
      files.push_back(dir);
    } else if (fs::is_directory(dir, ec)) {
      for (const auto& e : fs::directory_iterator(dir, ec))
        if (e.path().extension() == ".so") files.push_back(e.path());
      std::sort(files.begin(), files.end());  // load order must not depend on the file system
    }
    for (const auto& f : files) {
      fs::path canon = fs::weakly_canonical(f, ec);
      bool known = false;
      for (const auto& lib : registry.libraries())
        if (!lib->path.empty() && fs::weakly_canonical(lib->path, ec) == canon) known = true;
      if (known) continue;
      PluginLoadError err;
      if (options.probe) {
        if (auto why = probe_plugin(f, options.probe_timeout_ms)) {
          errors.push_back({f, *why});
          continue;
        }
      }
      if (!load_plugin(f, registry, err)) errors.push_back(err);
    }
  }
  return errors;
}

}  // namespace bcse
