// Parsing, extends, overrides and the resolved form of pipelines.
#include "bcse/framework/loader.hpp"
#include "bcse/framework/pipeline.hpp"
#include "temp_files.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

using namespace bcse;
namespace fs = std::filesystem;

namespace {
Registry& registry() {
  static Registry reg = [] {
    Registry r;
    EXPECT_TRUE(load_plugins({fs::path(BCSE_FIXTURE_DIR) / "good"}, r).empty());
    return r;
  }();
  return reg;
}
fs::path good(const std::string& n) { return fs::path(BCSE_TEST_PIPELINES) / "good" / n; }

fs::path write_temp(const std::string& name, const std::string& text) {
  return bcse::test::write_temp("bcse-pipeline-test", name, text);
}
}  // namespace

TEST(Pipeline, BaseResolvesParamsDefaultsAndTypes) {
  Pipeline p = load_pipeline(good("base.yaml"), registry());
  EXPECT_EQ(p.name, "base");
  ASSERT_EQ(p.stages.size(), 2u);
  const StageDecl* d = p.stage("double");
  ASSERT_NE(d, nullptr);
  EXPECT_DOUBLE_EQ(d->resolved.get_double("gain"), 2.0);
  EXPECT_EQ(d->resolved.get_list("weights"), (std::vector<double>{0.5, 1.5}));
  EXPECT_EQ(p.stage("src")->resolved.get_string("mode"), "normal");  // the declared default
  EXPECT_EQ(p.value_types.at("doubled"), "double");
  EXPECT_EQ(p.value_types.at("flag"), "bool");
  ASSERT_EQ(p.program.size(), 3u);
  EXPECT_EQ(p.program[1].kind, Step::Kind::Loop);
  EXPECT_EQ(p.program[1].budget, 3);
  EXPECT_EQ(p.program[2].else_steps[0].path, "program[2].else[0]");
}

TEST(Pipeline, ExtendsOverridesOneParamAndKeepsTheRest) {
  Pipeline p = load_pipeline(good("ablation.yaml"), registry());
  EXPECT_EQ(p.name, "ablation");
  EXPECT_DOUBLE_EQ(p.stage("double")->resolved.get_double("gain"), -1.5);
  EXPECT_EQ(p.stage("double")->resolved.get_list("weights"), (std::vector<double>{0.5, 1.5}));
  EXPECT_DOUBLE_EQ(p.stage("src")->resolved.get_double("value"), 2.0);
  ASSERT_EQ(p.chain.size(), 2u);
  EXPECT_EQ(p.program.size(), 3u);
}

TEST(Pipeline, ExtendsChainOfThree) {
  Pipeline p = load_pipeline(good("swap_plugin.yaml"), registry());
  EXPECT_EQ(p.chain.size(), 3u);
  EXPECT_DOUBLE_EQ(p.stage("src")->resolved.get_double("value"), -1.0);
  EXPECT_DOUBLE_EQ(p.stage("double")->resolved.get_double("gain"), -1.5);
}

TEST(Pipeline, CommandLineOverridesParamAndBudget) {
  Pipeline p = load_pipeline(good("base.yaml"), registry(), {{"double.gain", "3.5"}, {"grow.budget", "7"},
                                                              {"double.weights", "[1, 2, 3]"}});
  EXPECT_DOUBLE_EQ(p.stage("double")->resolved.get_double("gain"), 3.5);
  EXPECT_EQ(p.stage("double")->resolved.get_list("weights"), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(p.program[1].budget, 7);
}

TEST(Pipeline, CommandLineOverrideErrorsNameTheOverride) {
  try {
    load_pipeline(good("base.yaml"), registry(), {{"doubel.gain", "1"}, {"double.gain", "fast"}, {"grow.budget", "0"}});
    FAIL();
  } catch (const LoadError& e) {
    std::string s = e.what();
    EXPECT_NE(s.find("--set doubel.gain=1: error: no stage or loop named 'doubel' (did you mean 'double'?)"), std::string::npos) << s;
    EXPECT_NE(s.find("--set double.gain=fast: error: param 'double.gain' has the wrong type: got 'fast', expected a number"),
              std::string::npos) << s;
    EXPECT_NE(s.find("--set grow.budget=0: error: expected a whole number of at least 1"), std::string::npos) << s;
  }
}

TEST(Pipeline, EveryErrorIsReportedAtOnce) {
  fs::path f = write_temp("many.yaml", R"(bcse: 1
stages:
  src: {plugin: fixture.source, params: {value: x, mode: loud}}
  sc: {plugin: fixture.scael}
program:
  - call: src.emit
  - call: src.nope
result: {success: flag}
)");
  try {
    load_pipeline(f, registry());
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.diagnostics().size(), 4u) << e.what();
  }
}

TEST(Pipeline, ResolvedYamlRoundTrips) {
  Pipeline p = load_pipeline(good("swap_plugin.yaml"), registry());
  const std::string once = to_yaml(p);
  fs::path f = write_temp("resolved.yaml", once);
  Pipeline q = load_pipeline(f, registry());
  EXPECT_EQ(to_yaml(q), once);
  EXPECT_EQ(q.chain.size(), 1u);  // self-contained
}

TEST(Pipeline, RelativePathParamsResolveAgainstTheirFile) {
  fs::path f = write_temp("paths.yaml", R"(bcse: 1
stages:
  src: {plugin: fixture.source}
  sc: {plugin: fixture.scale, params: {file: data/x.bin}}
program:
  - call: src.emit
  - call: sc.apply
    in: {x: value}
result: {success: flag}
)");
  Pipeline p = load_pipeline(f, registry());
  EXPECT_EQ(p.stage("sc")->resolved.get_string("file"), (f.parent_path() / "data/x.bin").string());
}

TEST(Pipeline, LongExtendsChainResolvesInLinearTime) {
  // 3000 files, each extending the next: once quadratic in the cycle check
  // (over a minute); now one canonical path per file. Timed in no assertion.
  const fs::path dir = fs::temp_directory_path() / ("bcse-chain-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const int n = 3000;
  for (int i = 0; i < n; ++i) {
    std::ofstream f(dir / ("p" + std::to_string(i) + ".yaml"));
    f << "bcse: 1\n";
    if (i + 1 < n) f << "extends: p" << i + 1 << ".yaml\n";
    else f << "stages:\n  src: {plugin: fixture.source}\nprogram:\n  - call: src.emit\nresult: {success: flag}\n";
  }
  const Pipeline p = parse_pipeline(dir / "p0.yaml");
  EXPECT_EQ(p.chain.size(), static_cast<size_t>(n));
  EXPECT_EQ(p.stages.size(), 1u);
  fs::remove_all(dir);
}

TEST(Pipeline, FolderAsThePipelineIsALocatedError) {
  try {
    parse_pipeline(fs::temp_directory_path());
    ADD_FAILURE() << "a folder was accepted";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find(":1:1: error: pipeline file is a folder"), std::string::npos) << e.what();
  }
}
