// The program language at run time: expressions, counters, for, break,
// sub-programs, their records, and the resolved YAML of each.
#include "bcse/framework/loader.hpp"
#include "bcse/framework/scheduler.hpp"
#include "temp_files.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

using namespace bcse;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Emits `n` views whose scores are 1..n.
class Views : public Stage {
 public:
  void configure(const Params& p, Context&) override { n_ = p.get_int("n"); }
  void run(std::string_view, Io& io, Context&) override {
    ViewList v(static_cast<size_t>(n_));
    for (std::int64_t i = 0; i < n_; ++i) v[static_cast<size_t>(i)].score = static_cast<double>(i + 1);
    io.out("views", v);
  }

 private:
  std::int64_t n_ = 0;
};

// The score of one view.
class Score : public Stage {
 public:
  void run(std::string_view, Io& io, Context&) override { io.out("score", io.in<ViewCandidate>("view").score); }
};

Registry& registry() {
  static Registry reg = [] {
    Registry r;
    EXPECT_TRUE(load_plugins({fs::path(BCSE_FIXTURE_DIR) / "good", fs::path(BCSE_PLUGIN_DIR)}, r).empty());
    r.add<Views>({.type = "test.views", .description = "n views scored 1..n",
                  .params = {param_int("n", 3, 0, 100, "how many")},
                  .ops = {{"make", "", {out_port("views", "ViewList", "")}}}});
    r.add<Score>({.type = "test.score", .description = "a view's score", .params = {},
                  .ops = {{"of", "", {in_port("view", "ViewCandidate", ""), out_port("score", "double", "")}}}});
    return r;
  }();
  return reg;
}

fs::path write_temp(const std::string& name, const std::string& text) {
  return bcse::test::write_temp("bcse-program-test", name, text);
}

EpisodeResult run_text(const std::string& name, const std::string& text, std::uint64_t seed = 0) {
  Pipeline p = load_pipeline(write_temp(name, text), registry());
  RunSummary s = run_pipeline(p, registry(), {.seed = seed});
  EXPECT_EQ(s.episodes.size(), 1u);
  return s.episodes.at(0);
}

}  // namespace

TEST(Program, CounterLoopStopsOnAnExpression) {
  EpisodeResult e = run_text("counter.yaml", R"(bcse: 1
stages:
  flag: {plugin: std.flag, params: {value: true}}
program:
  - set: {n: 0, half: 0.0}
  - loop: count
    budget: 10
    until: n >= 4 and not (half < 1.5)
    do:
      - set: {n: n + 1, half: half + 0.5}
  - call: flag.get
result:
  success: value and n == 4
  record: [n, half]
)");
  EXPECT_EQ(e.status, EpisodeResult::Status::Success) << e.cause;
  json v = json::parse(e.values_json);
  EXPECT_EQ(v["n"], 4);  // n >= 4 first holds after 4 iterations; half = 2.0 >= 1.5 by then
  EXPECT_DOUBLE_EQ(v["half"].get<double>(), 2.0);
  ASSERT_EQ(e.loops.size(), 1u);
  EXPECT_EQ(e.loops[0].name, "count");
  EXPECT_EQ(e.loops[0].iterations, 4);
  EXPECT_EQ(e.loops[0].stopped, "until");
}

TEST(Program, LoopStopsAtItsBudgetWhenUntilNeverHolds) {
  EpisodeResult e = run_text("budget.yaml", R"(bcse: 1
stages: {}
program:
  - set: {n: 0}
  - loop: spin
    budget: 3
    until: n < 0
    do:
      - set: {n: n + 2}
result:
  success: n == 6
  record: [n]
)");
  EXPECT_EQ(e.status, EpisodeResult::Status::Success) << e.cause;
  ASSERT_EQ(e.loops.size(), 1u);
  EXPECT_EQ(e.loops[0].stopped, "budget");
  EXPECT_EQ(e.loops[0].iterations, 3);
}

