// Bounds on every YAML file the project reads: only regular files (a FIFO or a
// device would block or never end), at most a file-size limit, and at most a
// node budget counted with aliases expanded (an "alias bomb" of a few hundred
// bytes stands for billions of nodes to whoever walks it).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace bcse::yaml_input {

/// Pipelines and experiment files are hand-written: a few hundred nodes.
constexpr std::uintmax_t kMaxPipelineBytes = 1u << 20;   // 1 MiB
constexpr std::size_t kMaxPipelineNodes = 100000;

/// Why `path` cannot be read as a YAML file of at most `max_bytes` (a phrase
/// such as "is a folder, expected a YAML file"), or nothing (and the text in `text`).
inline std::optional<std::string> read_text(const std::filesystem::path& path, std::uintmax_t max_bytes,
                                            std::string& text) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) return "does not exist";
  if (std::filesystem::is_directory(st)) return "is a folder, expected a YAML file";
  if (!std::filesystem::is_regular_file(st)) return "is not a regular file (a FIFO, socket or device), expected a YAML file";
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return "cannot be read: " + ec.message();
  if (size > max_bytes) {
    return "is " + std::to_string(size) + " bytes, more than the limit of " + std::to_string(max_bytes) + " bytes";
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot be opened";
  std::ostringstream ss;
  ss << in.rdbuf();
  text = ss.str();
  if (text.size() > max_bytes) return "grew past the limit of " + std::to_string(max_bytes) + " bytes while read";
  return std::nullopt;
}

/// Nodes under `n` with aliases expanded, counting stops past `budget`.
inline std::size_t count_nodes(const YAML::Node& n, std::size_t budget, std::size_t count = 0, int depth = 0) {
  if (++count > budget || depth > 200) return budget + 1;
  if (n.IsSequence()) {
    for (const auto& c : n)
      if ((count = count_nodes(c, budget, count, depth + 1)) > budget) return count;
  } else if (n.IsMap()) {
    for (const auto& kv : n) {
      if ((count = count_nodes(kv.first, budget, count, depth + 1)) > budget) return count;
      if ((count = count_nodes(kv.second, budget, count, depth + 1)) > budget) return count;
    }
  }
  return count;
}

/// The message when `root` exceeds the budget (or nests deeper than 200), else nothing.
inline std::optional<std::string> check_nodes(const YAML::Node& root, std::size_t budget) {
  if (count_nodes(root, budget) <= budget) return std::nullopt;
  return "the document has more than " + std::to_string(budget) +
         " nodes with aliases expanded, or nests deeper than 200 (an alias bomb?): refused";
}

}  // namespace bcse::yaml_input
