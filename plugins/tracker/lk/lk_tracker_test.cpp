// tracker.lk: exact motion on synthetic textures, occlusion and re-acquisition,
// the TAP-Vid scores against the world's true tracks (tracker.oracle) on a
// simulated history, and the forward-backward error on real 7-Scenes frames.
#include "lk_tracker.hpp"
#include "shared_data.hpp"
#include "tapvid.hpp"

#include <bcse/framework/loader.hpp>
#include <bcse/roles/robot_driver.hpp>
#include <bcse/testing.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <random>

using namespace bcse;
namespace fs = std::filesystem;

namespace {

ColorImage to_color(const cv::Mat& rgb) {
  ColorImage c(rgb.cols, rgb.rows, 3);
  std::memcpy(c.data.data(), rgb.data, c.data.size());
  return c;
}

cv::Mat texture(int w, int h, unsigned seed) {
  cv::Mat noise(h, w, CV_8UC3);
  cv::theRNG().state = seed;
  cv::randu(noise, 0, 255);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 2.0);
  cv::normalize(noise, noise, 0, 255, cv::NORM_MINMAX);
  return noise;
}

/// Frame f shows the texture shifted by f * (dx, dy).
Video shifted_video(int frames, double dx, double dy, const std::vector<std::pair<int, cv::Rect>>& occluders = {}) {
  const cv::Mat tex = texture(320, 240, 7);
  Video v;
  for (int f = 0; f < frames; ++f) {
    cv::Mat M = (cv::Mat_<double>(2, 3) << 1, 0, f * dx, 0, 1, f * dy), img;
    cv::warpAffine(tex, img, M, tex.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    for (const auto& [of, r] : occluders)
      if (of == f) img(r).setTo(cv::Scalar(128, 128, 128));
    auto fr = std::make_shared<RgbdFrame>();
    fr->stamp = f / 15.0;
    fr->color = to_color(img);
    v.frames.push_back(fr);
  }
  return v;
}

PixelList grid(double x0, double y0, double x1, double y1, int n) {
  PixelList q;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) q.push_back({x0 + (x1 - x0) * i / (n - 1), y0 + (y1 - y0) * j / (n - 1)});
  return q;
}

fs::path shared_dir() {
  const char* env = std::getenv("BCSE_SHARED_DIR");
  return env ? fs::path(env) : fs::path(BCSE_SHARED_DIR);
}

}  // namespace

TEST(TrackerLk, FollowsAKnownShiftBothWaysFromTheQueryFrame) {
  const double dx = 1.5, dy = -0.7;
  const Video v = shifted_video(12, dx, dy);
  const PixelList q = grid(80, 80, 240, 160, 5);
  const std::int64_t qf = 5;
  const PixelTracks t = tracker_lk::track_lk(v, qf, q, {});
  ASSERT_EQ(t.tracks.size(), q.size());
  for (std::size_t k = 0; k < q.size(); ++k)
    for (int f = 0; f < 12; ++f) {
      EXPECT_TRUE(t.visible[k][f]) << "point " << k << " frame " << f;
      EXPECT_NEAR(t.tracks[k][f].u, q[k].u + (f - qf) * dx, 0.15);
      EXPECT_NEAR(t.tracks[k][f].v, q[k].v + (f - qf) * dy, 0.15);
    }
}

TEST(TrackerLk, AnOccludedPointIsInvisibleThenFoundAgain) {
  // A flat grey patch covers the points in frames 3 and 4; the texture stands still.
  const cv::Rect patch(100, 80, 60, 60);
  const Video v = shifted_video(8, 0, 0, {{3, patch}, {4, patch}});
  const PixelList q = grid(115, 95, 145, 125, 3);
  const PixelTracks t = tracker_lk::track_lk(v, 0, q, {});
  for (std::size_t k = 0; k < q.size(); ++k) {
    EXPECT_TRUE(t.visible[k][2]);
    EXPECT_FALSE(t.visible[k][3]) << k;
    EXPECT_FALSE(t.visible[k][4]) << k;
    EXPECT_TRUE(t.visible[k][5]) << "re-acquired from the last frame it was seen in, point " << k;
    EXPECT_NEAR(t.tracks[k][7].u, q[k].u, 0.1);
  }
  tracker_lk::LkOptions no_gap;
  no_gap.max_gap = 1;  // a lost point is never searched for again
  const PixelTracks lost = tracker_lk::track_lk(v, 0, q, no_gap);
  for (std::size_t k = 0; k < q.size(); ++k) EXPECT_FALSE(lost.visible[k][6]);
}

TEST(TrackerLk, AStillPointWithoutTextureStaysSeen) {
  // A flat region LK cannot move a point in (no gradient): it is still seen where its patch did
  // not change, and lost once something covers it.
  Video v = shifted_video(6, 0, 0);
  for (std::size_t f = 0; f < v.frames.size(); ++f) {
    auto copy = std::make_shared<RgbdFrame>(*v.frames[f]);
    for (int y = 60; y < 180; ++y)
      for (int x = 60; x < 180; ++x)
        for (int c = 0; c < 3; ++c) copy->color.at(x, y, c) = 90;
    if (f == 4)
      for (int y = 100; y < 140; ++y)
        for (int x = 100; x < 140; ++x) copy->color.at(x, y, 0) = 250;  // a red card over the point
    v.frames[f] = copy;
  }
  const PixelTracks t = tracker_lk::track_lk(v, 0, {{120, 120}}, {});
  EXPECT_TRUE(t.visible[0][1] && t.visible[0][2] && t.visible[0][3]);
  EXPECT_FALSE(t.visible[0][4]);
  EXPECT_TRUE(t.visible[0][5]);
  tracker_lk::LkOptions off;
  off.still_residual = 0;
  EXPECT_FALSE(tracker_lk::track_lk(v, 0, {{120, 120}}, off).visible[0][1]) << "without the rule LK loses it";
}

