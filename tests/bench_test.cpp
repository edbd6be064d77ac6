// bcse bench as a user runs it: every output, same bytes for the same seed at any
// --jobs, shards that merge to the unsharded run, a crashing and a hanging
// episode recorded with their causes, --resume after a kill.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kDir = BCSE_BENCH_TEST_DIR;  // tests/bench: pipelines, scenes, small.yaml
const std::string kPlugins = std::string("--plugin-path ") + BCSE_FIXTURE_DIR + "/bench_hazards ";

struct Result {
  int code;
  std::string out;
};
Result bcse(const std::string& args) {
  std::string cmd = std::string(BCSE_BIN) + " " + kPlugins + args + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}
std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
std::vector<json> lines_of(const fs::path& f) {
  std::vector<json> v;
  std::istringstream in(slurp(f));
  for (std::string l; std::getline(in, l);) v.push_back(json::parse(l));
  return v;
}
fs::path fresh(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("bcse-bench-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(d);
  return d;
}
std::string key(const json& l) {
  return l["pipeline"].get<std::string>() + "/" + l["scene"].get<std::string>() + "/" + l["query"].get<std::string>() +
         "/" + std::to_string(l["trial"].get<int>());
}

}  // namespace

TEST(Bench, SmallBenchWritesEveryOutputAndSameBytesAtAnyJobs) {
  const fs::path a = fresh("jobs1"), b = fresh("jobs2");
  Result ra = bcse("bench " + kDir + "/small.yaml --jobs 1 --out " + a.string());
  ASSERT_EQ(ra.code, 0) << ra.out;
  Result rb = bcse("bench " + kDir + "/small.yaml --jobs 2 --out " + b.string());
  ASSERT_EQ(rb.code, 0) << rb.out;
  for (const char* f : {"plan.json", "episodes.jsonl", "timings.jsonl", "summary.csv", "summary.md", "index.html",
                        "plot_views.png", "plot_success.png", "plot_stages.png"})
    EXPECT_TRUE(fs::exists(a / f)) << f;
  const std::string bytes = slurp(a / "episodes.jsonl");
  EXPECT_EQ(bytes, slurp(b / "episodes.jsonl"));

  // 2 pipelines x 4 scene queries x 2 trials, in plan order, each with the shared line schema.
  auto eps = lines_of(a / "episodes.jsonl");
  ASSERT_EQ(eps.size(), 16u);
  EXPECT_EQ(key(eps[0]), "search_a/table_a.yaml/q1/0");
  EXPECT_EQ(key(eps[1]), "search_a/table_a.yaml/q1/1");
  EXPECT_EQ(key(eps[15]), "search_b/table_b.yaml/q4/1");
  for (const auto& e : eps) {
    for (const char* k : {"views", "localized", "planned", "success", "collision", "abstained"})
      EXPECT_TRUE(e["results"].contains(k)) << k;
    EXPECT_TRUE(e["results"]["localized"].is_null());  // not recorded by these pipelines: null, not invented
    EXPECT_TRUE(e["results"]["views"].is_number_integer());
    EXPECT_EQ(e["results"]["success"], e["status"] == "success");
  }
  // Timings say what each episode's reset cost, per stage (the driver's is world loading and
  // the history), and stay out of the deterministic records.
  for (const auto& t : lines_of(a / "timings.jsonl")) {
    ASSERT_TRUE(t["reset_ms"].is_object()) << t.dump();
    for (const char* stage : {"robot", "hazard", "sensor", "counter"}) EXPECT_TRUE(t["reset_ms"].contains(stage)) << t.dump();
    for (const auto& [stage, ms] : t["reset_ms"].items()) EXPECT_GE(ms.get<double>(), 0.0) << stage;
  }
  EXPECT_EQ(bytes.find("reset_ms"), std::string::npos);
  // Every pipeline meets the same trials: the seed depends on scene, query and trial only.
  EXPECT_EQ(eps[0]["seed"], eps[8]["seed"]);
  EXPECT_NE(eps[0]["seed"], eps[1]["seed"]);

  // The seed decides the outcomes: another seed changes them.
  const fs::path c = fresh("seed6");
  ASSERT_EQ(bcse("bench " + kDir + "/small.yaml --seed 6 --out " + c.string()).code, 0);
  EXPECT_NE(bytes, slurp(c / "episodes.jsonl"));

  // summary.md: one row per pipeline with n/N success and the Wilson interval; summary.csv agrees.
  int succ_a = 0;
  for (size_t i = 0; i < 8; ++i) succ_a += eps[i]["status"] == "success";
  const std::string md = slurp(a / "summary.md");
  EXPECT_NE(md.find("| search_a |"), std::string::npos) << md;
  EXPECT_NE(md.find(std::to_string(succ_a) + "/8 ("), std::string::npos) << md;
  EXPECT_NE(md.find("| search_a | occluded | 4 | N/A | N/A |"), std::string::npos) << md;
  EXPECT_NE(slurp(a / "summary.csv").find("search_a,all,8,"), std::string::npos);
}

