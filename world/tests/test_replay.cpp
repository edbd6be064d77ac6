// Replay of the 50 real 7-Scenes frames: poses load, and depth lifted in one frame re-projects into
// the next consistently with the poses.
#include <bcse/world/replay.hpp>

#include "shared_data.hpp"
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <sys/stat.h>
#include <unistd.h>

using namespace bcse::world;

namespace {

const std::filesystem::path kDir = std::filesystem::path(BCSE_SHARED_DIR) / "data" / "rgbd-7scenes-50";

const ReplayRecording& recording() {
  static const ReplayRecording r = load_replay_folder(kDir);
  return r;
}

struct Consistency {
  std::size_t compared = 0;
  double median_error = 0;
  double within_2cm = 0;
};

// Lift a grid of valid pixels of frame a with its pose, re-project into frame b, compare with b's depth.
Consistency consistency(const bcse::RgbdFrame& a, const bcse::RgbdFrame& b, const bcse::Pose& T_a, const bcse::Pose& T_b) {
  const auto& K = a.intrinsics;
  std::vector<double> err;
  for (int y = 4; y < K.height; y += 8)
    for (int x = 4; x < K.width; x += 8) {
      const float z = a.depth.at(x, y);
      if (z <= 0) continue;
      const bcse::Vec3 p_world = T_a * K.unproject(x, y, z);
      const bcse::Vec3 p_b = T_b.inverse() * p_world;
      const auto px = K.project(p_b);
      if (!px) continue;
      const int u = static_cast<int>(std::lround(px->x())), v = static_cast<int>(std::lround(px->y()));
      if (!K.contains(u, v)) continue;
      const float zb = b.depth.at(u, v);
      if (zb <= 0) continue;
      err.push_back(std::abs(zb - p_b.z()));
    }
  Consistency c;
  c.compared = err.size();
  if (err.empty()) return c;
  std::sort(err.begin(), err.end());
  c.median_error = err[err.size() / 2];
  c.within_2cm = static_cast<double>(std::count_if(err.begin(), err.end(), [](double e) { return e < 0.02; })) / err.size();
  return c;
}

}  // namespace

TEST(ReplayShared, FiftyFramesLoadWithPosesAndIntrinsics) {
  BCSE_REQUIRE_SHARED(kDir);
  const auto& r = recording();
  ASSERT_EQ(r.video.frames.size(), 50u);
  EXPECT_EQ(r.frame_names.front(), "frame-000150");
  EXPECT_EQ(r.frame_names.back(), "frame-000199");
  EXPECT_DOUBLE_EQ(r.intrinsics.fx, 585.0);
  EXPECT_DOUBLE_EQ(r.intrinsics.cx, 320.0);
  for (const auto& f : r.video.frames) {
    ASSERT_EQ(f->color.width, 640);
    ASSERT_EQ(f->depth.height, 480);
    const bcse::Mat3 R = f->T_base_camera.linear();
    ASSERT_LT((R.transpose() * R - bcse::Mat3::Identity()).norm(), 1e-9);
    std::size_t valid = 0;
    for (float z : f->depth.data) valid += z > 0;
    EXPECT_GT(valid, 640u * 480u / 2);
  }
  // First pose as in the file (row-major camera-to-world).
  EXPECT_NEAR(r.video.frames[0]->T_base_camera.translation().x(), -0.91287065, 1e-6);
  EXPECT_NEAR(r.video.frames[0]->T_base_camera.linear()(0, 2), -0.63492483, 1e-4);
}

