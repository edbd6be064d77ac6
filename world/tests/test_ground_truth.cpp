// The ground-truth door reports each read and answers from the played history.
#include <bcse/world/ground_truth.hpp>

#include <gtest/gtest.h>

using namespace bcse::world;

TEST(GroundTruth, EveryReadIsReportedToTheObserver) {
  auto scene = std::make_shared<const Scene>(parse_scene(R"(
objects:
  - {name: red_mug, type: mug, radius: 0.04, height: 0.09, thickness: 0.006, position: [0.5, 0.05]}
  - {name: ball, type: sphere, radius: 0.03, position: [0.45, -0.1]}
events:
  - {action: pick_and_place, object: ball, to: [0.55, -0.12]}
queries:
  - {id: q1, instruction: "the handle", target: red_mug.handle}
)", "inline.yaml", "."));
  World w(*scene);
  HistoryOptions o;
  o.speed = 3;
  auto history = std::make_shared<const History>(w.play_history(o));
  GroundTruth gt(scene, history);
  std::vector<std::string> reads;
  gt.set_observer([&](std::string_view what) { reads.emplace_back(what); });
  EXPECT_EQ(gt.event_log().size(), 1u);
  const TargetTruth t = gt.target("q1");
  EXPECT_EQ(t.part, "handle");
  EXPECT_EQ(t.part_id, scene->part_id(scene->find("red_mug"), 1));
  EXPECT_TRUE(gt.target_visible("q1", gt.frame_count() - 1));
  // The handle's box sits beside the mug body on the handle side.
  const bcse::Vec3 mug = gt.final_pose("red_mug").translation();
  EXPECT_GT((t.box.center - mug).head<2>().norm(), 0.03);
  EXPECT_LT(t.box.extents.maxCoeff(), 0.08);
  EXPECT_THROW(gt.target("nope"), std::out_of_range);
  EXPECT_GE(reads.size(), 5u);
  EXPECT_EQ(reads.front(), "event_log");
  EXPECT_NE(std::find(reads.begin(), reads.end(), "target_pixels"), reads.end());
}
