// Runs the built `bcse` (BCSE_BIN, defined by the test target) as a user would,
// stdout captured, stderr to a file.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace bcse_test {

struct CommandResult {
  int code;  ///< exit status, -1 when the command did not exit (a signal)
  std::string out;
};

/// `memory_limit` (bytes, 0 = none) applies RLIMIT_AS to the command (ulimit -v).
inline CommandResult run_bcse(const std::string& args, const std::string& err_file = "/dev/null",
                              std::size_t memory_limit = 0) {
  std::string cmd = std::string(BCSE_BIN) + " " + args + " 2>" + err_file;
  if (memory_limit) cmd = "ulimit -v " + std::to_string(memory_limit >> 10) + " && " + cmd;
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  if (!p) return {-1, out};
  std::array<char, 4096> buf{};
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace bcse_test
