#include "oracle_reasoner.hpp"

#include <bcse/ground_truth.hpp>
#include <bcse/testing.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace bcse;
using bcse::testing::StageHarness;

namespace {

// A 64x48 world: "cup" (id 3) fills [10,20)x[10,20) in frame t=1, its handle
// (part id 7) is [20,23)x[12,16); frame t=2 shows nothing.
class BoxTruth : public GroundTruth {
 public:
  BoxTruth() : inst_(64, 48), part_(64, 48) {
    for (int y = 10; y < 20; ++y)
      for (int x = 10; x < 20; ++x) inst_.at(x, y) = 3;
    for (int y = 12; y < 16; ++y)
      for (int x = 20; x < 23; ++x) inst_.at(x, y) = 3, part_.at(x, y) = 7;
  }
  EventRecord events() const override { return {{"move", "pear", "", 0, 1}, {"cover", "cup", "pear", 1, 2}}; }
  std::string target() const override { return target_; }
  OrientedBox3 target_box() const override { return {}; }
  int mask_id(const std::string& n) const override { return n == "cup" ? 3 : n == "cup.handle" ? 7 : 0; }
  std::optional<MaskImage> instance_mask(double t) const override { return mask(t, inst_); }
  std::optional<MaskImage> part_mask(double t) const override { return mask(t, part_); }
  std::optional<bcse::OrientedBox3> target_box_at(double) const override { return std::nullopt; }
  std::optional<bcse::Pose> instance_pose(int, double) const override { return std::nullopt; }
  std::string grasped() const override { return ""; }
  std::string target_ = "cup";

 private:
  std::optional<MaskImage> mask(double t, const MaskImage& m) const {
    if (t == 1.0) return m;
    if (t == 2.0) return MaskImage(64, 48);
    return std::nullopt;
  }
  MaskImage inst_, part_;
};

RgbdFrame frame_at(double t) {
  RgbdFrame f;
  f.stamp = t;
  f.intrinsics = {64, 48, 50, 50, 32, 24, 0.1, 5};
  return f;
}

std::map<std::string, Value> at(double t) { return {{"target", Value::make(std::string("cup"))}, {"frame", Value::make(frame_at(t))}}; }

}  // namespace

TEST(OracleReasoner, PointsAtTheTargetPixelNearestItsCentroid) {
  BoxTruth gt;
  auto h = StageHarness::of<oracle::OracleReasoner>();
  h.set_ground_truth(&gt);
  auto out = h.run("point", at(1.0));
  ASSERT_TRUE(out.at("visible").as<bool>());
  const Pixel px = out.at("pixel").as<Pixel>();
  // 112 pixels: x mean = (100*14.5 + 12*21) / 112 = 15.196, y mean = 14.5 (plus half-pixel centres).
  EXPECT_DOUBLE_EQ(px.u, 15.5);
  EXPECT_DOUBLE_EQ(px.v, 14.5);
  EXPECT_GT(h.ground_truth_reads(), 0);
}

TEST(OracleReasoner, NotVisibleWhenAbsentOrOutsideTheBox) {
  BoxTruth gt;
  auto h = StageHarness::of<oracle::OracleReasoner>();
  h.set_ground_truth(&gt);
  EXPECT_FALSE(h.run("point", at(2.0)).at("visible").as<bool>());
  auto in = at(1.0);
  in["box"] = Value::make(Box2D{30, 30, 60, 46});
  EXPECT_FALSE(h.run("point", in).at("visible").as<bool>());
  in["box"] = Value::make(Box2D{0, 0, 16, 48});  // left part of the cup: 60 pixels
  auto out = h.run("point", in);
  ASSERT_TRUE(out.at("visible").as<bool>());
  EXPECT_LT(out.at("pixel").as<Pixel>().u, 16.0);
}

TEST(OracleReasoner, PartTargetsUsePartMasks) {
  BoxTruth gt;
  auto h = StageHarness::of<oracle::OracleReasoner>({{"min_pixels", "5"}});
  h.set_ground_truth(&gt);
  auto in = at(1.0);
  in["target"] = Value::make(std::string("cup.handle"));
  const Pixel px = h.run("point", in).at("pixel").as<Pixel>();
  EXPECT_GE(px.u, 20.0);
  EXPECT_LT(px.u, 23.0);
  in["pixel"] = Value::make(px);
  in.erase("box");
  EXPECT_TRUE(h.run("verify", in).at("match").as<bool>());
  in["pixel"] = Value::make(Pixel{12.5, 12.5});  // the cup's body, not its handle
  EXPECT_FALSE(h.run("verify", in).at("match").as<bool>());
}

TEST(OracleReasoner, MissRateAndPixelNoiseFollowTheErrorModel) {
  BoxTruth gt;
  auto h = StageHarness::of<oracle::OracleReasoner>({{"miss_rate", "0.25"}, {"pixel_noise", "2.0"}}, 9);
  h.set_ground_truth(&gt);
  int misses = 0, n = 0;
  double s = 0, s2 = 0;
  for (int i = 0; i < 2000; ++i) {
    auto out = h.run("point", at(1.0));
    if (!out.at("visible").as<bool>()) {
      ++misses;
      continue;
    }
    const double d = out.at("pixel").as<Pixel>().u - 15.5;
    s += d, s2 += d * d, ++n;
  }
  EXPECT_NEAR(misses / 2000.0, 0.25, 0.03);
  EXPECT_NEAR(s / n, 0.0, 0.2);
  EXPECT_NEAR(std::sqrt(s2 / n), 2.0, 0.15);
}

TEST(OracleReasoner, SameSeedSameAnswers) {
  BoxTruth gt;
  auto a = StageHarness::of<oracle::OracleReasoner>({{"pixel_noise", "3"}}, 4);
  auto b = StageHarness::of<oracle::OracleReasoner>({{"pixel_noise", "3"}}, 4);
  a.set_ground_truth(&gt);
  b.set_ground_truth(&gt);
  for (int i = 0; i < 20; ++i)
    EXPECT_EQ(a.run("point", at(1.0)).at("pixel").as<Pixel>().u, b.run("point", at(1.0)).at("pixel").as<Pixel>().u);
}

TEST(OracleReasoner, RecordSelectAndLocateFromTruth) {
  BoxTruth gt;
  auto h = StageHarness::of<oracle::OracleReasoner>({{"box_margin", "2"}});
  h.set_ground_truth(&gt);
  auto events = h.run("record", {{"video", Value::make(Video{})}}).at("events");
  EXPECT_EQ(events.as<EventRecord>().size(), 2u);
  auto sel = h.run("select", {{"events", events}, {"instruction", Value::make(std::string("the cup that covers the pear"))}});
  EXPECT_EQ(sel.at("target").as<std::string>(), "cup");
  EXPECT_EQ(sel.at("cue").as<std::string>(), "cover cup pear");
  auto loc = h.run("locate", {{"video", Value::make(Video{})}, {"cue", sel.at("cue")}, {"frame", Value::make(frame_at(1.0))}});
  ASSERT_TRUE(loc.at("found").as<bool>());
  const Box2D b = loc.at("box").as<Box2D>();
  EXPECT_EQ(b.x0, 8);
  EXPECT_EQ(b.y0, 8);
  EXPECT_EQ(b.x1, 25);
  EXPECT_EQ(b.y1, 22);
}

TEST(OracleReasoner, RefusesToRunWithoutGroundTruth) {
  auto h = StageHarness::of<oracle::OracleReasoner>();
  try {
    h.run("point", at(1.0));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("reasoner.oracle reads simulation ground truth"), std::string::npos);
  }
}
