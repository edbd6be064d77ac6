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
  EventRecord events() const override { return events_; }
  std::string target() const override { return target_; }
  OrientedBox3 target_box() const override { return {}; }
  int mask_id(const std::string& n) const override {
    const auto it = ids_.find(n);
    return it == ids_.end() ? 0 : it->second;
  }
  std::optional<MaskImage> instance_mask(double t) const override { return mask(t, inst_); }
  std::optional<MaskImage> part_mask(double t) const override { return mask(t, part_); }
  std::optional<bcse::OrientedBox3> target_box_at(double) const override { return std::nullopt; }
  std::optional<bcse::Pose> instance_pose(int, double) const override { return std::nullopt; }
  std::string grasped() const override { return ""; }

  std::string target_ = "cup";
  EventRecord events_{{"move", "pear", "", 0, 1}, {"cover", "cup", "pear", 1, 2}};
  std::map<std::string, int> ids_{{"cup", 3}, {"cup.handle", 7}, {"pear", 4}};

 private:
  std::optional<MaskImage> mask(double t, const MaskImage& m) const {
    if (t == 1.0) return m;
    if (t == 2.0) return MaskImage(64, 48);
    return std::nullopt;
  }
  MaskImage inst_, part_;
};

// The phrasing of the shipped scenes over a record with two mugs, a can, a cover and a basket.
class TableTruth : public BoxTruth {
 public:
  TableTruth() {
    events_ = {{"pick_and_place", "green_mug", "", 0, 1},  {"pick_and_place", "yellow_mug", "", 1, 2},
               {"pick_and_place", "orange_can", "", 2, 3}, {"cover", "blue_cup", "ball", 3, 4},
               {"put_into", "pear", "basket", 4, 5}};
    ids_ = {{"green_mug", 3},  {"green_mug.handle", 7}, {"yellow_mug", 4}, {"yellow_mug.handle", 8}, {"orange_can", 5},
            {"blue_cup", 6},   {"ball", 9},             {"pear", 10},      {"basket", 11}};
    target_ = "green_mug.handle";
  }
};

RgbdFrame frame_at(double t) {
  RgbdFrame f;
  f.stamp = t;
  f.intrinsics = {64, 48, 50, 50, 32, 24, 0.1, 5};
  return f;
}

std::map<std::string, Value> at(double t, const std::string& target = "cup") {
  return {{"target", Value::make(target)}, {"frame", Value::make(frame_at(t))}};
}

using Overrides = std::map<std::string, std::string>;
// Every error at a high rate, and the preset that turns them all off.
const Overrides kAllErrors{{"record_drop_rate", "0.5"}, {"record_swap_rate", "0.5"}, {"select_error_rate", "0.5"},
                           {"locate_miss_rate", "0.5"}, {"box_jitter", "0.5"},       {"miss_rate", "0.5"},
                           {"pixel_noise", "5"},        {"verify_false_reject_rate", "0.5"},
                           {"verify_false_accept_rate", "0.5"}};
Overrides with(Overrides o, const Overrides& more) {
  for (const auto& [k, v] : more) o[k] = v;
  return o;
}
const Overrides kPerfect{{"perfect", "true"}};

// k successes of n trials at rate p lie within 4 standard deviations (a false alarm is < 1e-4).
void expect_binomial(long k, long n, double p, const std::string& what) {
  const double sd = std::sqrt(n * p * (1 - p));
  EXPECT_LE(std::abs(k - n * p), 4 * sd + 1e-9) << what << ": " << k << " of " << n << " at rate " << p;
}

std::string select_target(StageHarness& h, const std::string& instruction) {
  auto events = h.run("record", {{"video", Value::make(Video{})}}).at("events");
  return h.run("select", {{"events", events}, {"instruction", Value::make(instruction)}}).at("target").as<std::string>();
}

Value video() { return Value::make(Video{}); }

}  // namespace

