#include "truth_history.hpp"

#include <bcse/testing.hpp>
#include <gtest/gtest.h>

using namespace bcse;

namespace {
// History of three frames: the mug moves from x = 0.3 to 0.5 and is hidden in the last.
struct History : GroundTruth {
  std::string name = "mug";
  EventRecord events() const override { return {}; }
  std::string target() const override { return name; }
  OrientedBox3 target_box() const override { return box(0.5); }
  int mask_id(const std::string& o) const override { return o == "mug" ? 7 : o == "mug.handle" ? 9 : 0; }
  std::optional<MaskImage> instance_mask(double stamp) const override {
    MaskImage m(10, 10, 1, 0);
    if (stamp < 2) std::fill(m.data.begin(), m.data.begin() + 40, 7);
    return m;
  }
  std::optional<MaskImage> part_mask(double) const override { return std::nullopt; }
  std::optional<OrientedBox3> target_box_at(double stamp) const override {
    if (stamp > 2.5) return std::nullopt;
    return box(0.3 + 0.1 * stamp);
  }
  std::optional<Pose> instance_pose(int, double) const override { return std::nullopt; }
  std::string grasped() const override { return ""; }
  static OrientedBox3 box(double x) {
    OrientedBox3 b;
    b.center = Vec3(x, 0, 0.05);
    return b;
  }
};

Video three_frames() {
  Video v;
  for (double s : {0.0, 1.0, 2.0}) {
    auto f = std::make_shared<RgbdFrame>();
    f->stamp = s;
    v.frames.push_back(f);
  }
  return v;
}
}  // namespace

TEST(TruthEventTrack, VisibleSamplesOfTheTrueTrackThroughTheRecordedDoor) {
  History gt;
  auto h = bcse::testing::StageHarness::of<truth::EventTrack>();
  h.set_ground_truth(&gt);
  auto out = h.run("track", {{"video", Value::make(three_frames())}});
  const auto& t = out.at("track").as<Track3D>();
  ASSERT_EQ(t.points.size(), 2u);  // the hidden last frame is not a visible sample
  EXPECT_DOUBLE_EQ(t.points.back().x(), 0.4);
  EXPECT_TRUE(out.at("valid").as<bool>());
  EXPECT_GE(h.ground_truth_reads(), 1);

  auto all = bcse::testing::StageHarness::of<truth::EventTrack>({{"visible_only", "false"}});
  all.set_ground_truth(&gt);
  EXPECT_EQ(all.run("track", {{"video", Value::make(three_frames())}}).at("track").as<Track3D>().points.size(), 3u);
}

TEST(TruthEventTrack, APartIsTrackedWhileItsObjectShows) {
  // The handle never shows in the part masks (turned away), the mug does: the
  // track follows the mug's visible frames, as a recovered track would.
  History gt;
  gt.name = "mug.handle";
  auto h = bcse::testing::StageHarness::of<truth::EventTrack>();
  h.set_ground_truth(&gt);
  auto out = h.run("track", {{"video", Value::make(three_frames())}});
  EXPECT_EQ(out.at("track").as<Track3D>().points.size(), 2u);
}

TEST(TruthEventTrack, WithoutGroundTruthSaysSo) {
  auto h = bcse::testing::StageHarness::of<truth::EventTrack>();
  try {
    h.run("track", {{"video", Value::make(three_frames())}});
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("needs ground truth"), std::string::npos);
  }
}

TEST(TruthTargetBox, GivesTheAnnotatedBox) {
  History gt;
  auto h = bcse::testing::StageHarness::of<truth::TargetBox>();
  h.set_ground_truth(&gt);
  EXPECT_DOUBLE_EQ(h.run("get").at("box").as<OrientedBox3>().center.x(), 0.5);
}

TEST(TruthTargetBox, TheEvaluationTwinGivesTheSameBoxAndCountsAsEvaluation) {
  // beyondcse.yaml draws the true box into its pictures through metric.target_box:
  // the run record must count that read as evaluation, not as the method's.
  EXPECT_TRUE(bcse::is_evaluation_stage(truth::TargetBox::evaluation_spec().type));
  EXPECT_FALSE(bcse::is_evaluation_stage(truth::TargetBox::spec().type));
  History gt;
  auto h = bcse::testing::StageHarness::of<truth::TargetBox>();
  h.set_ground_truth(&gt);
  const auto box = h.run("get", {}).at("box").as<OrientedBox3>();
  EXPECT_DOUBLE_EQ(box.center.x(), gt.target_box().center.x());
  EXPECT_GE(h.ground_truth_reads(), 1);
}
