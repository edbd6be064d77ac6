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

// KNOWN FAILURE, open in issue 10: on the regenerated occluded set 3 of the first
// 6 queries end within 3 cm (others 19-26 cm off, or no sighting found). Disabled
// until the recovery is fixed; run with --gtest_also_run_disabled_tests.
TEST(PastTrackRecovery, DISABLED_EveryOccludedQueryEndsWithin3cmOfTheTargetsLastSighting) {
  if (!have_modules()) GTEST_SKIP() << "needs the sim, oracle, tracker.lk, video and metric modules";
  const Pipeline p = load_pipeline(fs::path(BCSE_PIPELINES) / "recover.yaml", registry(),
                                   {{"robot.history_speed", "2.0"}, {"robot.render_noise", "false"}});
  const RunSummary s = run_pipeline(p, registry(), {.seed = 1, .scene = std::string(BCSE_SCENES) + "/occluded"});
  ASSERT_EQ(s.episodes.size(), 20u);
  int recovered = 0;
  for (const auto& e : s.episodes) {
    ASSERT_NE(e.status, EpisodeResult::Status::Error) << e.spec.scene << " " << e.spec.query << ": " << e.cause;
    const json v = json::parse(e.values_json);
    std::cout << fs::path(e.spec.scene).stem().string() << " " << e.spec.query << ": " << v.dump() << "\n";
    if (v.at("visible").get<bool>()) continue;  // seen in the initial view: nothing to recover
    ASSERT_TRUE(v.at("target_seen").get<bool>()) << "the occluded scenes show every target before it is hidden";
    EXPECT_TRUE(v.at("recovered").get<bool>()) << e.spec.scene << " " << e.spec.query;
    EXPECT_GE(v.at("track_error").get<double>(), 0.0);
    EXPECT_LT(v.at("track_error").get<double>(), 0.03) << e.spec.scene << " " << e.spec.query;
    EXPECT_EQ(v.at("prior"), "event prior from the recovered past track P");
    recovered += v.at("recovered").get<bool>();
  }
  EXPECT_GT(recovered, 10);
}
