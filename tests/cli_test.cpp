// The bcse command as a user runs it: exit codes, stdout/stderr split, --json.
#include "bcse_command.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {
using Result = bcse_test::CommandResult;
Result bcse(const std::string& args, const std::string& err_file = "/dev/null", std::size_t memory_limit = 0) {
  return bcse_test::run_bcse(args, err_file, memory_limit);
}
std::string slurp(const fs::path& f) {
  std::FILE* in = std::fopen(f.c_str(), "r");
  std::string s;
  if (!in) return s;
  for (int c; (c = std::fgetc(in)) != EOF;) s.push_back(static_cast<char>(c));
  std::fclose(in);
  return s;
}
const std::string kFixtures = std::string("--plugin-path ") + BCSE_FIXTURE_DIR + "/good ";
// ctest runs tests in parallel processes: each gets its own stderr file.
fs::path err_file() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return fs::temp_directory_path() / ("bcse-cli-" + std::string(info->name()) + "-" + std::to_string(getpid()) + ".err");
}
}  // namespace

TEST(Cli, VersionAndHelp) {
  EXPECT_EQ(bcse("--version").out, "bcse 0.1.0\n");
  Result h = bcse("run --help");
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.out.find("--seed"), std::string::npos);
}

TEST(Cli, UsageErrorExitsTwo) { EXPECT_EQ(bcse("run --seed notanumber").code, 2); }

TEST(Cli, PluginsJsonListsPortsAndParams) {
  Result r = bcse(kFixtures + "plugins --json");
  ASSERT_EQ(r.code, 0);
  auto j = nlohmann::json::parse(r.out);
  bool found = false;
  for (const auto& t : j)
    if (t["type"] == "fixture.scale") {
      found = true;
      EXPECT_EQ(t["params"][0]["name"], "gain");
      EXPECT_EQ(t["params"][0]["max"], 10.0);
      EXPECT_EQ(t["ops"][0]["ports"][0]["direction"], "in");
    }
  EXPECT_TRUE(found);
}