TEST(OracleReasoner, PointsAtTheTargetPixelNearestItsCentroid) {
  BoxTruth gt;
  auto h = StageHarness::of<oracle::OracleReasoner>(kPerfect);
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
  auto h = StageHarness::of<oracle::OracleReasoner>(with(kPerfect, {{"min_pixels", "20"}}));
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

TEST(OracleReasoner, ASliverIsNotVisibleByDefault) {
  BoxTruth gt;
  auto h = StageHarness::of<oracle::OracleReasoner>(kPerfect);
  h.set_ground_truth(&gt);
  auto in = at(1.0);
  in["box"] = Value::make(Box2D{0, 0, 12, 48});  // a 2-pixel strip of the cup: 20 pixels
  EXPECT_FALSE(h.run("point", in).at("visible").as<bool>());
  in["box"] = Value::make(Box2D{0, 0, 19, 48});  // 90 pixels: still under the default 100
  EXPECT_FALSE(h.run("point", in).at("visible").as<bool>());
  in.erase("box");  // the whole cup, 112 pixels
  EXPECT_TRUE(h.run("point", in).at("visible").as<bool>());
}

TEST(OracleReasoner, PartTargetsUsePartMasks) {
  BoxTruth gt;
  auto h = StageHarness::of<oracle::OracleReasoner>(with(kPerfect, {{"min_pixels", "5"}}));
  h.set_ground_truth(&gt);
  auto in = at(1.0, "cup.handle");
  const Pixel px = h.run("point", in).at("pixel").as<Pixel>();
  EXPECT_GE(px.u, 20.0);
  EXPECT_LT(px.u, 23.0);
  in["pixel"] = Value::make(px);
  EXPECT_TRUE(h.run("verify", in).at("match").as<bool>());
  in["pixel"] = Value::make(Pixel{12.5, 12.5});  // the cup's body, not its handle
  EXPECT_FALSE(h.run("verify", in).at("match").as<bool>());
}

TEST(OracleReasoner, PerfectGivesExactAnswersWhateverTheRates) {
  BoxTruth gt;
  auto h = StageHarness::of<oracle::OracleReasoner>(with(kAllErrors, {{"perfect", "true"}, {"box_margin", "2"}}));
  h.set_ground_truth(&gt);
  for (int i = 0; i < 200; ++i) {
    const auto events = h.run("record", {{"video", video()}}).at("events");
    const EventRecord& ev = events.as<EventRecord>();
    ASSERT_EQ(ev.size(), 2u);
    EXPECT_EQ(ev[0].object, "pear");
    EXPECT_EQ(ev[1].action, "cover");
    auto sel = h.run("select", {{"events", events}, {"instruction", Value::make(std::string("the cup that covers the pear"))}});
    EXPECT_EQ(sel.at("target").as<std::string>(), "cup");
    EXPECT_EQ(sel.at("cue").as<std::string>(), "cover cup pear -> cup");
    auto loc = h.run("locate", {{"video", video()}, {"cue", sel.at("cue")}, {"frame", Value::make(frame_at(1.0))}});
    ASSERT_TRUE(loc.at("found").as<bool>());
    const Box2D b = loc.at("box").as<Box2D>();
    EXPECT_EQ(b.x0, 8);
    EXPECT_EQ(b.y0, 8);
    EXPECT_EQ(b.x1, 25);
    EXPECT_EQ(b.y1, 22);
    auto out = h.run("point", at(1.0));
    ASSERT_TRUE(out.at("visible").as<bool>());
    EXPECT_EQ(out.at("pixel").as<Pixel>().u, 15.5);
    auto in = at(1.0);
    in["pixel"] = Value::make(Pixel{12.5, 12.5});
    EXPECT_TRUE(h.run("verify", in).at("match").as<bool>());
    in["pixel"] = Value::make(Pixel{40.5, 40.5});
    EXPECT_FALSE(h.run("verify", in).at("match").as<bool>());
  }
}

TEST(OracleReasoner, SelectReadsTheInstructionAgainstTheRecord) {
  TableTruth gt;  // its true target is green_mug.handle: Select must not read it
  auto h = StageHarness::of<oracle::OracleReasoner>(kPerfect);
  h.set_ground_truth(&gt);
  const std::pair<const char*, const char*> cases[] = {
      {"pick up the handle of the mug that was moved first", "green_mug.handle"},
      {"pick up the mug by the handle of the mug that was moved first", "green_mug.handle"},
      {"pick up the mug that was moved second", "yellow_mug"},
      {"pick up the handle of the mug that was moved second", "yellow_mug.handle"},
      {"pick up the can that was moved last", "orange_can"},
      {"the cup that covers the ball", "blue_cup"},
      {"pick up the cup that was used to cover something", "blue_cup"},
      {"the object that was covered last", "ball"},
      {"pick up the pear that was put into the basket", "pear"},
      {"Pick up the yellow mug.", "yellow_mug"},
      {"the can moved last", "orange_can"},
  };
  for (const auto& [instruction, want] : cases) EXPECT_EQ(select_target(h, instruction), want) << instruction;
}

TEST(OracleReasoner, AWrongInstructionGivesAWrongTarget) {
  TableTruth gt;
  auto h = StageHarness::of<oracle::OracleReasoner>(kPerfect);
  h.set_ground_truth(&gt);
  // The query is about the first mug; an instruction that says "second" gets the other mug.
  const std::string got = select_target(h, "pick up the handle of the mug that was moved second");
  EXPECT_NE(got, gt.target());
  EXPECT_EQ(got, "yellow_mug.handle");
  // An instruction that matches no event of the record is an error that says so.
  try {
    select_target(h, "pick up the banana that was thrown away");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("no event of the record (5 events) matches the instruction 'pick up the banana"),
              std::string::npos)
        << e.what();
  }
}