TEST(Program, ForOverRangesCountsDownAndUp) {
  EpisodeResult e = run_text("range.yaml", R"(bcse: 1
stages: {}
program:
  - set: {down: 0, up: 0, steps: 0}
  - for: k
    in: range(10, 0, -3)
    budget: 10
    do:
      - set: {down: down + k}
  - for: k
    in: range(2, 5)
    budget: 10
    do:
      - set: {up: up + k}
  - for: k
    in: range(5, 5)
    budget: 10
    do:
      - set: {steps: steps + 1}
result:
  success: down == 22 and up == 9 and steps == 0
  record: [down, up, steps]
)");
  EXPECT_EQ(e.status, EpisodeResult::Status::Success) << e.values_json;  // 10+7+4+1, 2+3+4, none
  ASSERT_EQ(e.loops.size(), 3u);
  EXPECT_EQ(e.loops[0].iterations, 4);
  EXPECT_EQ(e.loops[0].stopped, "end");
  EXPECT_EQ(e.loops[2].iterations, 0);
}

TEST(Program, ForOverAListBindsElementsAndIndexInReverse) {
  EpisodeResult e = run_text("list.yaml", R"(bcse: 1
stages:
  gen: {plugin: test.views, params: {n: 4}}
  sc: {plugin: test.score}
program:
  - call: gen.make
  - set: {total: 0.0, last_index: -1, first_score: 0.0}
  - for: view
    in: views
    index: i
    reverse: true
    do:
      - call: sc.of
      - set: {total: total + score, last_index: i}
      - if: i == 3
        then:
          - set: {first_score: score}
result:
  success: total == 10.0 and last_index == 0 and first_score == 4.0 and len(views) == 4
  record: [total, last_index, first_score]
)");
  EXPECT_EQ(e.status, EpisodeResult::Status::Success) << e.values_json;
  int calls = 0;
  for (const auto& s : e.steps)
    if (s.op == "of") {
      ++calls;
      EXPECT_EQ(s.iteration, calls);
    }
  EXPECT_EQ(calls, 4);
}

TEST(Program, ForBudgetCapsAListAndUntilStopsEarly) {
  EpisodeResult e = run_text("cap.yaml", R"(bcse: 1
stages:
  gen: {plugin: test.views, params: {n: 9}}
  sc: {plugin: test.score}
program:
  - call: gen.make
  - set: {seen: 0, best: 0.0}
  - for: view
    in: views
    budget: 5
    do:
      - set: {seen: seen + 1}
  - for: view
    in: views
    until: best > 2.5
    do:
      - call: sc.of
      - set: {best: score}
result:
  success: seen == 5 and best == 3.0
  record: [seen, best]
)");
  EXPECT_EQ(e.status, EpisodeResult::Status::Success) << e.values_json;
  ASSERT_EQ(e.loops.size(), 2u);
  EXPECT_EQ(e.loops[0].stopped, "budget");
  EXPECT_EQ(e.loops[0].iterations, 5);
  EXPECT_EQ(e.loops[1].stopped, "until");
  EXPECT_EQ(e.loops[1].iterations, 3);
}

TEST(Program, BreakLeavesOnlyTheInnermostLoop) {
  EpisodeResult e = run_text("break.yaml", R"(bcse: 1
stages: {}
program:
  - set: {outer: 0, inner: 0}
  - loop: rows
    budget: 3
    until: false
    do:
      - set: {outer: outer + 1}
      - for: k
        in: range(100)
        budget: 100
        do:
          - if: k == 2
            then: [break]
          - set: {inner: inner + 1}
result:
  success: outer == 3 and inner == 6
  record: [outer, inner]
)");
  EXPECT_EQ(e.status, EpisodeResult::Status::Success) << e.values_json;
  ASSERT_EQ(e.loops.size(), 4u);  // three inner loops, then the outer one
  EXPECT_EQ(e.loops[0].stopped, "break");
  EXPECT_EQ(e.loops[0].iterations, 3);
  EXPECT_EQ(e.loops[3].name, "rows");
  EXPECT_EQ(e.loops[3].stopped, "budget");
}

