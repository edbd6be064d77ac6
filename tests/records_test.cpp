// bcse run's records survive what a stage or the machine does to the process:
// finished episodes stay recorded after a segfault, abort(), exit(0) or SIGTERM,
// run.json says the run was interrupted, the exit code says what happened; a
// full disk is an error; a second writer on the same folder is refused; the
// pipeline's name cannot move the default folder out of runs/.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kDir = BCSE_BENCH_TEST_DIR;  // tests/bench: pipelines and scenes
const std::string kPlugins = std::string("--plugin-path ") + BCSE_FIXTURE_DIR + "/bench_hazards ";

struct Result {
  int code = -1;    ///< exit status, -1 when killed by a signal
  int signal = 0;   ///< the signal that ended it
  std::string err;  ///< stderr
};

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

Result run(const std::string& args, const fs::path& tmp) {
  const fs::path err = tmp / "stderr.txt";
  const std::string cmd = std::string(BCSE_BIN) + " " + kPlugins + args + " >/dev/null 2>" + err.string();
  const int st = std::system(cmd.c_str());
  Result r;
  // system() runs a shell: a signal that ended bcse shows as 128 + signal.
  if (WIFEXITED(st)) {
    r.code = WEXITSTATUS(st);
    if (r.code > 128) r.signal = r.code - 128, r.code = -1;
  } else if (WIFSIGNALED(st)) {
    r.signal = WTERMSIG(st);
  }
  r.err = slurp(err);
  return r;
}

std::vector<json> lines_of(const fs::path& f) {
  std::vector<json> v;
  std::istringstream in(slurp(f));
  for (std::string l; std::getline(in, l);) v.push_back(json::parse(l));
  return v;
}

struct Tmp {
  fs::path dir;
  explicit Tmp(const std::string& name) {
    dir = fs::temp_directory_path() / ("bcse-records-" + name + "-" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Tmp() { fs::remove_all(dir); }
  /// search_a with the hazard's params set.
  fs::path pipeline(const std::string& params, const std::string& name = "search_a") const {
    const fs::path f = dir / "p.yaml";
    std::ofstream(f) << "bcse: 1\nextends: " << kDir << "/search_a.yaml\nname: " << name << "\n"
                     << "stages:\n  hazard:\n    params: {" << params << "}\n";
    return f;
  }
};

const std::string kScenes = " --scene " + kDir + "/scenes ";  // 4 episodes: q1 q2 q3 q4

}  // namespace

TEST(Records, FinishedRunIsCompleteWithEveryEpisode) {
  Tmp t("complete");
  const Result r = run("run " + t.pipeline("").string() + kScenes + "--out " + (t.dir / "out").string(), t.dir);
  EXPECT_TRUE(r.code == 0 || r.code == 1) << r.err;
  const json j = json::parse(slurp(t.dir / "out/run.json"));
  EXPECT_EQ(j["status"], "complete");
  EXPECT_EQ(j["episodes"].size(), 4u);
  EXPECT_EQ(lines_of(t.dir / "out/episodes.jsonl").size(), 4u);
  EXPECT_TRUE(fs::exists(t.dir / "out/results.json"));
  EXPECT_FALSE(fs::exists(t.dir / "out/run.json.interrupted"));
}

TEST(Records, CrashAbortAndExitKeepTheFinishedEpisodes) {
  struct Case {
    std::string params;
    int code, signal;
  };
  for (const Case& c : {Case{"crash_query: q3", -1, SIGSEGV}, Case{"abort_query: q3", -1, SIGABRT},
                        Case{"exit_query: q3", 3, 0}}) {
    Tmp t("crash");
    const fs::path out = t.dir / "out";
    // A previous complete run in the same folder must not look current afterwards.
    ASSERT_LE(run("run " + t.pipeline("").string() + kScenes + "--out " + out.string(), t.dir).code, 1);
    const Result r = run("run " + t.pipeline(c.params).string() + kScenes + "--out " + out.string(), t.dir);
    if (c.signal == SIGSEGV) {  // under AddressSanitizer the segfault is reported and ends as SIGABRT
      EXPECT_TRUE(r.signal == SIGSEGV || r.signal == SIGABRT) << c.params << ": " << r.signal << " " << r.err;
    } else {
      EXPECT_EQ(r.signal, c.signal) << c.params << ": " << r.err;
      EXPECT_EQ(r.code, c.code) << c.params << ": " << r.err;
    }
    // q1 and q2 finished before q3 ended the process: both are recorded.
    const auto lines = lines_of(out / "episodes.jsonl");
    ASSERT_EQ(lines.size(), 2u) << c.params;
    EXPECT_EQ(lines[0]["query"], "q1");
    EXPECT_EQ(lines[1]["query"], "q2");
    const json j = json::parse(slurp(out / "run.json"));
    EXPECT_EQ(j["status"], "interrupted") << c.params;
    EXPECT_EQ(j["episodes"].size(), 2u) << c.params;
    EXPECT_FALSE(fs::exists(out / "results.json")) << c.params << ": the previous run's results must go";
  }
}

TEST(Records, NonStandardExceptionsAreRecordedAsErrors) {
  Tmp t("nonstd");
  const fs::path out = t.dir / "out";
  Result r = run("run " + t.pipeline("throw_query: q1, throw_in_reset: q2").string() + kScenes + "--out " + out.string(),
                 t.dir);
  EXPECT_EQ(r.code, 1) << r.err;
  const auto lines = lines_of(out / "episodes.jsonl");
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0]["status"], "error");
  EXPECT_NE(lines[0]["cause"].get<std::string>().find("non-standard exception"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1]["cause"].get<std::string>().find("reset of stage 'hazard': non-standard exception"),
            std::string::npos)
      << lines[1];
  r = run("run " + t.pipeline("throw_in_configure: true").string() + kScenes + "--out " + out.string(), t.dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("configure failed: non-standard exception"), std::string::npos) << r.err;
}

