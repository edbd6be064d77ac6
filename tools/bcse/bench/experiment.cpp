#include "experiment.hpp"

#include "bcse/framework/yaml_input.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>

namespace bcse::bench {
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kKeys = {"bcse", "name", "description", "pipelines", "scenes", "trials", "seed", "timeout"};

Loc loc_of(const fs::path& file, const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return {file.string(), m.line + 1, m.column + 1};
}

std::vector<std::pair<std::string, Loc>> string_list(const fs::path& file, const YAML::Node& n, const char* what,
                                                     Diagnostics& d) {
  std::vector<std::pair<std::string, Loc>> out;
  if (!n.IsSequence()) {
    d.error(loc_of(file, n), std::string("expected a list of ") + what);
    return out;
  }
  for (const auto& item : n) {
    if (!item.IsScalar() || item.Scalar().empty()) d.error(loc_of(file, item), std::string("expected one of ") + what);
    else out.emplace_back(item.Scalar(), loc_of(file, item));
  }
  return out;
}

}  // namespace

bool is_experiment_file(const fs::path& file) {
  std::string text;
  if (yaml_input::read_text(file, yaml_input::kMaxPipelineBytes, text)) return false;  // the pipeline loader says why
  try {
    YAML::Node root = YAML::Load(text);
    if (yaml_input::check_nodes(root, yaml_input::kMaxPipelineNodes)) return false;
    return root.IsMap() && root["pipelines"] && !root["stages"];
  } catch (const YAML::Exception&) {
    return false;
  }
}

Experiment parse_experiment(const fs::path& file) {
  Diagnostics d;
  Experiment e;
  e.file = file;
  const fs::path base = fs::absolute(file).parent_path();
  YAML::Node root;
  try {
    std::string text;
    if (auto why = yaml_input::read_text(file, yaml_input::kMaxPipelineBytes, text)) {
      d.error({file.string(), 1, 1}, "experiment file " + *why);
      throw LoadError(d);
    }
    root = YAML::Load(text);
  } catch (const YAML::Exception& ex) {
    d.error({file.string(), ex.mark.line + 1, ex.mark.column + 1}, "invalid YAML: " + ex.msg);
    throw LoadError(d);
  }
  if (auto why = yaml_input::check_nodes(root, yaml_input::kMaxPipelineNodes)) {
    d.error({file.string(), 1, 1}, *why);
    throw LoadError(d);
  }
  if (!root.IsMap()) {
    d.error(loc_of(file, root), "expected a mapping with keys 'bcse', 'pipelines', 'scenes', 'trials' and 'seed'");
    throw LoadError(d);
  }
  bool have_version = false, have_pipelines = false;
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    const YAML::Node& v = kv.second;
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end()) {
      d.error(loc_of(file, kv.first), "unknown experiment key '" + key + "'" + did_you_mean(key, kKeys));
      continue;
    }
    try {
      if (key == "bcse") {
        have_version = true;
        if (!v.IsScalar() || v.Scalar() != "1") d.error(loc_of(file, v), "unsupported experiment format version, expected 1");
      } else if (key == "name" || key == "description") {
        if (!v.IsScalar()) d.error(loc_of(file, v), "expected a text");
        else (key == "name" ? e.name : e.description) = v.Scalar();
      } else if (key == "pipelines") {
        have_pipelines = true;
        for (auto& [s, l] : string_list(file, v, "pipeline files", d)) {
          fs::path p = fs::path(s).is_absolute() ? fs::path(s) : base / s;
          if (!fs::is_regular_file(p)) d.error(l, "pipeline file '" + s + "' does not exist");
          e.pipelines.push_back(p.lexically_normal());
          e.pipeline_locs.push_back(l);
        }
        if (v.IsSequence() && v.size() == 0) d.error(loc_of(file, v), "an experiment needs at least one pipeline");
      } else if (key == "scenes") {
        for (auto& [s, l] : string_list(file, v, "scene files or folders", d)) {
          fs::path p = fs::path(s).is_absolute() ? fs::path(s) : base / s;
          if (!fs::exists(p)) d.error(l, "scene '" + s + "' does not exist");
          e.scenes.push_back(p.lexically_normal().string());
        }
      } else if (key == "trials") {
        int t = v.as<int>();
        if (t < 1 || t > 100000) d.error(loc_of(file, v), "trials must be between 1 and 100000");
        e.trials = t;
      } else if (key == "seed") {
        e.seed = v.as<std::uint64_t>();
      } else if (key == "timeout") {
        double t = v.as<double>();
        if (!(t > 0)) d.error(loc_of(file, v), "timeout must be a positive number of seconds");
        e.timeout = t;
      }
    } catch (const YAML::Exception&) {
      d.error(loc_of(file, v), key == "trials"  ? "trials must be a whole number"
                               : key == "seed" ? "seed must be a non-negative whole number"
                                               : "timeout must be a number of seconds");
    }
  }
  if (!have_version) d.error(loc_of(file, root), "missing 'bcse: 1' (the experiment format version)");
  if (!have_pipelines) d.error(loc_of(file, root), "missing 'pipelines' (the pipeline files to compare)");
  if (!d.empty()) throw LoadError(d);
  return e;
}

