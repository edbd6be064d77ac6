#include "bcse/framework/episode_log.hpp"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace bcse {
namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

std::uint64_t fnv1a(std::string_view s, std::uint64_t h) {
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}
std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

const char* status_name(EpisodeResult::Status s) {
  switch (s) {
    case EpisodeResult::Status::Success: return "success";
    case EpisodeResult::Status::Failed: return "failed";
    case EpisodeResult::Status::Error: return "error";
  }
  return "error";
}

// Metric stages score the episode against the truth; everything else is the method.
bool is_evaluation(const Pipeline& p, const std::string& instance) {
  const StageDecl* d = p.stage(instance);
  return d && d->plugin.rfind("metric.", 0) == 0;
}

std::string scene_name(const std::string& scene) { return scene.empty() ? std::string() : fs::path(scene).filename().string(); }

}  // namespace

std::uint64_t episode_seed(std::uint64_t run_seed, std::string_view scene, std::string_view query, int trial) {
  // Separators keep ("ab","c") and ("a","bc") apart.
  std::uint64_t h = fnv1a(scene, 1469598103934665603ull);
  h = fnv1a(std::string_view("\x1f", 1), h);
  h = fnv1a(query, h);
  return splitmix(splitmix(run_seed) ^ splitmix(h ^ splitmix(static_cast<std::uint64_t>(trial) + 1)));
}

std::string EpisodeKey::str() const {
  return pipeline + " " + (scene.empty() ? std::string("-") : scene) + (query.empty() ? "" : "/" + query) + " #" +
         std::to_string(trial);
}

EpisodeLine episode_line(const Pipeline& p, const EpisodeResult& r, int trial) {
  EpisodeLine l;
  l.key = {p.name.empty() ? p.file.stem().string() : p.name, scene_name(r.spec.scene), r.spec.query, trial};
  l.instruction = r.spec.instruction;
  l.seed = r.spec.seed;
  l.status = status_name(r.status);
  l.cause = r.cause;
  l.values_json = r.values_json.empty() ? "{}" : r.values_json;
  for (const auto& reader : r.ground_truth_readers)
    (is_evaluation(p, reader) ? l.evaluation_ground_truth : l.method_ground_truth).push_back(reader);
  return l;
}

EpisodeLine unfinished_line(EpisodeKey key, std::string instruction, std::uint64_t seed, std::string cause) {
  EpisodeLine l;
  l.key = std::move(key);
  l.instruction = std::move(instruction);
  l.seed = seed;
  l.status = "error";
  l.cause = std::move(cause);
  return l;
}

std::string to_jsonl(const EpisodeLine& l) {
  ordered_json values = ordered_json::parse(l.values_json);
  auto value = [&](const char* k) { return values.contains(k) ? values[k] : ordered_json(); };
  ordered_json results = ordered_json::object();
  for (const auto& k : kResultKeys) results[k] = value(k.c_str());
  // A finished episode's success is the pipeline's own verdict, recorded or not.
  if (results["success"].is_null() && l.status != "error") results["success"] = l.status == "success";
  ordered_json j;
  j["pipeline"] = l.key.pipeline;
  j["scene"] = l.key.scene;
  j["query"] = l.key.query;
  j["trial"] = l.key.trial;
  j["seed"] = l.seed;
  j["instruction"] = l.instruction;
  j["status"] = l.status;
  j["cause"] = l.cause;
  j["results"] = results;
  j["p_star"] = value("point");
  j["distance"] = value("distance");
  j["used_ground_truth"] = !l.method_ground_truth.empty();
  j["method_ground_truth"] = l.method_ground_truth;
  j["evaluation_ground_truth"] = l.evaluation_ground_truth;
  j["values"] = values;
  return j.dump() + "\n";
}

std::optional<EpisodeKey> key_of_line(std::string_view line) {
  if (line.empty() || line.back() != '\n') return std::nullopt;
  auto j = nlohmann::json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  try {
    return EpisodeKey{j.at("pipeline").get<std::string>(), j.at("scene").get<std::string>(),
                      j.at("query").get<std::string>(), j.at("trial").get<int>()};
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

std::string timing_line(const EpisodeKey& key, const EpisodeResult& r, const fs::path& record_dir) {
  ordered_json j;
  j["pipeline"] = key.pipeline;
  j["scene"] = key.scene;
  j["query"] = key.query;
  j["trial"] = key.trial;
  j["ms"] = r.millis;
  auto values = ordered_json::parse(r.values_json.empty() ? "{}" : r.values_json);
  j["camera_path_length"] = values.contains("camera_path_length") ? values["camera_path_length"] : ordered_json();
  ordered_json steps = ordered_json::array();
  for (const auto& s : r.steps) steps.push_back({{"step", s.path}, {"op", s.stage + "." + s.op}, {"ms", s.millis}});
  j["steps"] = steps;
  ordered_json resets = ordered_json::object();
  for (const auto& [stage, ms] : r.reset_millis) resets[stage] = ms;
  j["reset_ms"] = resets;
  j["record"] = record_dir.string();
  return j.dump() + "\n";
}

void append_line(const fs::path& file, std::string_view line) {
  if (line.empty() || line.back() != '\n') throw std::logic_error("append_line: not a complete line");
  int fd = ::open(file.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot open " + file.string() + ": " + std::strerror(errno));
  ssize_t n;
  do n = ::write(fd, line.data(), line.size());
  while (n < 0 && errno == EINTR);
  int err = errno;
  ::close(fd);
  if (n != static_cast<ssize_t>(line.size()))
    throw std::runtime_error("cannot append to " + file.string() + ": " + (n < 0 ? std::strerror(err) : "short write"));
}

std::vector<std::string> read_complete_lines(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<std::string> lines;
  if (!in) return lines;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t start = 0;
  for (size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1)
    lines.push_back(text.substr(start, nl + 1 - start));
  return lines;
}

std::size_t drop_partial_tail(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) return 0;
  std::size_t complete = 0;
  for (const auto& l : read_complete_lines(file)) complete += l.size();
  const auto size = fs::file_size(file);
  if (size == complete) return 0;
  fs::resize_file(file, complete);
  return size - complete;
}

void write_file_atomic(const fs::path& file, std::string_view text) {
  fs::path tmp = file;
  tmp += ".tmp";
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + tmp.string() + ": " + std::strerror(errno));
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw std::runtime_error("cannot write " + tmp.string() + ": " + std::strerror(err));
    }
    done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot write " + tmp.string() + ": " + std::strerror(err));
  }
  if (::rename(tmp.c_str(), file.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot replace " + file.string() + ": " + std::strerror(err));
  }
}

}  // namespace bcse
