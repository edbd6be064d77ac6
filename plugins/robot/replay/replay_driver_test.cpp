// The replay driver serves a recording through the driver ops and refuses to move.
#include "replay_driver.hpp"
#include "shared_data.hpp"

#include <bcse/testing.hpp>
#include <bcse/world/image_io.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

using namespace bcse;
using bcse::robot_replay::ReplayRobotDriver;
namespace fs = std::filesystem;

namespace {

// A three-frame recording in the 7-Scenes layout, written by the test.
fs::path tiny_recording() {
  const fs::path dir = fs::temp_directory_path() / ("bcse_replay_test_rec_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "camera-intrinsics.txt") << "500 0 16\n0 500 12\n0 0 1\n";
  for (int i = 0; i < 3; ++i) {
    const std::string name = "frame-00000" + std::to_string(i);
    ColorImage c(32, 24, 3, static_cast<std::uint8_t>(10 * i));
    DepthImage d(32, 24, 1, 1.0f + 0.1f * i);
    world::write_png(dir / (name + ".color.png"), c);
    world::write_depth_png(dir / (name + ".depth.png"), d);
    std::ofstream(dir / (name + ".pose.txt")) << "1 0 0 " << 0.05 * i << "\n0 1 0 0\n0 0 1 0\n0 0 0 1\n";
  }
  return dir;
}

}  // namespace

TEST(ReplayDriver, ServesTheRecordingAsHistoryAndObservations) {
  const fs::path dir = tiny_recording();
  auto h = bcse::testing::StageHarness::of<ReplayRobotDriver>({{"recording", dir.string()}, {"history_frames", "2"},
                                                         {"advance_on_observe", "true"}});
  auto out = h.run("history");
  const Video& v = out.at("video").as<Video>();
  ASSERT_EQ(v.frames.size(), 2u);
  const RgbdFrame& initial = out.at("initial").as<RgbdFrame>();
  EXPECT_NEAR(initial.T_base_camera.translation().x(), 0.05, 1e-9);
  EXPECT_NEAR(initial.depth.at(3, 3), 1.1f, 1e-3);
  EXPECT_DOUBLE_EQ(initial.intrinsics.fx, 500.0);
  // The camera follows the recording past the history, then stays on its last frame.
  EXPECT_NEAR(h.run("observe").at("frame").as<RgbdFrame>().T_base_camera.translation().x(), 0.10, 1e-9);
  EXPECT_NEAR(h.run("observe").at("frame").as<RgbdFrame>().T_base_camera.translation().x(), 0.10, 1e-9);
  fs::remove_all(dir);
}

TEST(ReplayDriver, RefusesMotionAndGraspsNamingTheDriver) {
  const fs::path dir = tiny_recording();
  auto h = bcse::testing::StageHarness::of<ReplayRobotDriver>({{"recording", dir.string()}});
  auto& d = static_cast<ReplayRobotDriver&>(h.stage());
  ViewCandidate view;
  view.T_base_camera.translation() = Vec3(0.3, 0, 0.5);
  auto moved = h.run("move_camera", {{"view", Value::make(view)}});
  EXPECT_FALSE(moved.at("moved").as<bool>());
  EXPECT_NE(moved.at("reason").as<std::string>().find("robot_driver.replay"), std::string::npos);
  EXPECT_NE(moved.at("reason").as<std::string>().find("move_camera"), std::string::npos);
  auto grasped = h.run("grasp", {{"grasps", Value::make(GraspList{Grasp{}})}});
  EXPECT_FALSE(grasped.at("lifted").as<bool>());
  EXPECT_NE(grasped.at("reason").as<std::string>().find("refuses grasp"), std::string::npos);
  EXPECT_FALSE(d.reach_camera(view.T_base_camera, nullptr, h.context()).has_value());
  EXPECT_FALSE(d.move_joints({{0.0, 0.1}}, nullptr, h.context()).ok);
  EXPECT_EQ(d.ground_truth(), nullptr);
  fs::remove_all(dir);
}

TEST(ReplayDriver, ABadFolderIsAClearError) {
  // The harness resets for a first episode, which loads the recording.
  try {
    auto h = bcse::testing::StageHarness::of<ReplayRobotDriver>({{"recording", "/nonexistent/recording"}});
    FAIL() << "accepted a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/recording"), std::string::npos) << e.what();
  }
}

TEST(ReplayDriverShared, ServesTheFiftyRealFrames) {
  const std::string dir = std::string(BCSE_SHARED_DIR) + "/data/rgbd-7scenes-50";
  BCSE_REQUIRE_SHARED(dir);
  auto h = bcse::testing::StageHarness::of<ReplayRobotDriver>({{"recording", dir}, {"instruction", "the chair"}});
  auto& d = static_cast<ReplayRobotDriver&>(h.stage());
  const auto eps = d.episodes("", h.context());
  ASSERT_EQ(eps.size(), 1u);
  EXPECT_EQ(eps[0].instruction, "the chair");
  auto out = h.run("history");
  EXPECT_EQ(out.at("video").as<Video>().frames.size(), 50u);
  EXPECT_DOUBLE_EQ(out.at("initial").as<RgbdFrame>().intrinsics.fx, 585.0);
  // Without advance_on_observe the camera stays at the initial observation.
  const RgbdFrame f = h.run("observe").at("frame").as<RgbdFrame>();
  EXPECT_TRUE(f.T_base_camera.isApprox(out.at("initial").as<RgbdFrame>().T_base_camera));
}
