// tracker.lk against the world's true tracks (tracker.oracle) on a simulated
// history, scored with the TAP-Vid definitions (slow: renders the history).
#include "lk_tracker.hpp"
#include "tapvid.hpp"

#include <bcse/framework/loader.hpp>
#include <bcse/roles/robot_driver.hpp>
#include <bcse/testing.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

using namespace bcse;
namespace fs = std::filesystem;

namespace {
PixelList grid(double x0, double y0, double x1, double y1, int n) {
  PixelList q;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) q.push_back({x0 + (x1 - x0) * i / (n - 1), y0 + (y1 - y0) * j / (n - 1)});
  return q;
}
}  // namespace

// The world's true tracks come from tracker.oracle, loaded as a module beside the sim driver.
TEST(TrackerLk, TapVidScoresAgainstTrueTracksOnASimulatedHistory) {
  Registry reg;
  const auto errors = load_plugins({fs::path(BCSE_PLUGIN_DIR)}, reg);
  const StageType* sim = reg.find("robot_driver.sim");
  const StageType* oracle = reg.find("tracker.oracle");
  if (!sim || !oracle) GTEST_SKIP() << "needs the robot_driver.sim and tracker.oracle modules";
  bcse::testing::StageHarness driver(sim->spec, sim->factory(),
                               {{"scene", std::string(BCSE_SCENES) + "/occluded/occluded_1.yaml"},
                                {"history_speed", "3.0"}, {"render_noise", "false"}});
  auto& d = dynamic_cast<RobotDriver&>(driver.stage());
  const auto eps = d.episodes("", driver.context());
  driver.reset(eps.at(0));
  const Video video = driver.run("history").at("video").as<Video>();
  ASSERT_GT(video.frames.size(), 20u);
  const RgbdFrame& last = *video.frames.back();
  bcse::testing::StageHarness truth(oracle->spec, oracle->factory());
  truth.set_ground_truth(d.ground_truth());
    for (const std::int64_t qf : {std::int64_t(0), std::int64_t(video.frames.size() / 2)}) {
    // 64 queries: a grid over the table's part of the image.
    const PixelList q = grid(0.2 * last.color.width, 0.3 * last.color.height, 0.8 * last.color.width,
                             0.9 * last.color.height, 8);
    const PixelTracks lk = tracker_lk::track_lk(video, qf, q, {});
    const PixelTracks gt = truth
                               .run("track", {{"video", Value::make(video)},
                                              {"query_frame", Value::make<std::int64_t>(qf)},
                                              {"queries", Value::make(q)}})
                               .at("tracks")
                               .as<PixelTracks>();
    const auto s = tapvid::score(lk, gt, qf, last.color.width, last.color.height);
    std::cout << "tracker.lk vs true tracks, occluded_1, " << video.frames.size() << " frames, query frame " << qf
              << ": position accuracy " << s.position_accuracy << ", occlusion accuracy " << s.occlusion_accuracy
              << ", average Jaccard " << s.average_jaccard << " (" << s.visible << " of " << s.samples
              << " samples visible)\n";
    EXPECT_GT(s.visible, s.samples / 2);
    EXPECT_GT(s.position_accuracy, 0.75);
    // Measured 0.985 / 0.96 (query frame 0) and 0.985 / 0.93 (middle); before the occlusion tests 0.52 / 0.49.
    EXPECT_GT(s.occlusion_accuracy, 0.9);
    EXPECT_GT(s.average_jaccard, 0.8);
  }
}

