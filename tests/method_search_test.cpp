// The method's search as a user runs it (`bcse run`), on a hidden-target scene
// whose queries both need several views: the belief mass at the true target
// (metric.belief_mass, evaluation) rises with every update, and the map backend
// swaps with one line (pipelines/examples/octomap_backend.yaml) and runs the
// same episodes; a target seen where the depth has a hole is searched on.
#include "bcse_command.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

const std::string kScene = std::string(BCSE_SCENES_DIR) + "/occluded/occluded_4.yaml";

// One run per pipeline and scene, shared by the tests (each takes about 20 s).
const nlohmann::json& run(const std::string& pipeline, const std::string& scene = kScene, const std::string& args = "") {
  static std::map<std::string, nlohmann::json> runs;
  const std::string key = pipeline + " " + scene + " " + args;
  auto it = runs.find(key);
  if (it != runs.end()) return it->second;
  const fs::path out = fs::temp_directory_path() / ("bcse-method-search-" + std::to_string(getpid()) + "-" +
                                                    fs::path(pipeline).stem().string() + "-" + fs::path(scene).stem().string());
  fs::remove_all(out);
  const auto [code, text] = bcse_test::run_bcse("run " + std::string(BCSE_PROJECT_PIPELINES) + "/" + pipeline + " --scene " +
                                                    scene + " " + args + " --json --out " + out.string(),
                                                out.string() + ".err");
  EXPECT_GE(code, 0) << "bcse did not exit";
  EXPECT_NE(code, 2) << "usage or input error; see " << out.string() << ".err";
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << text;
  fs::remove_all(out);
  fs::remove(out.string() + ".err");
  return runs.emplace(key, std::move(j)).first->second;
}

}  // namespace

// One test (ctest runs each in its own process): two runs, one per backend.
TEST(MethodSearch, BeliefMassRisesAfterEveryViewWithTsdfAndWithOctomapOnTheSameEpisodes) {
  const auto& tsdf = run("beyondcse.yaml");
  const auto& octo = run("examples/octomap_backend.yaml");
  ASSERT_TRUE(tsdf.contains("episodes") && octo.contains("episodes"));
  ASSERT_EQ(tsdf["episodes"].size(), 2u);
  ASSERT_EQ(octo["episodes"].size(), 2u);
  for (const auto* j : {&tsdf, &octo}) {
    int localized = 0;
    for (std::size_t i = 0; i < 2; ++i) {
      const auto& e = (*j)["episodes"][i];
      const auto& v = e["values"];
      SCOPED_TRACE((j == &tsdf ? "mapping.tsdf " : "mapping.octomap ") + e["query"].get<std::string>());
      EXPECT_EQ(e["query"], tsdf["episodes"][i]["query"]);
      EXPECT_EQ(e["seed"], tsdf["episodes"][i]["seed"]);  // the same episode
      EXPECT_NE(e["status"], "error") << e.dump();
      // Both queries are hidden and take more than one view: b_0 and at least one update were measured.
      ASSERT_TRUE(v["target_mass"].is_number()) << v.dump();
      EXPECT_GE(v["views"].get<int>(), 2) << v.dump();
      EXPECT_GT(v["target_mass"].get<double>(), 0.0);
      EXPECT_EQ(v["mass_rising"], true) << v.dump();
      localized += v["localized"] == true;
    }
    EXPECT_GE(localized, 1) << "the search localized no hidden target: " << j->dump();
  }
}

// occluded_2 q1: the first view shows the mug's handle, but its pixel and every pixel
// within 20 of it lack depth (measured). The episode used to end there ("no valid
// depth at the pointed pixel"); the search goes on, and the next view lifts p*
// inside the handle's true box.
TEST(MethodSearch, ATargetSeenWithoutDepthAtItsPixelIsSearchedOnUntilItsPointLifts) {
  const auto& j = run("beyondcse.yaml", std::string(BCSE_SCENES_DIR) + "/occluded/occluded_2.yaml", "--query q1");
  ASSERT_TRUE(j.contains("episodes")) << j.dump();
  ASSERT_EQ(j["episodes"].size(), 1u);
  const auto& v = j["episodes"][0]["values"];
  EXPECT_GE(v["views"].get<int>(), 2) << v.dump();
  EXPECT_EQ(v["localized"], true) << v.dump();
  EXPECT_NE(v["reason"], "no valid depth at the pointed pixel") << v.dump();
}