TEST(Bench, TwoShardsMergedEqualTheUnshardedRun) {
  const fs::path whole = fresh("whole"), s1 = fresh("shard1"), s2 = fresh("shard2"), merged = fresh("merged");
  ASSERT_EQ(bcse("bench " + kDir + "/small.yaml --out " + whole.string()).code, 0);
  ASSERT_EQ(bcse("bench " + kDir + "/small.yaml --shard 1/2 --out " + s1.string()).code, 0);
  ASSERT_EQ(bcse("bench " + kDir + "/small.yaml --shard 2/2 --out " + s2.string()).code, 0);
  EXPECT_EQ(lines_of(s1 / "episodes.jsonl").size(), 8u);
  Result m = bcse("bench merge " + s1.string() + " " + s2.string() + " --out " + merged.string());
  ASSERT_EQ(m.code, 0) << m.out;
  EXPECT_EQ(slurp(merged / "episodes.jsonl"), slurp(whole / "episodes.jsonl"));
  EXPECT_EQ(slurp(merged / "summary.md"), slurp(whole / "summary.md"));
  // A shard alone is not the whole bench.
  EXPECT_EQ(bcse("bench merge " + s1.string() + " --out " + fresh("half").string()).code, 1);
}

TEST(Bench, CrashingAndHangingEpisodesAreRecordedAndTheRestFinish) {
  // --timeout 20: a sound episode under the sanitizers on a loaded 2-core machine takes seconds.
  const fs::path out = fresh("hazard");
  Result r = bcse("bench " + kDir + "/small.yaml --pipelines " + kDir + "/search_a.yaml --trials 1 --timeout 20 --jobs 2 " +
                  "--out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;  // no hazard set: the baseline for the next run
  const fs::path bad = fresh("hazard-bad");
  // Same pipeline with the hazard armed through a derived pipeline file.
  fs::create_directories(bad);
  std::ofstream(bad.string() + ".yaml") << "bcse: 1\nextends: " << kDir << "/search_a.yaml\nname: search_a\n"
                                        << "stages:\n  hazard:\n    params: {crash_query: q2, hang_query: q3}\n";
  Result h = bcse("bench --pipelines " + bad.string() + ".yaml --scenes " + kDir + "/scenes --trials 1 --timeout 20 " +
                  "--jobs 2 --seed 5 --out " + (bad / "out").string());
  EXPECT_EQ(h.code, 1) << h.out;  // an episode errored; the bench still finished
  auto base = lines_of(out / "episodes.jsonl");
  auto eps = lines_of(bad / "out" / "episodes.jsonl");
  ASSERT_EQ(eps.size(), 4u);
  ASSERT_EQ(base.size(), 4u);
  EXPECT_EQ(eps[1]["query"], "q2");
  EXPECT_EQ(eps[1]["status"], "error");
  // Under AddressSanitizer (abort_on_error) the segfault is reported and ends as SIGABRT.
  const std::string cause = eps[1]["cause"];
  EXPECT_TRUE(cause == "crashed: SIGSEGV (Segmentation fault)" || cause == "crashed: SIGABRT (Aborted)") << cause;
  EXPECT_TRUE(eps[1]["results"]["views"].is_null());
  EXPECT_EQ(eps[2]["query"], "q3");
  EXPECT_EQ(eps[2]["cause"], "timed out after 20 s (episode process killed)");
  // The others are intact: the same lines as without the hazard.
  EXPECT_EQ(eps[0], base[0]);
  EXPECT_EQ(eps[3], base[3]);
  fs::remove(bad.string() + ".yaml");
}

TEST(Bench, ResumeAfterAKillRepeatsNoEpisodeAndLeavesNoPartialLine) {
  const fs::path clean = fresh("clean"), out = fresh("killed");
  const fs::path slow = fresh("slow-pipeline");
  std::ofstream(slow.string() + ".yaml") << "bcse: 1\nextends: " << kDir << "/search_a.yaml\nname: search_a\n"
                                         << "stages:\n  hazard:\n    params: {sleep_ms: 250}\n";
  const std::string args = "bench --pipelines " + slow.string() + ".yaml --scenes " + kDir + "/scenes --trials 3 --seed 9 ";
  ASSERT_EQ(bcse(args + "--out " + clean.string()).code, 0);

  // Kill the bench (and with it its episode processes) midway.
  pid_t pid = fork();
  if (pid == 0) {
    std::string cmd = std::string(BCSE_BIN) + " " + kPlugins + args + "--out " + out.string() + " >/dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), nullptr);
    _exit(127);
  }
  const fs::path file = out / "episodes.jsonl";
  // Up to a minute: a sanitizer build on a loaded machine starts episodes slowly.
  for (int i = 0; i < 2400 && lines_of(file).size() < 3; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  const size_t before = lines_of(file).size();
  ASSERT_GE(before, 3u);
  ASSERT_LT(before, 12u);
  std::ofstream(file, std::ios::app) << R"({"pipeline":"search_a","scene":"tab)";  // a torn last line

  Result r = bcse(args + "--resume --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find(std::to_string(12 - before) + " episode(s) run now"), std::string::npos) << r.out;
  const std::string text = slurp(file);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  std::set<std::string> keys;
  for (const auto& l : lines_of(file)) EXPECT_TRUE(keys.insert(key(l)).second) << "repeated " << key(l);
  EXPECT_EQ(keys.size(), 12u);
  EXPECT_EQ(text, slurp(clean / "episodes.jsonl"));
  // Without --resume a used folder is refused.
  EXPECT_EQ(bcse(args + "--out " + out.string()).code, 2);
  fs::remove(slow.string() + ".yaml");
}

TEST(Bench, ExperimentFileErrorsAreLocated) {
  const fs::path f = fresh("bad-experiment").string() + ".yaml";
  std::ofstream(f) << "bcse: 1\npipelines: [nowhere.yaml]\ntrails: 3\nseed: -1\n";
  std::string cmd = std::string(BCSE_BIN) + " " + kPlugins + "validate " + f.string() + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string err;
  std::array<char, 4096> buf{};
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) err.append(buf.data(), n);
  EXPECT_NE(pclose(p), 0);
  EXPECT_NE(err.find(f.string() + ":2:13: error: pipeline file 'nowhere.yaml' does not exist"), std::string::npos) << err;
  EXPECT_NE(err.find(f.string() + ":3:1: error: unknown experiment key 'trails' (did you mean 'trials'?)"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find(f.string() + ":4:7: error: seed must be a non-negative whole number"), std::string::npos) << err;
  EXPECT_EQ(bcse("validate " + kDir + "/small.yaml").code, 0);
  fs::remove(f);
}

// The page renders in headless Chromium with every image loaded, and every
// episode link points at a file that exists.
TEST(Bench, IndexHtmlRendersWithEveryImageInChromium) {
  const fs::path out = fresh("html");
  ASSERT_EQ(bcse("bench " + kDir + "/small.yaml --out " + out.string()).code, 0);
  const std::string html = slurp(out / "index.html");
  size_t links = 0;
  for (size_t at = 0; (at = html.find("href=\"", at)) != std::string::npos; ++links) {
    at += 6;
    const std::string target = html.substr(at, html.find('"', at) - at);
    EXPECT_TRUE(fs::exists(out / target)) << target;
  }
  EXPECT_GT(links, 16u);
  const fs::path profile = fresh("chromium-profile");
  std::string cmd = "chromium --headless --no-sandbox --disable-gpu --user-data-dir=" + profile.string() +
                    " --virtual-time-budget=5000 --dump-dom file://" + (out / "index.html").string() + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  std::string dom;
  std::array<char, 4096> buf{};
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) dom.append(buf.data(), n);
  ASSERT_EQ(pclose(p), 0) << "chromium (Debian package `chromium`, installed by tools/deps.sh) did not run";
  EXPECT_NE(dom.find("data-images-loaded=\"3/3\""), std::string::npos) << dom.substr(0, 600);
  fs::remove_all(profile);
}

// Each episode of a bench opens only the libraries its pipeline's stages come from (`run
// --plugin-file`, which the bench fills in after it has loaded and checked every plugin): a run
// given those files finds nothing else, even on a plugin path that has more, and records the
// same episode as a run that opens every plugin.
TEST(Bench, APipelinesOwnLibrariesRunItsEpisodeAsEveryPluginWould) {
  const std::string std_so = std::string(BCSE_PLUGIN_DIR) + "/bcse_std.so";
  const std::string fixture_so = std::string(BCSE_FIXTURE_DIR) + "/bench_hazards/bench_hazards.so";
  ASSERT_TRUE(fs::exists(std_so) && fs::exists(fixture_so));
  const std::string episode = "run " + kDir + "/search_a.yaml --scene " + kDir + "/scenes/table_a.yaml --query q2 --seed 3";
  const fs::path only_std = fresh("pf-std");
  const std::string cmd = std::string(BCSE_BIN) + " " + kPlugins + episode + " --plugin-file " + std_so + " --out " +
                          only_std.string() + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string err;
  std::array<char, 4096> buf{};
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) err.append(buf.data(), n);
  const int status = pclose(p);
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 2);
  EXPECT_NE(err.find("unknown plugin 'fixture.query_list'"), std::string::npos) << err;

  const fs::path every = fresh("pf-every"), own = fresh("pf-own");
  ASSERT_EQ(bcse(episode + " --out " + every.string()).code, 0);
  ASSERT_EQ(bcse(episode + " --plugin-file " + std_so + " --plugin-file " + fixture_so + " --out " + own.string()).code, 0);
  const std::string line = slurp(every / "episodes.jsonl");
  EXPECT_FALSE(line.empty());
  EXPECT_EQ(line, slurp(own / "episodes.jsonl"));
  EXPECT_EQ(slurp(every / "results.json"), slurp(own / "results.json"));
  // run.json names the same libraries, by the same paths.
  EXPECT_EQ(json::parse(slurp(every / "run.json"))["plugins"], json::parse(slurp(own / "run.json"))["plugins"]);
  for (const auto& d : {only_std, every, own}) fs::remove_all(d);
}