TEST(Program, SubProgramsHaveTheirOwnScopeAndBoundOutputs) {
  EpisodeResult e = run_text("sub.yaml", R"(bcse: 1
stages:
  sc: {plugin: fixture.scale, params: {gain: 3.0}}
subprograms:
  triple_and_count:
    in: {x: double, n: int}
    out: {y: double, n: int}
    do:
      - call: sc.apply
      - set: {n: n + 1}
  twice:
    in: {x: double, n: int}
    out: {y: double, n: int}
    do:
      - run: triple_and_count
        out: {y: once}
      - run: triple_and_count
        in: {x: once}
program:
  - set: {x: 1.0, calls: 0, y: -1.0}
  - run: twice
    in: {n: calls}
    out: {y: result, n: calls}
result:
  success: result == 9.0 and calls == 2 and y == -1.0 and x == 1.0
  record: [result, calls, y]
)");
  EXPECT_EQ(e.status, EpisodeResult::Status::Success) << e.values_json;  // the caller's y is untouched
  ASSERT_EQ(e.steps.size(), 2u);
  EXPECT_EQ(e.steps[0].path, "program[1]/twice[0]/triple_and_count[0]");
  EXPECT_EQ(e.steps[1].path, "program[1]/twice[1]/triple_and_count[0]");
}

TEST(Program, StepsInNestedLoopsRecordEveryIteration) {
  Pipeline p = load_pipeline(write_temp("nested.yaml", R"(bcse: 1
stages:
  coin: {plugin: std.chance, params: {p: 0.5}}
subprograms:
  flip:
    out: {hit: bool}
    do:
      - call: coin.draw
program:
  - set: {hit: false}                 # a for may run zero times
  - loop: outer
    budget: 2
    until: false
    do:
      - for: k
        in: range(2)
        budget: 2
        do:
          - run: flip
result:
  success: hit
)"), registry());
  RunSummary s = run_pipeline(p, registry(), {.seed = 1});
  const auto& e = s.episodes.at(0);
  ASSERT_EQ(e.steps.size(), 4u);
  EXPECT_EQ(e.steps[3].path, "program[1].do[0].do[0]/flip[0]");
  EXPECT_EQ(e.steps[3].iterations, (std::vector<int>{2, 2}));
  EXPECT_EQ(e.steps[2].iterations, (std::vector<int>{2, 1}));
  json r = json::parse(s.results_json);
  EXPECT_EQ(r["episodes"][0]["steps"][1]["iterations"], json::parse("[1, 2]"));
  EXPECT_EQ(r["episodes"][0]["loops"].size(), 3u);
  EXPECT_EQ(r["episodes"][0]["loops"][2]["stopped"], "budget");
}

TEST(Program, IntegerOverflowFailsTheEpisodeWithItsCause) {
  EpisodeResult e = run_text("overflow.yaml", R"(bcse: 1
stages: {}
program:
  - set: {n: 9223372036854775807}
  - set: {n: n + 1}
result:
  success: n > 0
)");
  EXPECT_EQ(e.status, EpisodeResult::Status::Error);
  EXPECT_EQ(e.cause, "'program[1] set n': integer overflow in 'n + 1'");
}

TEST(Program, FailedSuccessExpressionIsTheCause) {
  EpisodeResult e = run_text("cause.yaml", R"(bcse: 1
stages: {}
program:
  - set: {n: 2}
result:
  success: (n > 3 or n < 0) and true
)");
  EXPECT_EQ(e.status, EpisodeResult::Status::Failed);
  EXPECT_EQ(e.cause, "'(n > 3 or n < 0) and true' is false");
}

TEST(Program, ResolvedYamlRoundTripsEveryStepKind) {
  for (const fs::path& f : {fs::path(BCSE_PROJECT_PIPELINES) / "examples" / "track_recovery.yaml",
                            fs::path(BCSE_TEST_PIPELINES) / "good" / "program_language.yaml"}) {
    SCOPED_TRACE(f.string());
    Pipeline p = load_pipeline(f, registry());
    Pipeline q = parse_pipeline_text(to_yaml(p), f);
    validate_pipeline(q, registry());
    EXPECT_EQ(to_yaml(q), to_yaml(p));
  }
  const fs::path f = fs::path(BCSE_PROJECT_PIPELINES) / "examples" / "view_search.yaml";
  Pipeline p = load_pipeline(f, registry());
  const std::string once = to_yaml(p);
  Pipeline q = parse_pipeline_text(once, f);
  validate_pipeline(q, registry());
  EXPECT_EQ(to_yaml(q), once);
  EXPECT_NE(once.find("subprograms:"), std::string::npos);
  EXPECT_NE(once.find("run: take_view"), std::string::npos);
  EXPECT_NE(once.find("until: found or not feasible or views >= view_budget"), std::string::npos);
}

TEST(Program, ExamplesRunDeterministically) {
  for (const char* name : {"view_search.yaml", "track_recovery.yaml", "toy_search.yaml"}) {
    SCOPED_TRACE(name);
    Pipeline p = load_pipeline(fs::path(BCSE_PROJECT_PIPELINES) / "examples" / name, registry());
    RunSummary a = run_pipeline(p, registry(), {.seed = 11});
    RunSummary b = run_pipeline(p, registry(), {.seed = 11});
    ASSERT_EQ(a.episodes.size(), 1u);
    EXPECT_NE(a.episodes[0].status, EpisodeResult::Status::Error) << a.episodes[0].cause;
    EXPECT_EQ(a.results_json, b.results_json);
  }
}

TEST(Program, ViewSearchSharesOneBudgetBetweenSearchAndRefinement) {
  Pipeline p = load_pipeline(fs::path(BCSE_PROJECT_PIPELINES) / "examples" / "view_search.yaml", registry());
  int spent_by_refinement = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    RunSummary s = run_pipeline(p, registry(), {.seed = seed});
    const auto& e = s.episodes.at(0);
    ASSERT_NE(e.status, EpisodeResult::Status::Error) << e.cause;
    json v = json::parse(e.values_json);
    const int views = v["views"].get<int>();
    EXPECT_LE(views, 4);  // the budget, whoever spends it
    int taken = 0;
    for (const auto& st : e.steps) taken += st.stage == "sensor" && st.path != "program[1]";
    EXPECT_EQ(taken, views);  // every view taken is counted, the initial observation is not
    if (v["refined"].get<bool>()) ++spent_by_refinement;
    // The search stops for one of its three reasons, never by the loop's own bound alone.
    for (const auto& l : e.loops) EXPECT_EQ(l.stopped, "until");
  }
  EXPECT_GT(spent_by_refinement, 0);
}

