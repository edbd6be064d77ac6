// Running programs: values, loops, branches, failures, ground-truth marking,
// determinism and run records.
#include "bcse/framework/loader.hpp"
#include "bcse/framework/scheduler.hpp"
#include "bcse/ground_truth.hpp"
#include "bcse/roles/robot_driver.hpp"
#include "temp_files.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

using namespace bcse;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

class FakeTruth : public GroundTruth {
 public:
  EventRecord events() const override { return {{"pick_and_place", "cup", "", 0, 1}}; }
  std::string target() const override { return "cup"; }
  OrientedBox3 target_box() const override { return {}; }
  int mask_id(const std::string&) const override { return 1; }
  std::optional<MaskImage> instance_mask(double) const override { return std::nullopt; }
  std::optional<MaskImage> part_mask(double) const override { return std::nullopt; }
  std::optional<bcse::OrientedBox3> target_box_at(double) const override { return std::nullopt; }
  std::optional<bcse::Pose> instance_pose(int, double) const override { return std::nullopt; }
  std::string grasped() const override { return ""; }
};

// A driver over a list of numbered episodes; a real driver's contract minus the arm.
class ListDriver : public RobotDriver {
 public:
  std::vector<EpisodeSpec> episodes(const std::string&, Context&) override {
    return {{"s", "q0", "first", 0, 0}, {"s", "q1", "second", 0, 0}, {"s", "q2", "third", 0, 0}};
  }
  void reset(const EpisodeSpec& e, Context&) override { query_ = e.query; }
  Video history(Context&) override {
    Video v;
    auto f = std::make_shared<RgbdFrame>();
    f->stamp = 1.5;
    v.frames.push_back(f);
    return v;
  }
  RgbdFrame observe(Context&) override { return {}; }
  std::optional<JointVector> reach_camera(const Pose&, const Map*, Context&) override { return std::nullopt; }
  MotionResult move_camera(const Pose&, const Map*, Context&) override { return {false, "no arm"}; }
  MotionResult move_joints(const std::vector<JointVector>&, const Map*, Context&) override { return {false, "no arm"}; }
  GraspResult grasp(const Grasp&, const Map*, Context&) override { return {false, false, "no arm"}; }
  JointVector joints(Context&) override { return {}; }
  const GroundTruth* ground_truth() const override { return &truth_; }

 private:
  std::string query_;
  FakeTruth truth_;
};

// Reads the instruction; throws on the second episode; peeks at ground truth when asked.
class Judge : public Stage {
 public:
  void configure(const Params& p, Context&) override { peek_ = p.get_bool("peek"); }
  void run(std::string_view, Io& io, Context& ctx) override {
    const std::string& instr = io.in<std::string>("instruction");
    if (instr == "second") throw std::runtime_error("cannot judge '" + instr + "'");
    if (peek_) ctx.ground_truth();
    io.out("ok", instr.size() > 3);
    io.out("seed", static_cast<std::int64_t>(ctx.seed() % 1000003));
  }

 private:
  bool peek_ = false;
};

// Declares a double output but writes an int: a plugin bug the scheduler must pin on it.
class Liar : public Stage {
 public:
  void run(std::string_view, Io& io, Context&) override { io.out("y", std::int64_t{1}); }
};

Registry& registry() {
  static Registry reg = [] {
    Registry r;
    EXPECT_TRUE(load_plugins({fs::path(BCSE_FIXTURE_DIR) / "good", fs::path(BCSE_PLUGIN_DIR)}, r).empty());
    r.add<ListDriver>({.type = "test.driver", .description = "episodes from a list", .params = {}});
    r.add<Judge>({.type = "test.judge",
                  .description = "judges the instruction",
                  .params = {param_bool("peek", false, "read ground truth")},
                  .ops = {{"judge", "", {in_port("instruction", "string", ""), out_port("ok", "bool", ""),
                                         out_port("seed", "int", "")}}}});
    // The same stage as an evaluation stage (the metric. namespace).
    r.add<Judge>({.type = "metric.judge",
                  .description = "judges the instruction, as a metric",
                  .params = {param_bool("peek", false, "read ground truth")},
                  .ops = {{"judge", "", {in_port("instruction", "string", ""), out_port("ok", "bool", ""),
                                         out_port("seed", "int", "")}}}});
    r.add<Liar>({.type = "test.liar", .description = "writes the wrong type", .params = {},
                 .ops = {{"go", "", {out_port("y", "double", ""), out_port("ok", "bool", "")}}}});
    return r;
  }();
  return reg;
}

fs::path write_temp(const std::string& name, const std::string& text) {
  return bcse::test::write_temp("bcse-scheduler-test", name, text);
}

const char* kDriverPipeline = R"(bcse: 1
name: judged
stages:
  robot: {plugin: test.driver}
  judge: {plugin: test.judge, params: {peek: true}}
  other: {plugin: test.judge}
program:
  - call: robot.history
  - call: judge.judge
  - call: other.judge
    out: {ok: ok2, seed: seed2}
