// Where the project's shipped files are: scenes/, models/ (the robot's URDF),
// pipelines/ and bench_plots.py, all under one folder found from the location
// of libbcse_core itself, so that an installed `bcse` and a build tree work the
// same way and no source path is compiled in:
//   installed:  <prefix>/lib/libbcse_core.so  ->  <prefix>/share/bcse
//   build tree: build/lib/libbcse_core.so     ->  build/share/bcse (links into the sources)
// BCSE_DATA_DIR, when set, is looked in first.
#pragma once

#include <filesystem>
#include <vector>

namespace bcse {

/// The folders data_file() looks in, in order.
std::vector<std::filesystem::path> data_dirs();

/// `relative` (e.g. "scenes/default.yaml") in the first data folder that has it;
/// throws std::runtime_error naming the file and every folder it looked in.
std::filesystem::path data_file(const std::filesystem::path& relative);

}  // namespace bcse