TEST(ReplayShared, LiftedDepthReprojectsConsistentlyIntoTheNextFrame) {
  BCSE_REQUIRE_SHARED(kDir);
  const auto& r = recording();
  double worst_median = 0, worst_fraction = 1;
  for (std::size_t i = 0; i + 1 < r.video.frames.size(); ++i) {
    const auto& a = *r.video.frames[i];
    const auto& b = *r.video.frames[i + 1];
    const Consistency c = consistency(a, b, a.T_base_camera, b.T_base_camera);
    ASSERT_GT(c.compared, 1500u) << i;
    worst_median = std::max(worst_median, c.median_error);
    worst_fraction = std::min(worst_fraction, c.within_2cm);
  }
  EXPECT_LT(worst_median, 0.015);
  EXPECT_GT(worst_fraction, 0.8);
}

TEST(ReplayShared, AWrongPoseIsDetectedAsInconsistent) {
  BCSE_REQUIRE_SHARED(kDir);
  // The same check with frame 30's pose for frame 1 must fail, so the check above can fail.
  const auto& r = recording();
  const auto& a = *r.video.frames[0];
  const auto& b = *r.video.frames[1];
  const Consistency right = consistency(a, b, a.T_base_camera, b.T_base_camera);
  const Consistency wrong = consistency(a, b, a.T_base_camera, r.video.frames[30]->T_base_camera);
  EXPECT_GT(right.within_2cm, wrong.within_2cm + 0.2);
}

TEST(Replay, MissingFolderOrFileIsAClearError) {
  EXPECT_THROW(load_replay_folder("/nonexistent"), std::runtime_error);
  try {
    read_pose_txt("/nonexistent/frame.pose.txt");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("frame.pose.txt"), std::string::npos);
  }
}

namespace {

std::string replay_error(const std::filesystem::path& dir) {
  try {
    load_replay_folder(dir);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "accepted";
}

struct ScratchFolder {
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              ("bcse_replay_limits_" + std::to_string(::getpid()) + "_" + std::to_string(++count));
  ScratchFolder() { std::filesystem::create_directories(dir); }
  ~ScratchFolder() { std::filesystem::remove_all(dir); }
  void intrinsics() const { std::ofstream(dir / "camera-intrinsics.txt") << "585 0 320\n0 585 240\n0 0 1\n"; }
  static inline int count = 0;
};

}  // namespace

// Bounds of a replay folder (world/README.md): each refusal names the file or folder.
TEST(Replay, MoreFramesThanTheLimitAreRefusedBeforeReading) {
  ScratchFolder s;
  s.intrinsics();
  for (std::size_t i = 0; i <= kMaxReplayFrames; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame-%06zu.color.png", i);
    std::ofstream(s.dir / name);
  }
  EXPECT_EQ(replay_error(s.dir), "replay: " + s.dir.string() + " holds 2001 frames, more than the limit of 2000 "
                                 "(every frame is held in memory)");
}

TEST(Replay, AFifoIsRefusedNotWaitedOn) {
  ScratchFolder s;
  ASSERT_EQ(::mkfifo((s.dir / "camera-intrinsics.txt").c_str(), 0600), 0);
  EXPECT_EQ(replay_error(s.dir),
            "replay: " + (s.dir / "camera-intrinsics.txt").string() + " is not a regular file (a folder, FIFO or device)");
}

TEST(Replay, AnImageLargerThanTheSideLimitIsRefusedFromItsHeader) {
  ScratchFolder s;
  s.intrinsics();
  // A PNG signature and IHDR chunk only: 5000 x 5000 RGB, 8 bit (stb reads the size without the CRC).
  const unsigned char png[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R',
                               0, 0, 0x13, 0x88, 0, 0, 0x13, 0x88, 8, 2, 0, 0, 0, 0, 0, 0, 0};
  std::ofstream(s.dir / "frame-000000.color.png", std::ios::binary).write(reinterpret_cast<const char*>(png), sizeof png);
  std::ofstream(s.dir / "frame-000000.depth.png", std::ios::binary).write(reinterpret_cast<const char*>(png), sizeof png);
  EXPECT_EQ(replay_error(s.dir), "cannot read " + (s.dir / "frame-000000.color.png").string() +
                                     ": 5000 x 5000 pixels, more than 4096 a side");
}
