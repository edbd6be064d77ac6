// Scratch files for framework tests. ctest runs every test as its own process,
// in parallel, so each process writes under its own folder: a file rewritten by
// one test while another parses it was a flaky failure.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace bcse::test {

inline std::filesystem::path write_temp(const std::string& group, const std::string& name, const std::string& text) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / (group + "-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

}  // namespace bcse::test
