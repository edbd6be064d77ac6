// The bcse command as a user runs it: exit codes, stdout/stderr split, --json.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {
struct Result {
  int code;
  std::string out;
};
// Runs bcse with stdout captured; stderr goes to the given file.
Result bcse(const std::string& args, const std::string& err_file = "/dev/null") {
  std::string cmd = std::string(BCSE_BIN) + " " + args + " 2>" + err_file;
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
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
  // The main job on the built-in scene (two episodes: a sanitizer build runs it too), twice.
  fs::path a = fs::temp_directory_path() / "bcse-cli-seed-a", b = fs::temp_directory_path() / "bcse-cli-seed-b";
  fs::remove_all(a);
  fs::remove_all(b);
  EXPECT_NE(bcse("run --seed 11 --episodes 2 --out " + a.string()).code, 2);
  EXPECT_NE(bcse("run --seed 11 --episodes 2 --out " + b.string()).code, 2);
  EXPECT_FALSE(slurp(a / "results.json").empty());
  EXPECT_EQ(slurp(a / "results.json"), slurp(b / "results.json"));
}