std::vector<Pipeline> load_experiment_pipelines(const Experiment& e, const Registry& reg) {
  Diagnostics d;
  std::vector<Pipeline> out;
  std::map<std::string, fs::path> names;
  for (size_t i = 0; i < e.pipelines.size(); ++i) {
    try {
      Pipeline p = parse_pipeline(e.pipelines[i]);
      validate_pipeline(p, reg);
      if (p.name.empty()) p.name = e.pipelines[i].stem().string();
      if (auto [it, fresh] = names.emplace(p.name, e.pipelines[i]); !fresh) {
        Loc l = i < e.pipeline_locs.size() ? e.pipeline_locs[i] : Loc{e.pipelines[i].string(), 0, 0};
        d.error(l, "pipeline name '" + p.name + "' is also the name of " + it->second.string() +
                       "; a bench needs distinct names");
      }
      out.push_back(std::move(p));
    } catch (const LoadError& err) {
      d.append(err.diagnostics());
    }
  }
  if (!d.empty()) throw LoadError(d);
  return out;
}

std::string condition_of(const std::string& scene_path, const std::string& query) {
  if (scene_path.empty()) return "unknown";
  std::error_code ec;
  if (fs::is_regular_file(scene_path, ec)) {
    try {
      YAML::Node root = YAML::LoadFile(scene_path);
      if (root.IsMap() && root["queries"] && root["queries"].IsSequence())
        for (const auto& q : root["queries"])
          if (q.IsMap() && q["id"] && q["id"].Scalar() == query && q["expect"]) {
            const std::string x = q["expect"].Scalar();
            if (x == "hidden" || x == "occluded") return "occluded";
            if (x == "visible") return "visible";
          }
    } catch (const YAML::Exception&) {
      // Not a YAML scene (a recording): the folder name decides.
    }
  }
  const std::string set = fs::path(scene_path).parent_path().filename().string();
  if (set.find("occlu") != std::string::npos) return "occluded";
  if (set.find("visible") != std::string::npos) return "visible";
  return "unknown";
}

nlohmann::json Plan::to_json() const {
  nlohmann::ordered_json eps = nlohmann::ordered_json::array();
  for (const auto& p : episodes)
    eps.push_back({{"pipeline", p.key.pipeline}, {"scene", p.key.scene}, {"query", p.key.query}, {"trial", p.key.trial},
                   {"seed", p.seed}, {"condition", p.condition}, {"instruction", p.instruction},
                   {"pipeline_file", p.pipeline_file}, {"scene_path", p.scene_path}});
  nlohmann::ordered_json j = {{"bcse_bench", 1}, {"name", name}, {"seed", seed}, {"trials", trials},
                              {"scenes", scenes}, {"scene_order", scene_order}, {"pipelines", pipelines},
                              {"episodes", eps}};
  return nlohmann::json::parse(j.dump());
}

Plan Plan::from_json(const nlohmann::json& j) {
  Plan p;
  p.name = j.value("name", "");
  p.seed = j.at("seed").get<std::uint64_t>();
  p.trials = j.at("trials").get<int>();
  p.scenes = j.at("scenes").get<std::vector<std::string>>();
  p.scene_order = j.at("scene_order").get<std::vector<std::string>>();
  p.pipelines = j.at("pipelines").get<std::vector<std::string>>();
  for (const auto& e : j.at("episodes")) {
    Planned x;
    x.key = {e.at("pipeline"), e.at("scene"), e.at("query"), e.at("trial")};
    x.seed = e.at("seed");
    x.condition = e.at("condition");
    x.instruction = e.at("instruction");
    x.pipeline_file = e.at("pipeline_file");
    x.scene_path = e.at("scene_path");
    p.episodes.push_back(std::move(x));
  }
  return p;
}

bool Plan::same_as(const Plan& o) const {
  if (seed != o.seed || trials != o.trials || episodes.size() != o.episodes.size()) return false;
  for (size_t i = 0; i < episodes.size(); ++i)
    if (episodes[i].key != o.episodes[i].key || episodes[i].seed != o.episodes[i].seed) return false;
  return true;
}

}  // namespace bcse::bench