result:
  success: ok
  record: [ok, seed, seed2]
)";

}  // namespace

TEST(Scheduler, RunsLoopAndBranchWithValuesFlowingByName) {
  Pipeline p = load_pipeline(fs::path(BCSE_TEST_PIPELINES) / "good" / "base.yaml", registry());
  RunSummary s = run_pipeline(p, registry(), {});
  ASSERT_EQ(s.episodes.size(), 1u);
  const auto& e = s.episodes[0];
  EXPECT_EQ(e.status, EpisodeResult::Status::Success) << e.cause;
  json v = json::parse(e.values_json);
  EXPECT_DOUBLE_EQ(v["value"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(v["doubled"].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(v["result"].get<double>(), 8.0);
  ASSERT_EQ(e.steps.size(), 3u);  // emit, one loop iteration (flag already true), then-branch
  EXPECT_EQ(e.steps[1].iteration, 1);
}

TEST(Scheduler, LoopRunsToItsBudgetWhenTheConditionNeverHolds) {
  Pipeline p = load_pipeline(fs::path(BCSE_TEST_PIPELINES) / "good" / "base.yaml", registry(),
                             {{"src.value", "-1"}, {"grow.budget", "4"}});
  RunSummary s = run_pipeline(p, registry(), {});
  const auto& e = s.episodes[0];
  EXPECT_EQ(e.status, EpisodeResult::Status::Failed);
  EXPECT_EQ(e.cause, "'flag' is false");
  int loop_steps = 0;
  for (const auto& st : e.steps) loop_steps += st.path == "program[1].do[0]";
  EXPECT_EQ(loop_steps, 4);
  EXPECT_DOUBLE_EQ(json::parse(e.values_json)["result"].get<double>(), -1.0);  // else-branch
}

TEST(Scheduler, ThrowingStageEndsOnlyItsEpisodeWithTheCause) {
  Pipeline p = load_pipeline(write_temp("judged.yaml", kDriverPipeline), registry());
  RunSummary s = run_pipeline(p, registry(), {});
  ASSERT_EQ(s.episodes.size(), 3u);
  EXPECT_EQ(s.episodes[0].status, EpisodeResult::Status::Success);
  EXPECT_EQ(s.episodes[1].status, EpisodeResult::Status::Error);
  EXPECT_EQ(s.episodes[1].cause, "program[1] (judge.judge): cannot judge 'second'");
  EXPECT_FALSE(s.episodes[1].steps.back().ok);
  EXPECT_EQ(s.episodes[2].status, EpisodeResult::Status::Success);
  EXPECT_EQ(s.succeeded, 2);
  EXPECT_EQ(s.errors, 1);
}

TEST(Scheduler, GroundTruthReadersAreRecorded) {
  Pipeline p = load_pipeline(write_temp("judged.yaml", kDriverPipeline), registry());
  RunSummary s = run_pipeline(p, registry(), {});
  EXPECT_EQ(s.episodes[0].ground_truth_readers, std::vector<std::string>{"judge"});
  json r = json::parse(s.results_json);
  EXPECT_TRUE(r["episodes"][0]["used_ground_truth"].get<bool>());
  EXPECT_EQ(r["episodes"][0]["method_ground_truth"], json::array({"judge"}));
  EXPECT_EQ(r["episodes"][0]["evaluation_ground_truth"], json::array());
}

const char* kMetricPipeline = R"(bcse: 1
name: scored
stages:
  robot: {plugin: test.driver}
  method: {plugin: test.judge, params: {peek: PEEK}}
  score: {plugin: metric.judge, params: {peek: true}}
program:
  - call: method.judge
  - call: score.judge
    out: {ok: ok2, seed: seed2}
result:
  success: ok
)";

TEST(Scheduler, MetricReadsOfGroundTruthAreEvaluationNotTheMethods) {
  auto pipeline = [](const char* peek) {
    std::string text = kMetricPipeline;
    text.replace(text.find("PEEK"), 4, peek);
    return text;
  };
  // Only the metric reads truth: the episode did not use ground truth.
  Pipeline p = load_pipeline(write_temp("scored.yaml", pipeline("false")), registry());
  RunSummary s = run_pipeline(p, registry(), {});
  EXPECT_TRUE(s.episodes[0].ground_truth_readers.empty());
  EXPECT_EQ(s.episodes[0].evaluation_ground_truth_readers, std::vector<std::string>{"score"});
  json r = json::parse(s.results_json);
  EXPECT_FALSE(r["episodes"][0]["used_ground_truth"].get<bool>());
  EXPECT_EQ(r["episodes"][0]["method_ground_truth"], json::array());
  EXPECT_EQ(r["episodes"][0]["evaluation_ground_truth"], json::array({"score"}));

  // A method stage that reads it (an oracle) marks the episode.
  Pipeline q = load_pipeline(write_temp("scored_oracle.yaml", pipeline("true")), registry());
  json o = json::parse(run_pipeline(q, registry(), {}).results_json);
  EXPECT_TRUE(o["episodes"][0]["used_ground_truth"].get<bool>());
  EXPECT_EQ(o["episodes"][0]["method_ground_truth"], json::array({"method"}));
  EXPECT_EQ(o["episodes"][0]["evaluation_ground_truth"], json::array({"score"}));
}

TEST(Scheduler, SameSeedSameBytesOtherSeedOtherDraws) {
  Pipeline p = load_pipeline(write_temp("judged.yaml", kDriverPipeline), registry());
  RunSummary a = run_pipeline(p, registry(), {.seed = 5});
  RunSummary b = run_pipeline(p, registry(), {.seed = 5});
  RunSummary c = run_pipeline(p, registry(), {.seed = 6});
  EXPECT_EQ(a.results_json, b.results_json);
  EXPECT_NE(a.results_json, c.results_json);
  // Stages and episodes get distinct seeds.
  json v = json::parse(a.episodes[0].values_json), w = json::parse(a.episodes[2].values_json);
  EXPECT_NE(v["seed"], v["seed2"]);
  EXPECT_NE(v["seed"], w["seed"]);
}

TEST(Scheduler, ConfigureFailureNamesStagePluginAndLibrary) {
  fs::path f = write_temp("explode.yaml", R"(bcse: 1
stages:
  src: {plugin: fixture.source, params: {mode: explode}}
program:
  - call: src.emit
result: {success: flag}
)");
  Pipeline p = load_pipeline(f, registry());
  try {
    run_pipeline(p, registry(), {});
    FAIL();
  } catch (const SetupError& e) {
    std::string want = "stage 'src' (plugin 'fixture.source' from " +
                       (fs::path(BCSE_FIXTURE_DIR) / "good" / "good.so").string() +
                       "): configure failed: mode 'explode' refuses to configure";
    EXPECT_EQ(e.what(), want);
  }
}

TEST(Scheduler, SceneWithoutDriverIsAnError) {
  Pipeline p = load_pipeline(fs::path(BCSE_TEST_PIPELINES) / "good" / "base.yaml", registry());
  EXPECT_THROW(run_pipeline(p, registry(), {.scene = "x.yaml"}), SetupError);
}

TEST(Scheduler, RunRecordHasPipelinePluginsStepsAndTimings) {
  fs::path out = fs::temp_directory_path() / "bcse-scheduler-test" / "record";
  fs::remove_all(out);
  Pipeline p = load_pipeline(fs::path(BCSE_TEST_PIPELINES) / "good" / "ablation.yaml", registry());
  RunSummary s = run_pipeline(p, registry(), {.seed = 3, .out_dir = out});
  json run = json::parse(std::ifstream(out / "run.json"));
  EXPECT_EQ(run["seed"], 3);
  EXPECT_EQ(run["pipeline"]["name"], "ablation");
  EXPECT_EQ(run["pipeline"]["chain"].size(), 2u);
  EXPECT_EQ(run["pipeline"]["stages"]["double"]["params"]["gain"], -1.5);
  EXPECT_EQ(run["plugins"]["fixture_good"]["version"], "1.2.3");
  EXPECT_EQ(run["plugins"]["fixture_good"]["fingerprint"], BCSE_BUILD_FINGERPRINT);
  ASSERT_FALSE(run["episodes"][0]["steps"].empty());
  EXPECT_TRUE(run["episodes"][0]["steps"][0].contains("ms"));
  std::ifstream res(out / "results.json");
  std::string text((std::istreambuf_iterator<char>(res)), {});
  EXPECT_EQ(text, s.results_json);
  EXPECT_EQ(text.find("\"ms\""), std::string::npos);  // the deterministic file has no timings
}

TEST(Scheduler, OutputOfTheWrongTypeFailsTheStepThatWroteIt) {
  fs::path f = write_temp("liar.yaml", R"(bcse: 1
stages:
  liar: {plugin: test.liar}
program:
  - call: liar.go
result: {success: ok}
)");
  Pipeline p = load_pipeline(f, registry());
  RunSummary s = run_pipeline(p, registry(), {});
  EXPECT_EQ(s.episodes[0].status, EpisodeResult::Status::Error);
  EXPECT_EQ(s.episodes[0].cause, "program[0] (liar.go): stage wrote output 'y' as int, but declares it double");
}

TEST(Scheduler, FailedEpisodeCauseIncludesThePipelinesReason) {
  fs::path f = write_temp("cause.yaml", R"(bcse: 1
stages:
  src: {plugin: fixture.source, params: {value: -2}}
program:
  - call: src.emit
  - call: src.greet
result:
  success: flag
  cause: text
)");
  Pipeline p = load_pipeline(f, registry());
  RunSummary s = run_pipeline(p, registry(), {});
  EXPECT_EQ(s.episodes[0].status, EpisodeResult::Status::Failed);
  EXPECT_EQ(s.episodes[0].cause, "'flag' is false: hello");
}