TEST(TrackerLk, ADepthJumpUnderAnUnchangedLookIsAnOcclusion) {
  // The texture stands still; in frames 3 and 4 something 40 cm nearer covers the points (depth
  // registered to colour, as in the simulation and a RealSense's aligned depth).
  Video v = shifted_video(7, 0, 0);
  for (std::size_t f = 0; f < v.frames.size(); ++f) {
    auto copy = std::make_shared<RgbdFrame>(*v.frames[f]);
    copy->intrinsics.min_depth = 0.1, copy->intrinsics.max_depth = 5.0;
    copy->depth = DepthImage(320, 240, 1, 1.0f);
    if (f == 3 || f == 4)
      for (int y = 80; y < 140; ++y)
        for (int x = 100; x < 160; ++x) copy->depth.at(x, y) = 0.6f;
    v.frames[f] = copy;
  }
  const PixelList q = grid(115, 95, 145, 125, 3);
  const PixelTracks t = tracker_lk::track_lk(v, 0, q, {});
  for (std::size_t k = 0; k < q.size(); ++k) {
    EXPECT_TRUE(t.visible[k][2]) << k;
    EXPECT_FALSE(t.visible[k][3]) << k;
    EXPECT_FALSE(t.visible[k][4]) << k;
    EXPECT_TRUE(t.visible[k][5]) << k;
  }
  tracker_lk::LkOptions off;
  off.max_depth_step = 0;
  EXPECT_TRUE(tracker_lk::track_lk(v, 0, q, off).visible[0][3]) << "colour alone cannot see it";
}

TEST(TrackerLk, RefusesAQueryFrameOutsideTheVideo) {
  const Video v = shifted_video(3, 0, 0);
  try {
    tracker_lk::track_lk(v, 3, {{10, 10}}, {});
    FAIL();
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("query frame 3 is outside the video's 3 frames"), std::string::npos);
  }
}

TEST(TapVid, ScoresFollowTheDefinitions) {
  // One point, 3 frames, query frame 0 excluded. Truth visible in frames 1, 2.
  // Prediction: frame 1 off by 3 px (in 256x256 units), frame 2 exact but said occluded.
  PixelTracks truth{{{{0, 0}, {10, 10}, {20, 20}}}, {{true, true, true}}};
  PixelTracks pred{{{{0, 0}, {13, 10}, {20, 20}}}, {{true, true, false}}};
  const auto s = tapvid::score(pred, truth, 0, 256, 256);
  EXPECT_EQ(s.samples, 2);
  EXPECT_DOUBLE_EQ(s.occlusion_accuracy, 0.5);
  // within 1,2,4,8,16: frame 1 at 3 px counts for 4,8,16; frame 2 always -> (1+1+2+2+2)/2/5
  EXPECT_DOUBLE_EQ(s.position_accuracy, 0.8);
  // Jaccard: TP only frame 1 at 4,8,16; FP frame 1 at 1,2; visible = 2 -> (0+0+.5+.5+.5)/5 with FP in denominators
  EXPECT_DOUBLE_EQ(s.average_jaccard, (0.0 / 3 + 0.0 / 3 + 0.5 + 0.5 + 0.5) / 5);
}

// 7-Scenes colour and depth are not registered: tracking uses colour alone.
TEST(TrackerLkShared, ForwardBackwardErrorOverTenRealFramesIsUnderAPixel) {
  const fs::path dir = shared_dir() / "data" / "rgbd-7scenes-50";
  BCSE_REQUIRE_SHARED(dir);
  Video v;
  for (int i = 150; i <= 160; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "frame-%06d.color.png", i);
    cv::Mat bgr = cv::imread((dir / name).string(), cv::IMREAD_COLOR), rgb;
    ASSERT_FALSE(bgr.empty()) << name;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    auto f = std::make_shared<RgbdFrame>();
    f->color = to_color(rgb);
    v.frames.push_back(f);
  }
  cv::Mat g0;
  cv::cvtColor(cv::imread((dir / "frame-000150.color.png").string()), g0, cv::COLOR_BGR2GRAY);
  std::vector<cv::Point2f> corners;
  cv::goodFeaturesToTrack(g0, corners, 200, 0.01, 10);
  ASSERT_GT(corners.size(), 50u);
  PixelList q;
  for (const auto& c : corners) q.push_back({c.x, c.y});
  // Forward 150 -> 160, then back from where the points ended.
  const PixelTracks fwd = tracker_lk::track_lk(v, 0, q, {});
  PixelList ends;
  std::vector<std::size_t> kept;
  for (std::size_t k = 0; k < q.size(); ++k)
    if (std::all_of(fwd.visible[k].begin(), fwd.visible[k].end(), [](bool b) { return b; }))
      kept.push_back(k), ends.push_back(fwd.tracks[k].back());
  const PixelTracks back = tracker_lk::track_lk(v, 10, ends, {});
  std::vector<double> err;
  for (std::size_t i = 0; i < kept.size(); ++i)
    if (back.visible[i][0])
      err.push_back(std::hypot(back.tracks[i][0].u - q[kept[i]].u, back.tracks[i][0].v - q[kept[i]].v));
  ASSERT_FALSE(err.empty());
  std::nth_element(err.begin(), err.begin() + err.size() / 2, err.end());
  const double median = err[err.size() / 2];
  std::cout << "7-Scenes 150-160: " << err.size() << " of " << q.size() << " points accepted over 10 frames and back ("
            << 100.0 * err.size() / q.size() << "%), median forward-backward error " << median << " px\n";
  EXPECT_LT(median, 1.0);
  EXPECT_GT(err.size(), q.size() / 4);
}