TEST(OracleReasoner, RecordDropsAndSwapsEventsAtTheirRates) {
  BoxTruth gt;
  auto drops = StageHarness::of<oracle::OracleReasoner>({{"record_drop_rate", "0.2"}, {"record_swap_rate", "0"}}, 3);
  drops.set_ground_truth(&gt);
  long dropped = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) dropped += 2 - static_cast<long>(drops.run("record", {{"video", video()}}).at("events").as<EventRecord>().size());
  expect_binomial(dropped, 2 * n, 0.2, "dropped events");

  auto swaps = StageHarness::of<oracle::OracleReasoner>({{"record_drop_rate", "0"}, {"record_swap_rate", "0.3"}}, 4);
  swaps.set_ground_truth(&gt);
  long swapped = 0;
  for (int i = 0; i < n; ++i) {
    const auto ev = swaps.run("record", {{"video", video()}}).at("events").as<EventRecord>();
    ASSERT_EQ(ev.size(), 2u);
    swapped += ev[0].action == "cover";
    EXPECT_LT(ev[0].t_start, ev[1].t_start);  // times stay in order: the record claims the cover came first
  }
  expect_binomial(swapped, n, 0.3, "swapped pairs");
}

TEST(OracleReasoner, SelectPicksTheDistractorAtItsRate) {
  TableTruth gt;
  auto h = StageHarness::of<oracle::OracleReasoner>(with(kPerfect, {{"perfect", "false"}, {"record_drop_rate", "0"},
                                                                     {"record_swap_rate", "0"}, {"select_error_rate", "0.25"}}),
                                                    5);
  h.set_ground_truth(&gt);
  long wrong = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const std::string t = select_target(h, "pick up the handle of the mug that was moved first");
    if (t != "green_mug.handle") {
      ++wrong;
      EXPECT_EQ(t, "yellow_mug.handle");  // the other mug, part kept
    }
  }
  expect_binomial(wrong, n, 0.25, "wrong selections");
}

TEST(OracleReasoner, LocateMissesAndJittersAtItsRates) {
  BoxTruth gt;
  auto h = StageHarness::of<oracle::OracleReasoner>({{"locate_miss_rate", "0.2"}, {"box_jitter", "0.1"}, {"box_margin", "2"}}, 6);
  h.set_ground_truth(&gt);
  long found = 0;
  double s = 0, s2 = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    auto loc = h.run("locate", {{"video", video()}, {"cue", Value::make(std::string("cover cup pear -> cup"))},
                                {"frame", Value::make(frame_at(1.0))}});
    if (!loc.at("found").as<bool>()) continue;
    ++found;
    const double d = loc.at("box").as<Box2D>().x0 - 8;
    s += d, s2 += d * d;
  }
  expect_binomial(n - found, n, 0.2, "missed boxes");
  // Each edge moves by 0.1 of the 17-pixel box width.
  EXPECT_NEAR(s / found, 0.0, 0.15);
  EXPECT_NEAR(std::sqrt(s2 / found), 1.7, 0.15);
}