TEST(Records, SigtermMidRunMarksTheRunInterrupted) {
  Tmp t("sigterm");
  const fs::path out = t.dir / "out";
  const std::string cmd = std::string(BCSE_BIN) + " " + kPlugins + "run " + t.pipeline("sleep_ms: 400").string() +
                          kScenes + "--out " + out.string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait for the first finished episode, then stop the run in the middle of the next.
  for (int i = 0; i < 200 && lines_of(out / "episodes.jsonl").empty(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  kill(pid, SIGTERM);
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFSIGNALED(st));
  EXPECT_EQ(WTERMSIG(st), SIGTERM);
  const auto lines = lines_of(out / "episodes.jsonl");
  ASSERT_GE(lines.size(), 1u);
  EXPECT_LT(lines.size(), 4u);
  const json j = json::parse(slurp(out / "run.json"));
  EXPECT_EQ(j["status"], "interrupted");
  EXPECT_EQ(j["episodes"].size(), lines.size());
}

TEST(Records, FullDiskIsAnError) {
  Tmp t("full");
  const fs::path out = t.dir / "out";
  fs::create_directories(out);
  fs::create_symlink("/dev/full", out / "run.json.tmp");  // every write of run.json fails with ENOSPC
  const Result r = run("run " + t.pipeline("").string() + kScenes + "--out " + out.string(), t.dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("records in"), std::string::npos) << r.err;
}

TEST(Records, RunJsonAsAFolderIsAnError) {
  Tmp t("dir");
  const fs::path out = t.dir / "out";
  fs::create_directories(out / "run.json" / "x");
  const Result r = run("run " + t.pipeline("").string() + kScenes + "--out " + out.string(), t.dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("run.json"), std::string::npos) << r.err;
}

TEST(Records, SecondWriterOnTheSameFolderIsRefused) {
  Tmp t("lock");
  const fs::path out = t.dir / "out";
  const std::string cmd = std::string(BCSE_BIN) + " " + kPlugins + "run " + t.pipeline("sleep_ms: 300").string() +
                          kScenes + "--out " + out.string() + " >/dev/null 2>&1";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 200 && !fs::exists(out / "run.json"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const Result second = run("run " + t.pipeline("").string() + kScenes + "--out " + out.string(), t.dir);
  int st = 0;
  waitpid(pid, &st, 0);
  EXPECT_EQ(second.code, 2) << second.err;
  EXPECT_NE(second.err.find("in use by another run"), std::string::npos) << second.err;
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_LE(WEXITSTATUS(st), 1);
  // The first run's records are whole and its own.
  const json j = json::parse(slurp(out / "run.json"));
  EXPECT_EQ(j["status"], "complete");
  EXPECT_EQ(lines_of(out / "episodes.jsonl").size(), 4u);
}

TEST(Records, PipelineNameCannotLeaveTheRunsFolder) {
  Tmp t("name");
  for (const std::string name : {"../../escaped", "/tmp/abs-escape", ".."}) {
    const fs::path p = t.pipeline("", "\"" + name + "\"");
    const std::string cmd = "cd " + t.dir.string() + " && " + BCSE_BIN + " " + kPlugins + "run " + p.string() +
                            kScenes + "--episodes 1 >/dev/null 2>&1";
    const int st = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) <= 1) << name;
    // Exactly one folder under runs/, and nothing beside it.
    std::vector<fs::path> made;
    for (const auto& e : fs::directory_iterator(t.dir / "runs")) made.push_back(e.path());
    ASSERT_EQ(made.size(), 1u) << name;
    EXPECT_TRUE(fs::exists(made[0] / "run.json")) << name;
    EXPECT_EQ(made[0].parent_path(), t.dir / "runs");
    fs::remove_all(t.dir / "runs");
  }
  EXPECT_FALSE(fs::exists(t.dir.parent_path().parent_path() / "escaped"));
  EXPECT_FALSE(fs::exists("/tmp/abs-escape/run.json"));
}