TEST(Cli, BrokenPluginOnThePathIsNamedAndFails) {
  const fs::path kErr = err_file();
  Result r = bcse(std::string("--plugin-path ") + BCSE_FIXTURE_DIR + "/wrong_abi plugins", kErr.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(slurp(kErr).find("error: broken plugin " + std::string(BCSE_FIXTURE_DIR) + "/wrong_abi/wrong_abi.so"),
            std::string::npos);
}

TEST(Cli, ValidateExitCodesAndLocatedErrorsOnStderr) {
  const std::string good = std::string(BCSE_TEST_PIPELINES) + "/good/base.yaml";
  const std::string bad = std::string(BCSE_TEST_PIPELINES) + "/bad/unknown_param.yaml";
  const fs::path kErr = err_file();
  EXPECT_EQ(bcse(kFixtures + "validate " + good).code, 0);
  Result r = bcse(kFixtures + "validate " + good + " " + bad, kErr.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(slurp(kErr).find(bad + ":7:7: error: unknown param 'gian'"), std::string::npos) << slurp(kErr);
}

TEST(Cli, RunWritesRecordsAndExitsOneWhenAnEpisodeFails) {
  fs::path out = fs::temp_directory_path() / "bcse-cli-run";
  fs::remove_all(out);
  const std::string base = std::string(BCSE_TEST_PIPELINES) + "/good/base.yaml";
  Result ok = bcse(kFixtures + "run " + base + " --json --out " + out.string());
  EXPECT_EQ(ok.code, 0);
  EXPECT_EQ(nlohmann::json::parse(ok.out)["summary"]["succeeded"], 1);
  EXPECT_TRUE(fs::exists(out / "run.json"));
  Result failed = bcse(kFixtures + "run " + base + " --set src.value=-1 --out " + out.string());
  EXPECT_EQ(failed.code, 1);
  EXPECT_NE(failed.out.find("0 of 1 episodes succeeded"), std::string::npos);
}

TEST(Cli, SameSeedSameResultsBytes) {
  // The main job on the built-in scene (two episodes), twice: label slow (tests/CMakeLists.txt).
  fs::path a = fs::temp_directory_path() / "bcse-cli-seed-a", b = fs::temp_directory_path() / "bcse-cli-seed-b";
  fs::remove_all(a);
  fs::remove_all(b);
  EXPECT_NE(bcse("run --seed 11 --episodes 2 --out " + a.string()).code, 2);
  EXPECT_NE(bcse("run --seed 11 --episodes 2 --out " + b.string()).code, 2);
  EXPECT_FALSE(slurp(a / "results.json").empty());
  EXPECT_EQ(slurp(a / "results.json"), slurp(b / "results.json"));
}

// The README's `scene generate --kind occluded --seed 7 --count 5`: seed 7's draws fit
// in none of their 40 attempts (measured), and the command used to stop there with an
// error. It reports the seed, skips it and writes the next: label slow (the arm's
// solvability check of each written scene takes seconds).
TEST(Cli, SceneGenerateSkipsASeedWithNoValidSceneAndWritesTheNext) {
  const fs::path out = fs::temp_directory_path() / ("bcse-cli-generate-" + std::to_string(getpid()));
  fs::remove_all(out);
  const fs::path err = err_file();
  const Result r = bcse("scene generate --kind occluded --seed 7 --count 1 --out " + out.string(), err.string());
  EXPECT_EQ(r.code, 0) << slurp(err);
  EXPECT_EQ(r.out, (out / "occluded_8.yaml").string() + "\n");
  EXPECT_NE(slurp(err).find("seed 7 skipped: generate_scene(7, occluded): no valid scene in 40 attempts"), std::string::npos)
      << slurp(err);
  EXPECT_FALSE(fs::exists(out / "occluded_7.yaml"));
  EXPECT_EQ(bcse("scene check " + (out / "occluded_8.yaml").string()).code, 0);
  fs::remove_all(out);
}

TEST(Cli, NegativeSeedIsAUsageError) {
  const fs::path kErr = err_file();
  EXPECT_EQ(bcse("run --seed -1", kErr.string()).code, 2);
  EXPECT_NE(slurp(kErr).find("--seed"), std::string::npos) << slurp(kErr);
  EXPECT_EQ(bcse("run --seed 18446744073709551616", kErr.string()).code, 2);  // 2^64: CLI11's own parse wraps it
  EXPECT_NE(slurp(kErr).find("a seed is a whole number"), std::string::npos) << slurp(kErr);
  EXPECT_EQ(bcse("bench --seed 18446744073709551616", kErr.string()).code, 2);
  EXPECT_NE(slurp(kErr).find("a seed is a whole number"), std::string::npos) << slurp(kErr);
}

TEST(Cli, FifoAsAPipelineOrItsBaseIsRefusedNotWaitedOn) {
  const fs::path dir = fs::temp_directory_path() / ("bcse-cli-fifo-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  ASSERT_EQ(mkfifo((dir / "base.yaml").c_str(), 0644), 0);
  std::FILE* f = std::fopen((dir / "child.yaml").c_str(), "w");
  std::fputs("bcse: 1\nextends: base.yaml\n", f);
  std::fclose(f);
  const fs::path kErr = err_file();
  // Nobody writes to the FIFO: opening it would block for ever.
  EXPECT_EQ(bcse("validate " + (dir / "child.yaml").string(), kErr.string()).code, 2);
  EXPECT_NE(slurp(kErr).find((dir / "child.yaml").string() + ":2:10: error: extended file is not a regular file"),
            std::string::npos)
      << slurp(kErr);
  EXPECT_EQ(bcse("validate " + (dir / "base.yaml").string(), kErr.string()).code, 2);
  fs::remove_all(dir);
}

// Under a memory limit of 512 MB, the alias bomb and the huge loop budget are
// refused (exit 2, located) instead of growing until killed.
TEST(Cli, AliasBombAndHugeBudgetAreRefusedUnderAMemoryLimit) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: RLIMIT_AS cannot apply";
#else
  const fs::path kErr = err_file();
  for (const std::string name : {"alias_bomb", "loop_budget_huge"}) {
    const std::string file = std::string(BCSE_TEST_PIPELINES) + "/bad/" + name + ".yaml";
    const Result r = bcse(kFixtures + "validate " + file, kErr.string(), 512u << 20);
    EXPECT_EQ(r.code, 2) << name << ": " << slurp(kErr);
    EXPECT_NE(slurp(kErr).find(file + ":"), std::string::npos) << slurp(kErr);
  }
#endif
}

// validate and plugins open each library in a child first: one whose static
// constructor crashes or calls exit(0) is named, and the command says it failed.
TEST(Cli, CrashingOrExitingLibraryIsNamedByValidateAndPlugins) {
  const fs::path kErr = err_file();
  for (const std::string lib : {"crashing_ctor", "exiting_ctor"}) {
    const std::string dir = std::string(BCSE_FIXTURE_DIR) + "/" + lib;
    const std::string so = dir + "/" + lib + ".so";
    Result r = bcse("--plugin-path " + dir + " plugins", kErr.string());
    EXPECT_EQ(r.code, 2) << lib;
    const std::string err = slurp(kErr);
    EXPECT_NE(err.find("error: broken plugin " + so + ": " +
                       (lib == "crashing_ctor" ? "crashed while loading" : "called exit(0) while loading")),
              std::string::npos)
        << err;
    // A pipeline naming the folder in plugin_path: validate fails, naming it, even though the file is fine.
    const fs::path pipe = fs::temp_directory_path() / ("bcse-cli-" + lib + "-" + std::to_string(getpid()) + ".yaml");
    std::FILE* f = std::fopen(pipe.c_str(), "w");
    std::fprintf(f, "bcse: 1\nplugin_path: [%s]\nstages:\n  src: {plugin: fixture.source}\nprogram:\n  - call: src.emit\n"
                    "result: {success: flag}\n", dir.c_str());
    std::fclose(f);
    r = bcse(kFixtures + "validate " + pipe.string(), kErr.string());
    EXPECT_EQ(r.code, 2) << lib << ": " << slurp(kErr);
    EXPECT_NE(slurp(kErr).find(so), std::string::npos) << slurp(kErr);
    fs::remove(pipe);
  }
}

// robot_driver.sim declares `home` as 6 values (its arm's joints): a shorter list is
// refused by validate with its place, in a file or on the command line, not at configure.
TEST(Cli, ArmHomeOfTheWrongLengthIsRefusedAtValidateWithItsPlace) {
  const fs::path pipe = fs::temp_directory_path() / ("bcse-cli-home-" + std::to_string(getpid()) + ".yaml");
  auto write = [&](const std::string& home) {
    std::FILE* f = std::fopen(pipe.c_str(), "w");
    std::fprintf(f, "bcse: 1\nstages:\n  robot:\n    plugin: robot_driver.sim\n    params: {home: %s}\n"
                    "  src: {plugin: fixture.source}\nprogram:\n  - call: robot.observe\n    out: {frame: frame}\n"
                    "  - call: src.emit\nresult: {success: flag}\n", home.c_str());
    std::fclose(f);
  };
  const fs::path kErr = err_file();
  write("[0.0, -0.6, 1.6, -1.0, 1.5708, 0.0]");
  EXPECT_EQ(bcse(kFixtures + "validate " + pipe.string(), kErr.string()).code, 0) << slurp(kErr);
  EXPECT_EQ(bcse(kFixtures + "validate " + pipe.string() + " --set robot.home=[1,2]", kErr.string()).code, 2);
  EXPECT_NE(slurp(kErr).find("--set robot.home=[1,2]: error: param 'robot.home' has 2 values, expected exactly 6"),
            std::string::npos)
      << slurp(kErr);
  write("[1, 2]");
  EXPECT_EQ(bcse(kFixtures + "validate " + pipe.string(), kErr.string()).code, 2);
  EXPECT_NE(slurp(kErr).find(pipe.string() + ":5:20: error: param 'robot.home' has 2 values, expected exactly 6"),
            std::string::npos)
      << slurp(kErr);
  fs::remove(pipe);
}
