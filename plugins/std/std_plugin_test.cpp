#include "stages.hpp"

#include "bcse/testing.hpp"

#include <gtest/gtest.h>

using namespace bcse;
using bcse::testing::StageHarness;

namespace {
RgbdFrame flat_frame(float depth) {
  RgbdFrame f;
  f.intrinsics = {64, 48, 50.0, 50.0, 32.0, 24.0, 0.1, 5.0};
  f.depth = DepthImage(64, 48, 1, depth);
  f.T_base_camera = Pose::Identity();
  f.T_base_camera.translation() = Vec3(1.0, 2.0, 3.0);
  return f;
}
}  // namespace

TEST(StdLift, LiftsPixelWithDepthAndPose) {
  auto h = StageHarness::of<std_stages::Lift>();
  auto out = h.run("lift", {{"pixel", Value::make(Pixel{42.0, 24.0})}, {"frame", Value::make(flat_frame(2.0f))}});
  ASSERT_TRUE(out.at("valid").as<bool>());
  // u - cx = 10 px at z = 2 m, fx = 50 -> x = 0.4 m; then the camera's translation.
  const Vec3 p = out.at("point").as<Vec3>();
  EXPECT_NEAR(p.x(), 1.4, 1e-9);
  EXPECT_NEAR(p.y(), 2.0, 1e-9);
  EXPECT_NEAR(p.z(), 5.0, 1e-9);
}

TEST(StdLift, UsesMedianOfValidDepthAndRejectsHoles) {
  RgbdFrame f = flat_frame(0.0f);  // all invalid
  auto h = StageHarness::of<std_stages::Lift>({{"window", "1"}});
  auto out = h.run("lift", {{"pixel", Value::make(Pixel{10, 10})}, {"frame", Value::make(f)}});
  EXPECT_FALSE(out.at("valid").as<bool>());
  f.depth.at(11, 10) = 1.0f;  // one valid neighbour inside the 3x3 window
  out = h.run("lift", {{"pixel", Value::make(Pixel{10, 10})}, {"frame", Value::make(f)}});
  ASSERT_TRUE(out.at("valid").as<bool>());
  EXPECT_NEAR(out.at("point").as<Vec3>().z(), 3.0 + 1.0, 1e-9);
}

TEST(StdLift, RejectsParamOutOfRange) {
  try {
    StageHarness::of<std_stages::Lift>({{"window", "50"}});
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("param 'under_test.window' = 50 is out of range, expected a value in [0, 20]"),
              std::string::npos)
        << e.what();
  }
}

TEST(StdChance, SameSeedSameDrawsAndFrequencyNearP) {
  auto a = StageHarness::of<std_stages::Chance>({{"p", "0.3"}}, 7);
  auto b = StageHarness::of<std_stages::Chance>({{"p", "0.3"}}, 7);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    bool x = a.run("draw").at("hit").as<bool>();
    EXPECT_EQ(x, b.run("draw").at("hit").as<bool>());
    hits += x;
  }
  EXPECT_NEAR(hits / 2000.0, 0.3, 0.04);
}

TEST(StdCounter, DoneAtLimitAndResetsPerEpisode) {
  auto h = StageHarness::of<std_stages::Counter>({{"limit", "2"}});
  EXPECT_FALSE(h.run("next").at("done").as<bool>());
  auto out = h.run("next");
  EXPECT_EQ(out.at("count").as<std::int64_t>(), 2);
  EXPECT_TRUE(out.at("done").as<bool>());
  h.reset();
  EXPECT_EQ(h.run("next").at("count").as<std::int64_t>(), 1);
}

TEST(StdFlag, GivesItsConstant) {
  EXPECT_TRUE(StageHarness::of<std_stages::Flag>({{"value", "true"}}).run("get").at("value").as<bool>());
  EXPECT_FALSE(StageHarness::of<std_stages::Flag>().run("get").at("value").as<bool>());
}

TEST(StdText, GivesItsConstant) {
  EXPECT_EQ(StageHarness::of<std_stages::Text>({{"text", "not visible"}}).run("get").at("value").as<std::string>(),
            "not visible");
}

TEST(StdLift, AHoleAtThePixelTakesItsNearestValidNeighbours) {
  RgbdFrame f = flat_frame(0.0f);
  for (int v = 0; v < 48; ++v) f.depth.at(30, v) = 2.0f;  // a near surface 5 px left of the pixel
  for (int v = 0; v < 48; ++v) f.depth.at(42, v) = 4.0f;  // a far one 7 px right
  auto h = StageHarness::of<std_stages::Lift>({{"window", "1"}, {"max_radius", "8"}});
  auto out = h.run("lift", {{"pixel", Value::make(Pixel{35.5, 20.5})}, {"frame", Value::make(f)}});
  ASSERT_TRUE(out.at("valid").as<bool>());
  EXPECT_NEAR(out.at("point").as<Vec3>().z(), 3.0 + 2.0, 1e-9);  // the nearest valid depth, not the median of both
  auto h4 = StageHarness::of<std_stages::Lift>({{"window", "1"}, {"max_radius", "4"}});
  out = h4.run("lift", {{"pixel", Value::make(Pixel{35.5, 20.5})}, {"frame", Value::make(f)}});
  EXPECT_FALSE(out.at("valid").as<bool>());  // nothing valid within 4 px: refused
}
