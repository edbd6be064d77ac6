#include "run_record.hpp"

#include "value_json.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <set>

namespace bcse {
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const char* status_name(EpisodeResult::Status s) {
  switch (s) {
    case EpisodeResult::Status::Success: return "success";
    case EpisodeResult::Status::Failed: return "failed";
    case EpisodeResult::Status::Error: return "error";
  }
  return "?";
}

json episode_json(const EpisodeResult& e, bool with_timing) {
  json j = {{"index", e.spec.index},
            {"scene", fs::path(e.spec.scene).filename().string()},
            {"query", e.spec.query},
            {"instruction", e.spec.instruction},
            {"seed", e.spec.seed},
            {"status", status_name(e.status)},
            {"cause", e.cause},
            {"used_ground_truth", !e.ground_truth_readers.empty()},
            {"ground_truth_readers", e.ground_truth_readers},
            {"values", json::parse(e.values_json)}};
  json steps = json::array();
  for (const auto& s : e.steps) {
    json sj = {{"step", s.path}, {"stage", s.stage}, {"op", s.op}, {"iteration", s.iteration}, {"ok", s.ok}};
    if (!s.iterations.empty()) sj["iterations"] = s.iterations;
    if (!s.ok) sj["error"] = s.error;
    if (with_timing) sj["ms"] = s.millis;
    steps.push_back(sj);
  }
  j["steps"] = steps;
  json loops = json::array();
  for (const auto& l : e.loops)
    loops.push_back({{"step", l.path}, {"loop", l.name}, {"iterations", l.iterations}, {"stopped", l.stopped}});
  j["loops"] = loops;
  if (with_timing) {
    j["scene_path"] = e.spec.scene;
    j["ms"] = e.millis;
  }
  return j;
}

json stages_json(const Pipeline& p) {
  json st = json::object();
  for (const auto& d : p.stages) {
    json params = json::object();
    for (const auto& [k, v] : d.resolved.values()) params[k] = param_to_json(v);
    st[d.name] = {{"plugin", d.plugin}, {"params", params}};
  }
  return st;
}

}  // namespace

std::string results_json(const Pipeline& p, const RunOptions& opt, const RunSummary& s) {
  json j = {{"pipeline", p.name}, {"seed", opt.seed}, {"stages", stages_json(p)}};
  json eps = json::array();
  for (const auto& e : s.episodes) eps.push_back(episode_json(e, false));
  j["episodes"] = eps;
  j["summary"] = {{"episodes", s.episodes.size()}, {"succeeded", s.succeeded}, {"failed", s.failed}, {"errors", s.errors}};
  return j.dump(2) + "\n";
}

void write_run_record(const Pipeline& p, const Registry&, const RunOptions& opt, const RunSummary& s) {
  fs::create_directories(opt.out_dir);
  json j;
  j["bcse_version"] = BCSE_SDK_VERSION;
  j["pipeline"] = {{"name", p.name}, {"description", p.description}, {"file", p.file.string()}};
  json chain = json::array();
  for (const auto& c : p.chain) chain.push_back(c.string());
  j["pipeline"]["chain"] = chain;
  j["pipeline"]["stages"] = stages_json(p);
  j["pipeline"]["resolved_yaml"] = to_yaml(p);
  json plugins = json::object();
  std::set<const PluginLibrary*> libs;
  for (const auto& d : p.stages)
    if (d.type && d.type->library) libs.insert(d.type->library);
  for (const auto* lib : libs)
    plugins[lib->name] = {{"version", lib->version}, {"fingerprint", lib->fingerprint}, {"path", lib->path.string()}};
  j["plugins"] = plugins;
  j["seed"] = opt.seed;
  j["scene"] = opt.scene;
  json eps = json::array();
  for (const auto& e : s.episodes) eps.push_back(episode_json(e, true));
  j["episodes"] = eps;
  j["summary"] = {{"episodes", s.episodes.size()}, {"succeeded", s.succeeded}, {"failed", s.failed}, {"errors", s.errors}};
  std::ofstream(opt.out_dir / "run.json") << j.dump(2) << "\n";
  std::ofstream(opt.out_dir / "results.json") << s.results_json;
}

}  // namespace bcse