TEST(Program, TrackRecoveryFindsTheNewestFrameWhereTheTargetWasSeen) {
  Pipeline p = load_pipeline(fs::path(BCSE_PROJECT_PIPELINES) / "examples" / "track_recovery.yaml", registry());
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    RunSummary s = run_pipeline(p, registry(), {.seed = seed});
    const auto& e = s.episodes.at(0);
    ASSERT_NE(e.status, EpisodeResult::Status::Error) << e.cause;
    json v = json::parse(e.values_json);
    // Frames are walked newest first; the first sighting ends the walk.
    int looked = 0;
    for (const auto& st : e.steps) looked += st.stage == "seen";
    if (v["recovered"].get<bool>()) {
      EXPECT_EQ(v["frame"].get<int>(), 12 - looked);
    } else {
      EXPECT_EQ(looked, 12);
      EXPECT_EQ(v["frame"].get<int>(), -1);
    }
  }
}

TEST(Program, PipelineParamIsSetFromTheCommandLine) {
  const fs::path f = fs::path(BCSE_PROJECT_PIPELINES) / "examples" / "view_search.yaml";
  Pipeline p = load_pipeline(f, registry(), {{"view_budget", "1"}});
  int max_views = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    RunSummary s = run_pipeline(p, registry(), {.seed = seed});
    max_views = std::max(max_views, json::parse(s.episodes.at(0).values_json)["views"].get<int>());
  }
  EXPECT_EQ(max_views, 1);
  EXPECT_NE(to_yaml(p).find("view_budget: 1"), std::string::npos);
  try {
    load_pipeline(f, registry(), {{"view_budgt", "2"}, {"view_budget", "two"}});
    FAIL();
  } catch (const LoadError& e) {
    const std::string s = e.what();
    EXPECT_NE(s.find("--set view_budgt=2: error: no pipeline param named 'view_budgt' (did you mean 'view_budget'?)"), std::string::npos) << s;
    EXPECT_NE(s.find("--set view_budget=two: error: pipeline param 'view_budget' takes a literal bool, int or double, got 'two'"),
              std::string::npos) << s;
  }
}

