#include "video_stages.hpp"

#include <bcse/testing.hpp>

#include <gtest/gtest.h>

using namespace bcse;
using bcse::testing::StageHarness;

namespace {
std::shared_ptr<RgbdFrame> frame(double stamp, float depth, double x_offset) {
  auto f = std::make_shared<RgbdFrame>();
  f->stamp = stamp;
  f->intrinsics = {64, 48, 50.0, 50.0, 32.0, 24.0, 0.1, 5.0};
  f->color = ColorImage(64, 48, 3);
  f->depth = DepthImage(64, 48, 1, depth);
  f->T_base_camera.translation() = Vec3(x_offset, 0, 0);
  return f;
}
}  // namespace

TEST(VideoExpandBox, ScalesAboutTheCentreInsideTheFrame) {
  auto h = StageHarness::of<video_stages::ExpandBox>({{"factor", "3"}});
  const auto out = h.run("expand", {{"box", Value::make(Box2D{10, 20, 20, 30})}, {"frame", Value::make(*frame(0, 1, 0))}});
  const Box2D b = out.at("expanded").as<Box2D>();
  EXPECT_DOUBLE_EQ(b.x0, 0.0);  // 15 - 15 clamps at the left edge
  EXPECT_DOUBLE_EQ(b.x1, 30.0);
  EXPECT_DOUBLE_EQ(b.y0, 10.0);
  EXPECT_DOUBLE_EQ(b.y1, 40.0);
}

TEST(VideoFrameAt, IndexesFromBothEndsAndRefusesOutside) {
  Video v;
  for (int i = 0; i < 3; ++i) v.frames.push_back(frame(i, 1, 0));
  auto h = StageHarness::of<video_stages::FrameAt>();
  EXPECT_DOUBLE_EQ(h.run("at", {{"video", Value::make(v)}, {"index", Value::make<std::int64_t>(-1)}})
                       .at("frame").as<RgbdFrame>().stamp, 2.0);
  EXPECT_DOUBLE_EQ(h.run("at", {{"video", Value::make(v)}, {"index", Value::make<std::int64_t>(1)}})
                       .at("frame").as<RgbdFrame>().stamp, 1.0);
  try {
    h.run("at", {{"video", Value::make(v)}, {"index", Value::make<std::int64_t>(3)}});
    FAIL();
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("index 3 is outside the video's 3 frames"), std::string::npos);
  }
}

TEST(VideoFrameAt, StrideVisitsAtLeastTheMllmsFrameCount) {
  EXPECT_EQ(video_stages::stride_for(71, 96), 1);   // a short history: every frame
  EXPECT_EQ(video_stages::stride_for(300, 96), 3);  // 100 of 300 frames visited
  EXPECT_EQ(video_stages::stride_for(200, 96), 2);  // 100 of 200
  EXPECT_EQ(video_stages::stride_for(0, 96), 1);
  Video v;
  for (int i = 0; i < 10; ++i) v.frames.push_back(frame(i, 1, 0));
  auto h = StageHarness::of<video_stages::FrameAt>({{"frames", "4"}});
  EXPECT_EQ(h.run("stride", {{"video", Value::make(v)}}).at("step").as<std::int64_t>(), 2);  // 0, 2, 4, 6, 8
}

TEST(VideoTracks, LiftsVisibleSamplesWithValidDepthIntoTheBaseFrame) {
  Video v;
  v.frames = {frame(0.0, 2.0f, 0.0), frame(0.1, 2.0f, 0.5), frame(0.2, 0.0f, 0.0), frame(0.3, 2.0f, 1.0)};
  // Sample 1 is visible, sample 2 visible but on no depth at all, sample 3 occluded.
  PixelTracks t{{{{32, 24}, {42, 24}, {32, 24}, {32, 24}}}, {{true, true, true, false}}};
  auto h = StageHarness::of<video_stages::Tracks>();
  const auto out = h.run("lift", {{"tracks", Value::make(t)}, {"video", Value::make(v)}});
  ASSERT_TRUE(out.at("valid").as<bool>());
  const Track3D P = out.at("track").as<Track3D>();
  ASSERT_EQ(P.points.size(), 2u);
  EXPECT_NEAR(P.points[1].x(), 0.5 + 10.0 * 2.0 / 50.0, 1e-9);  // camera moved 0.5 m, pixel 10 px right at 2 m
  EXPECT_NEAR(P.points[1].z(), 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(P.stamps[1], 0.1);
  EXPECT_FALSE(h.run("at_end", {{"tracks", Value::make(t)}}).at("visible_at_end").as<bool>());
  const auto seen = h.run("last_seen", {{"tracks", Value::make(t)}, {"video", Value::make(v)}});
  EXPECT_EQ(seen.at("index").as<std::int64_t>(), 2);
  EXPECT_DOUBLE_EQ(seen.at("frame").as<RgbdFrame>().stamp, 0.2);
  const PixelTracks cut = h.run("cut", {{"tracks", Value::make(t)}, {"index", Value::make<std::int64_t>(0)}})
                              .at("cut").as<PixelTracks>();
  EXPECT_EQ(cut.visible[0], (std::vector<bool>{true, false, false, false}));
  EXPECT_EQ(cut.tracks[0][1].u, 42.0);  // positions are kept
  auto strict = StageHarness::of<video_stages::Tracks>({{"min_points", "3"}});
  EXPECT_FALSE(strict.run("lift", {{"tracks", Value::make(t)}, {"video", Value::make(v)}}).at("valid").as<bool>());
}

TEST(VideoTracks, APointIsAOneSampleTrackWithoutPath) {
  // belief.event_prior reads one sample as a zero-length path: Sigma_e = delta_0^2 I about it.
  auto h = StageHarness::of<video_stages::Tracks>();
  const Track3D P = h.run("at_point", {{"point", Value::make(Vec3(0.4, -0.1, 0.05))}}).at("track").as<Track3D>();
  ASSERT_EQ(P.points.size(), 1u);
  ASSERT_EQ(P.stamps.size(), 1u);
  EXPECT_EQ(P.points[0], Vec3(0.4, -0.1, 0.05));
}