TEST(OracleReasoner, PointMissesAndJittersAtItsRates) {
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
  expect_binomial(misses, 2000, 0.25, "missed points");
  EXPECT_NEAR(s / n, 0.0, 0.2);
  EXPECT_NEAR(std::sqrt(s2 / n), 2.0, 0.15);
}

TEST(OracleReasoner, VerifyErrsBothWaysAtItsRates) {
  BoxTruth gt;
  auto h = StageHarness::of<oracle::OracleReasoner>({{"verify_false_reject_rate", "0.1"}, {"verify_false_accept_rate", "0.3"}}, 8);
  h.set_ground_truth(&gt);
  long rejected = 0, accepted = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    auto in = at(1.0);
    in["pixel"] = Value::make(Pixel{12.5, 12.5});
    rejected += !h.run("verify", in).at("match").as<bool>();
    in["pixel"] = Value::make(Pixel{40.5, 40.5});
    accepted += h.run("verify", in).at("match").as<bool>();
  }
  expect_binomial(rejected, n, 0.1, "false rejections");
  expect_binomial(accepted, n, 0.3, "false acceptances");
}

TEST(OracleReasoner, DefaultsErrInEveryStage) {
  // With the documented defaults, every stage errs sometimes over many seeded calls.
  TableTruth gt;
  auto h = StageHarness::of<oracle::OracleReasoner>({}, 10);
  h.set_ground_truth(&gt);
  int short_records = 0, wrong = 0, no_box = 0, misses = 0, rejects = 0;
  for (int i = 0; i < 400; ++i) {
    auto events = h.run("record", {{"video", video()}}).at("events");
    short_records += events.as<EventRecord>().size() < 5;
    try {
      wrong += h.run("select", {{"events", events}, {"instruction", Value::make(std::string("the cup that covers the ball"))}})
                   .at("target")
                   .as<std::string>() != "blue_cup";
    } catch (const std::exception&) {
      ++wrong;  // its event was dropped
    }
    no_box += !h.run("locate", {{"video", video()}, {"cue", Value::make(std::string("-> green_mug"))}, {"frame", Value::make(frame_at(1.0))}})
                   .at("found")
                   .as<bool>();
    misses += !h.run("point", at(1.0, "green_mug")).at("visible").as<bool>();
    auto in = at(1.0, "green_mug");
    in["pixel"] = Value::make(Pixel{12.5, 12.5});
    rejects += !h.run("verify", in).at("match").as<bool>();
  }
  for (int k : {short_records, wrong, no_box, misses, rejects}) {
    EXPECT_GT(k, 0);
    EXPECT_LT(k, 120);
  }
}

TEST(OracleReasoner, SameSeedSameAnswers) {
  BoxTruth gt;
  auto a = StageHarness::of<oracle::OracleReasoner>({{"pixel_noise", "3"}}, 4);
  auto b = StageHarness::of<oracle::OracleReasoner>({{"pixel_noise", "3"}}, 4);
  a.set_ground_truth(&gt);
  b.set_ground_truth(&gt);
  for (int i = 0; i < 20; ++i) {
    const auto pa = a.run("point", at(1.0)), pb = b.run("point", at(1.0));
    ASSERT_EQ(pa.at("visible").as<bool>(), pb.at("visible").as<bool>());
    if (pa.at("visible").as<bool>()) {
      EXPECT_EQ(pa.at("pixel").as<Pixel>().u, pb.at("pixel").as<Pixel>().u);
    }
  }
}

TEST(OracleReasoner, EveryOperationReadsGroundTruthAndRefusesWithoutIt) {
  BoxTruth gt;
  auto h = StageHarness::of<oracle::OracleReasoner>(kPerfect);
  h.set_ground_truth(&gt);
  int reads = h.ground_truth_reads();
  auto events = h.run("record", {{"video", video()}}).at("events");
  EXPECT_GT(h.ground_truth_reads(), reads);
  reads = h.ground_truth_reads();
  h.run("select", {{"events", events}, {"instruction", Value::make(std::string("the cup that covers the pear"))}});
  EXPECT_GT(h.ground_truth_reads(), reads);

  auto none = StageHarness::of<oracle::OracleReasoner>();
  try {
    none.run("point", at(1.0));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("reasoner.oracle reads simulation ground truth"), std::string::npos);
  }
}