TEST(Program, TheLanguageCorpusPipelineRuns) {
  Pipeline p = load_pipeline(fs::path(BCSE_TEST_PIPELINES) / "good" / "program_language.yaml", registry());
  RunSummary s = run_pipeline(p, registry(), {});
  const auto& e = s.episodes.at(0);
  EXPECT_EQ(e.status, EpisodeResult::Status::Success) << e.cause << " " << e.values_json;
}

namespace {
std::string reprint(const std::string& text) {
  Diagnostics d;
  ExprPtr e = parse_expr(text, {"f.yaml", 3, 10}, d);
  return e ? to_string(*e) : "error: " + d.items().at(0).str();
}
Scalar value_of(const std::string& text) {
  Diagnostics d;
  ExprPtr e = parse_expr(text, {"f.yaml", 1, 1}, d);
  EXPECT_TRUE(e) << d.str();
  return eval(*e, [](const std::string&) { return nullptr; });
}
}  // namespace

TEST(Expr, PrecedenceAndCanonicalText) {
  EXPECT_EQ(reprint("a or b and not c"), "a or b and not c");
  EXPECT_EQ(reprint("(a or b) and c"), "(a or b) and c");
  EXPECT_EQ(reprint("((x))  >=  1"), "x >= 1");
  EXPECT_EQ(reprint("1 - (2 - 3)"), "1 - (2 - 3)");
  EXPECT_EQ(reprint("1 - 2 - 3"), "1 - 2 - 3");
  EXPECT_EQ(reprint("(a == b) == c"), "(a == b) == c");
  EXPECT_EQ(reprint("len(views) == 0 or 2.0 > 1e-3"), "len(views) == 0 or 2.0 > 0.001");
}

TEST(Expr, EvaluatesIntsExactlyAndMixesToDouble) {
  EXPECT_EQ(value_of("7 - 10").i, -3);
  EXPECT_EQ(value_of("7 - 10").type, Scalar::Type::Int);
  EXPECT_EQ(value_of("1 + 0.5").type, Scalar::Type::Double);
  EXPECT_DOUBLE_EQ(value_of("1 + 0.5").d, 1.5);
  EXPECT_TRUE(value_of("3 == 3.0 and 2 < 2.5 and not (1 > 2) and true != false").b);
  EXPECT_FALSE(value_of("9007199254740993 == 9007199254740992").b);  // ints compare exactly, not as doubles
  EXPECT_TRUE(value_of("false or -(-3) >= 3").b);
}

TEST(Expr, ErrorsPointAtTheirToken) {
  EXPECT_EQ(reprint("a <"), "error: f.yaml:3:13: error: expression 'a <' ends early, expected a value");
  EXPECT_EQ(reprint("a and"), "error: f.yaml:3:15: error: expression 'a and' ends early, expected a value");
  EXPECT_EQ(reprint("a # b"), "error: f.yaml:3:12: error: unexpected '#' in expression 'a # b'");
  EXPECT_EQ(reprint("len(3)"), "error: f.yaml:3:14: error: len() takes the name of a list value");
  EXPECT_EQ(reprint("3x > 1"), "error: f.yaml:3:10: error: unexpected '3x' in expression '3x > 1'");
  std::string long_sum = "a";
  for (int i = 0; i < 300; ++i) long_sum += " + a";
  EXPECT_NE(reprint(long_sum).find("expression is too long"), std::string::npos);
}
