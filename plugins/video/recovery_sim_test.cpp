// Past-track recovery as pipeline text (pipelines/recover.yaml) in the simulated
// world: for every query of scenes/occluded, with the oracle reasoner (errors
// off) and tracker.lk, the last point of the recovered event track P lies within
// 3 cm of the centroid of the target's visible surface in the last history
// frame where it shows; a target never seen gives no track and a uniform prior.
#include <bcse/framework/loader.hpp>
#include <bcse/framework/pipeline.hpp>
#include <bcse/framework/scheduler.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>

using namespace bcse;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
Registry& registry() {
  static Registry r = [] {
    Registry reg;
    load_plugins({fs::path(BCSE_PLUGIN_DIR)}, reg);
    return reg;
  }();
  return r;
}
bool have_modules() {
  for (const char* t : {"robot_driver.sim", "reasoner.oracle", "tracker.lk", "video.tracks", "metric.event_track"})
    if (!registry().find(t)) return false;
  return true;
}
}  // namespace

// The history plays at twice the speed (half the frames to render); the search
// visits every frame the MLLM would see (video.frame_at.stride), which here is
// every frame.
TEST(PastTrackRecovery, EveryOccludedQueryEndsWithin3cmOfTheTargetsLastSighting) {
  if (!have_modules()) GTEST_SKIP() << "needs the sim, oracle, tracker.lk, video and metric modules";
  const Pipeline p = load_pipeline(fs::path(BCSE_PIPELINES) / "recover.yaml", registry(),
                                   {{"robot.history_speed", "2.0"}, {"robot.render_noise", "false"}});
  const RunSummary s = run_pipeline(p, registry(), {.seed = 1, .scene = std::string(BCSE_SCENES) + "/occluded"});
  ASSERT_EQ(s.episodes.size(), 20u);
  int recovered = 0, never_seen = 0;
  for (const auto& e : s.episodes) {
    ASSERT_NE(e.status, EpisodeResult::Status::Error) << e.spec.scene << " " << e.spec.query << ": " << e.cause;
    const json v = json::parse(e.values_json);
    const std::string name = fs::path(e.spec.scene).stem().string() + " " + e.spec.query;
    std::cout << name << ": " << v.dump() << "\n";
    if (v.at("visible").get<bool>()) continue;  // seen in the initial view: nothing to recover
    if (!v.at("target_seen").get<bool>()) {
      // Never as large as the oracle's minimum area in any frame: no track, a uniform prior.
      EXPECT_FALSE(v.at("recovered").get<bool>()) << name;
      EXPECT_TRUE(v.at("track").empty()) << name;
      EXPECT_EQ(v.at("prior"), "target never seen in the history: no track, uniform prior") << name;
      ++never_seen;
      continue;
    }
    EXPECT_TRUE(v.at("recovered").get<bool>()) << name;
    EXPECT_GE(v.at("track_error").get<double>(), 0.0) << name;
    EXPECT_LT(v.at("track_error").get<double>(), 0.03) << name;
    EXPECT_EQ(v.at("prior"), "event prior from the recovered past track P") << name;
    EXPECT_EQ(e.status, EpisodeResult::Status::Success) << name;
    recovered += v.at("recovered").get<bool>();
  }
  std::cout << recovered << " recovered, " << never_seen << " never seen\n";
  EXPECT_GT(recovered, 10);
}
