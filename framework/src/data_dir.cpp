#include "bcse/framework/data_dir.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#ifndef BCSE_DATA_FROM_LIBDIR
#define BCSE_DATA_FROM_LIBDIR "../share/bcse"
#endif

namespace bcse {
namespace fs = std::filesystem;

std::vector<fs::path> data_dirs() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("BCSE_DATA_DIR"); env && *env) dirs.emplace_back(env);
  Dl_info info{};
  // This function's own library: libbcse_core, wherever it was installed or built.
  if (dladdr(reinterpret_cast<const void*>(&data_dirs), &info) && info.dli_fname) {
    std::error_code ec;
    fs::path lib = fs::canonical(info.dli_fname, ec);
    if (ec) lib = info.dli_fname;
    const fs::path libdir = lib.parent_path();
    // The install's relative layout (GNUInstallDirs: lib/ or lib/<multiarch>/), then the build tree's.
    for (const char* rel : {BCSE_DATA_FROM_LIBDIR, "../share/bcse"}) {
      fs::path d = (libdir / rel).lexically_normal();
      if (std::find(dirs.begin(), dirs.end(), d) == dirs.end()) dirs.push_back(d);
    }
  }
  return dirs;
}

fs::path data_file(const fs::path& relative) {
  std::string looked;
  for (const auto& d : data_dirs()) {
    std::error_code ec;
    if (fs::exists(d / relative, ec)) return d / relative;
    looked += (looked.empty() ? "" : ", ") + d.string();
  }
  throw std::runtime_error("the project's file '" + relative.string() + "' is in none of its data folders (" +
                           (looked.empty() ? "none found" : looked) +
                           "); install the project (cmake --install) or set BCSE_DATA_DIR");
}

}  // namespace bcse
