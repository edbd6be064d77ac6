#include "common.hpp"

#include "bcse/framework/data_dir.hpp"

#include <charconv>
#include <cstdint>
#include <iostream>

namespace bcse::cli {
namespace fs = std::filesystem;

bool load_all(Registry& reg, const PluginOptions& opts, const std::vector<fs::path>& extra, bool probe) {
  std::vector<fs::path> dirs;
  if (!opts.files.empty()) {
    dirs.assign(opts.files.begin(), opts.files.end());
  } else {
    dirs = default_plugin_path();
    for (const auto& d : opts.dirs) dirs.emplace_back(d);
    for (const auto& d : extra) dirs.push_back(d);
  }
  auto errors = load_plugins(dirs, reg, LoadOptions{.probe = probe});
  for (const auto& e : errors) std::cerr << "error: broken plugin " << e.str() << "\n";
  return errors.empty();
}

bool load_runnable(const std::filesystem::path& file, const std::vector<Override>& overrides,
                   const PluginOptions& plugins, Registry& reg, Pipeline& out) {
  try {
    Pipeline p = parse_pipeline(file, overrides);
    const bool ok = load_all(reg, plugins, p.plugin_path);
    validate_pipeline(p, reg);
    if (!ok) return false;
    out = std::move(p);
    return true;
  } catch (const LoadError& e) {
    std::cerr << e.what();
    return false;
  }
}

std::string seed_error(const std::string& text) {
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || r.ec != std::errc() || r.ptr != end) {
    return "a seed is a whole number from 0 to 18446744073709551615, not '" + text + "'";
  }
  return {};
}

bool parse_overrides(const std::vector<std::string>& sets, std::vector<Override>& out) {
  bool ok = true;
  for (const auto& s : sets) {
    auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "error: --set " << s << ": expected stage.param=value, loop.budget=N or PARAM=value\n";
      ok = false;
      continue;
    }
    out.push_back({s.substr(0, eq), s.substr(eq + 1)});
  }
  return ok;
}

// Installed: <prefix>/share/bcse/pipelines; build tree: build/share/bcse/pipelines (bcse/framework/data_dir.hpp).
fs::path default_pipeline() { return data_file("pipelines/main.yaml"); }

}  // namespace bcse::cli
