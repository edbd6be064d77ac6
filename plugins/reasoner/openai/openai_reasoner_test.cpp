// reasoner.openai against a local chat-completions server (cpp-httplib, loopback
// only) that speaks the protocol: request contents, answer checking with one
// corrected retry, HTTP failures with retries then a clear error, the cache
// replaying with the server stopped, the API key in no written file, and
// recorded answers driving Record, Select, Locate and Point in a simulated episode.
#include "openai_reasoner.hpp"

#include <bcse/framework/loader.hpp>
#include <bcse/framework/pipeline.hpp>
#include <bcse/framework/scheduler.hpp>
#include <bcse/testing.hpp>

#include <gtest/gtest.h>
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>
#include <unistd.h>

using namespace bcse;
using namespace bcse::reasoner_openai;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const char* kKey = "sk-test-Zq8v3NOTAREALKEY41";

/// A chat-completions server on 127.0.0.1; `answer` maps a request to (status, message content).
class FakeServer {
 public:
  using Handler = std::function<std::pair<int, std::string>(const json& request)>;
  explicit FakeServer(Handler h) : handler_(std::move(h)) {
    server_.Post("/v1/chat/completions", [this](const httplib::Request& req, httplib::Response& res) {
      json body = json::parse(req.body);
      {
        std::lock_guard<std::mutex> lock(m_);
        requests_.push_back(body);
        auth_.push_back(req.get_header_value("Authorization"));
      }
      auto [status, content] = handler_(body);
      res.status = status;
      if (status != 200) {
        res.set_content("{\"error\": \"internal\"}", "application/json");
        return;
      }
      json out = {{"id", "chatcmpl-test"},
                  {"object", "chat.completion"},
                  {"model", body.value("model", "")},
                  {"choices", {{{"index", 0}, {"message", {{"role", "assistant"}, {"content", content}}},
                                {"finish_reason", "stop"}}}},
                  {"usage", {{"prompt_tokens", 1000 + int(req.body.size() / 1000)}, {"completion_tokens", 17},
                             {"total_tokens", 1017 + int(req.body.size() / 1000)}}}};
      res.set_content(out.dump(), "application/json");
    });
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ~FakeServer() { stop(); }
  void stop() {
    if (thread_.joinable()) {
      server_.stop();
      thread_.join();
    }
  }
  std::string endpoint() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }
  std::vector<json> requests() {
    std::lock_guard<std::mutex> lock(m_);
    return requests_;
  }
  std::vector<std::string> auth() {
    std::lock_guard<std::mutex> lock(m_);
    return auth_;
  }

 private:
  Handler handler_;
  httplib::Server server_;
  int port_ = 0;
  std::thread thread_;
  std::mutex m_;
  std::vector<json> requests_;
  std::vector<std::string> auth_;
};

std::string op_of(const json& req) { return req.at("response_format").at("json_schema").at("name"); }

int images_in(const json& req) {
  int n = 0;
  for (const auto& m : req.at("messages"))
    if (m.at("content").is_array())
      for (const auto& part : m.at("content")) n += part.at("type") == "image_url";
  return n;
}

std::string all_text(const json& req) {
  std::string s;
  for (const auto& m : req.at("messages")) {
    if (m.at("content").is_string()) s += m.at("content").get<std::string>() + "\n";
    else
      for (const auto& part : m.at("content"))
        if (part.at("type") == "text") s += part.at("text").get<std::string>() + "\n";
  }
  return s;
}

Video gradient_video(int frames, int w = 160, int h = 120) {
  Video v;
  for (int f = 0; f < frames; ++f) {
    auto fr = std::make_shared<RgbdFrame>();
    fr->stamp = f / 15.0;
    fr->color = ColorImage(w, h, 3);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) fr->color.at(x, y, 0) = std::uint8_t(x + f), fr->color.at(x, y, 1) = std::uint8_t(y);
    fr->intrinsics.width = w, fr->intrinsics.height = h;
    v.frames.push_back(fr);
  }
  return v;
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("bcse_openai_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

bcse::testing::StageHarness reasoner(const std::string& endpoint, std::map<std::string, std::string> extra = {}) {
  std::map<std::string, std::string> p = {{"endpoint", endpoint},     {"model", "qwen3-vl-test"},
                                          {"prompts_dir", BCSE_OPENAI_PROMPTS}, {"frames", "8"},
                                          {"timeout", "2"},            {"backoff", "0"}};
  for (auto& [k, v] : extra) p[k] = v;
  return bcse::testing::StageHarness::of<OpenAiReasoner>(p);
}

const char* kRecord = R"({"events": [{"action": "pick_and_place", "object": "pink mug", "other": "", "t_start": 1.0, "t_end": 2.5}]})";
const char* kSelect = R"({"target": "the handle of the pink mug", "cue": "the mug moved first"})";

std::pair<int, std::string> good(const json& req) {
  const std::string op = op_of(req);
  if (op == "record") return {200, kRecord};
  if (op == "select") return {200, kSelect};
  if (op == "locate") return {200, R"({"found": true, "box": [250, 500, 750, 1000]})"};
  if (op == "point") return {200, R"({"visible": true, "point": [500, 250]})"};
  return {200, R"({"match": true})"};
}

}  // namespace

TEST(ReasonerOpenAi, RequestsCarryTheModelTemperatureZeroTheImagesAndTheInstruction) {
  FakeServer server(good);
  auto h = reasoner(server.endpoint());
  const Video v = gradient_video(20);
  const auto rec = h.run("record", {{"video", Value::make(v)}});
  const auto& events = rec.at("events").as<EventRecord>();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].object, "pink mug");
  EXPECT_DOUBLE_EQ(events[0].t_end, 2.5);
  const auto sel = h.run("select", {{"events", rec.at("events")},
                                    {"instruction", Value::make<std::string>("pick up the handle of the first mug")}});
  EXPECT_EQ(sel.at("target").as<std::string>(), "the handle of the pink mug");
  const auto reqs = server.requests();
  ASSERT_EQ(reqs.size(), 2u);
  for (const auto& r : reqs) {
    EXPECT_EQ(r.at("model"), "qwen3-vl-test");
    EXPECT_EQ(r.at("temperature").get<double>(), 0.0);
    EXPECT_EQ(r.at("seed").get<int>(), 0);
  }
  EXPECT_EQ(images_in(reqs[0]), 8);  // the configured number, sampled from 20 frames
  EXPECT_NE(all_text(reqs[0]).find("Frame 0 (t = 0.00 s)"), std::string::npos);
  EXPECT_NE(all_text(reqs[0]).find("Frame 19 (t = 1.27 s)"), std::string::npos);  // first and last frames are sent
  EXPECT_EQ(images_in(reqs[1]), 0);
  EXPECT_NE(all_text(reqs[1]).find("pick up the handle of the first mug"), std::string::npos);
  EXPECT_NE(all_text(reqs[1]).find("\"pink mug\""), std::string::npos);  // the events are quoted
  const std::string url = reqs[0].at("messages")[0].at("content")[2].at("image_url").at("url");
  EXPECT_EQ(url.rfind("data:image/jpeg;base64,/9j/", 0), 0u);  // a JPEG data URL
}

TEST(ReasonerOpenAi, LocateAndPointMapTheModelsCoordinatesToFullImagePixels) {
  FakeServer server(good);
  const Video v = gradient_video(4, 200, 100);
  const Value frame = Value::make(*v.frames.back());
  {
    auto h = reasoner(server.endpoint());  // grid1000 over the whole 200 x 100 image
    const auto loc = h.run("locate", {{"video", Value::make(v)}, {"cue", Value::make<std::string>("moved first")},
                                      {"frame", frame}});
    ASSERT_TRUE(loc.at("found").as<bool>());
    const Box2D b = loc.at("box").as<Box2D>();
    EXPECT_NEAR(b.x0, 50, 1e-9);
    EXPECT_NEAR(b.y0, 50, 1e-9);
    EXPECT_NEAR(b.x1, 150, 1e-9);
    EXPECT_NEAR(b.y1, 100, 1e-9);
    EXPECT_EQ(images_in(server.requests().back()), 4 + 1);  // the video, then the scene now
    // Point inside that crop: [500, 250] of the crop -> (50 + 0.5*100, 50 + 0.25*50)
    const auto pt = h.run("point", {{"target", Value::make<std::string>("mug")}, {"frame", frame}, {"box", loc.at("box")}});
    ASSERT_TRUE(pt.at("visible").as<bool>());
    EXPECT_NEAR(pt.at("pixel").as<Pixel>().u, 100.0, 1e-9);
    EXPECT_NEAR(pt.at("pixel").as<Pixel>().v, 62.5, 1e-9);
  }
  {
    auto h = reasoner(server.endpoint(), {{"coordinates", "unit"}});
    FakeServer unit([](const json&) { return std::pair{200, std::string(R"({"visible": true, "point": [0.25, 0.5]})")}; });
    auto hu = reasoner(unit.endpoint(), {{"coordinates", "unit"}});
    const auto pt = hu.run("point", {{"target", Value::make<std::string>("mug")}, {"frame", frame}});
    EXPECT_NEAR(pt.at("pixel").as<Pixel>().u, 50.0, 1e-9);
    EXPECT_NEAR(pt.at("pixel").as<Pixel>().v, 50.0, 1e-9);
  }
  {
    // Absolute pixels of the sent image: image_max_side 100 halves the 200 x 100 frame.
    FakeServer px([](const json&) { return std::pair{200, std::string(R"({"visible": true, "point": [30, 40]})")}; });
    auto hp = reasoner(px.endpoint(), {{"coordinates", "pixels"}, {"image_max_side", "100"}});
    const auto pt = hp.run("point", {{"target", Value::make<std::string>("mug")}, {"frame", frame}});
    EXPECT_NEAR(pt.at("pixel").as<Pixel>().u, 60.0, 1e-9);
    EXPECT_NEAR(pt.at("pixel").as<Pixel>().v, 80.0, 1e-9);
    EXPECT_NE(all_text(px.requests().back()).find("100 x 50"), std::string::npos);  // the prompt names the sent size
  }
}

TEST(ReasonerOpenAi, AMalformedAnswerIsRetriedOnceQuotingTheErrorThenFailsClearly) {
  std::atomic<int> n{0};
  FakeServer once([&](const json& r) {
    return ++n == 1 ? std::pair{200, std::string("{\"visible\": tru")} : good(r);
  });
  auto h = reasoner(once.endpoint());
  const Video v = gradient_video(2);
  const auto pt = h.run("point", {{"target", Value::make<std::string>("mug")}, {"frame", Value::make(*v.frames[0])}});
  EXPECT_TRUE(pt.at("visible").as<bool>());
  const auto reqs = once.requests();
  ASSERT_EQ(reqs.size(), 2u);
  EXPECT_NE(all_text(reqs[1]).find("That answer cannot be used: the answer holds no JSON object"), std::string::npos);

  FakeServer never([](const json&) { return std::pair{200, std::string(R"({"visible": "yes"})")}; });
  auto h2 = reasoner(never.endpoint());
  try {
    h2.run("point", {{"target", Value::make<std::string>("mug")}, {"frame", Value::make(*v.frames[0])}});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("point: the model's answer is unusable after one retry: \"visible\" must be "
                                         "true or false"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(never.requests().size(), 2u);
}

TEST(ReasonerOpenAi, HttpFailuresAreRetriedWithBackoffThenReportedClearly) {
  const Video v = gradient_video(2);
  auto expect_failure = [&](bcse::testing::StageHarness& h, const std::string& what) {
    std::vector<double> waits;
    static_cast<OpenAiReasoner&>(h.stage()).client().sleep = [&](double s) { waits.push_back(s); };
    try {
      h.run("select", {{"events", Value::make(EventRecord{})}, {"instruction", Value::make<std::string>("x")}});
      ADD_FAILURE() << "no error for " << what;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("failed after 3 attempts: " + what), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find(kKey), std::string::npos);
    }
    EXPECT_EQ(waits, (std::vector<double>{0.5, 1.0}));
  };
  {
    FakeServer s500([](const json&) { return std::pair{500, std::string()}; });
    auto h = reasoner(s500.endpoint(), {{"backoff", "0.5"}});
    expect_failure(h, "HTTP 500");
    EXPECT_EQ(s500.requests().size(), 3u);
  }
  {
    FakeServer slow([](const json& r) {
      std::this_thread::sleep_for(std::chrono::milliseconds(400));
      return good(r);
    });
    auto h = reasoner(slow.endpoint(), {{"backoff", "0.5"}, {"timeout", "0.1"}});
    expect_failure(h, "no answer within the timeout");
  }
  {
    std::string endpoint;
    {
      FakeServer gone(good);
      endpoint = gone.endpoint();
    }  // stopped: nothing listens on the port now
    auto h = reasoner(endpoint, {{"backoff", "0.5"}});
    expect_failure(h, "cannot connect");
  }
  {
    // A 4xx says the request is wrong: no retry.
    FakeServer bad([](const json&) { return std::pair{400, std::string()}; });
    auto h = reasoner(bad.endpoint(), {{"backoff", "0.5"}});
    EXPECT_THROW(h.run("select", {{"events", Value::make(EventRecord{})}, {"instruction", Value::make<std::string>("x")}}),
                 std::runtime_error);
    EXPECT_EQ(bad.requests().size(), 1u);
  }
}

TEST(ReasonerOpenAi, TheCacheReplaysWithTheServerStoppedAndTheKeyIsNeverWritten) {
  ::setenv("BCSE_TEST_OPENAI_KEY", kKey, 1);
  const fs::path cache = temp_dir("cache");
  const Video v = gradient_video(12);
  const std::map<std::string, Value> in = {{"video", Value::make(v)}};
  EventRecord first;
  {
    FakeServer server(good);
    auto h = reasoner(server.endpoint(), {{"cache", "use"}, {"cache_dir", cache.string()},
                                          {"api_key_env", "BCSE_TEST_OPENAI_KEY"}});
    first = h.run("record", in).at("events").as<EventRecord>();
    ASSERT_EQ(server.auth().size(), 1u);
    EXPECT_EQ(server.auth()[0], std::string("Bearer ") + kKey);  // the key is sent ...
    server.stop();
    first = h.run("record", in).at("events").as<EventRecord>();  // ... and the same request is now answered offline
  }
  auto h = reasoner("http://127.0.0.1:9/v1", {{"cache", "replay"}, {"cache_dir", cache.string()}});
  const auto again = h.run("record", in).at("events").as<EventRecord>();
  ASSERT_EQ(again.size(), first.size());
  EXPECT_EQ(again[0].object, first[0].object);
  try {
    h.run("record", {{"video", Value::make(gradient_video(13))}});  // a different request
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cache replay: no cached answer"), std::string::npos) << e.what();
  }
  for (const auto& f : fs::recursive_directory_iterator(cache)) {
    std::ifstream is(f.path());
    std::stringstream ss;
    ss << is.rdbuf();
    EXPECT_EQ(ss.str().find(kKey), std::string::npos) << f.path();
  }
}

// Recorded answers for the first query of scenes/visible/visible_1.yaml:
// testdata/visible_1_q1.json holds what the local server answered for each op
// (written from the scene: its events, the target's box and a pixel on it, in
// the model's 0-1000 grid), and testdata/visible_1_q1.cache the request cache
// the recording run wrote (one file per request, named by the hash of the
// request). Re-record with BCSE_OPENAI_RECORD=1 (the test then writes the cache
// folder instead of comparing with it).
namespace {
fs::path recorded_cache() { return fs::path(BCSE_OPENAI_TESTDATA) / "visible_1_q1.cache"; }

std::map<std::string, std::string> files_in(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& f : fs::directory_iterator(dir)) {
    std::ifstream is(f.path(), std::ios::binary);
    std::stringstream ss;
    ss << is.rdbuf();
    out[f.path().filename().string()] = ss.str();
  }
  return out;
}

RunOptions visible_1_q1(const fs::path& out) {
  return {.seed = 1, .scene = std::string(BCSE_SCENES) + "/visible/visible_1.yaml", .out_dir = out, .max_episodes = 1};
}
}  // namespace

// The committed cache replays the recorded episode offline: no server anywhere.
TEST(ReasonerOpenAi, TheRecordedEpisodeReplaysOfflineFromTheCommittedCache) {
  Registry reg;
  load_plugins({fs::path(BCSE_PLUGIN_DIR)}, reg);
  if (!reg.find("robot_driver.sim") || !reg.find("reasoner.openai") || !reg.find("metric.localization"))
    GTEST_SKIP() << "needs the sim driver, std, metric and reasoner.openai modules";
  const json answers = json::parse(std::ifstream(fs::path(BCSE_OPENAI_TESTDATA) / "visible_1_q1.json"));
  const fs::path out = temp_dir("offline");
  const Pipeline p = load_pipeline(fs::path(BCSE_OPENAI_TESTDATA) / "reason.yaml", reg,
                                   {{"reasoner.endpoint", "http://127.0.0.1:9/v1"}, {"reasoner.cache", "replay"},
                                    {"reasoner.cache_dir", recorded_cache().string()}});
  const RunSummary s = run_pipeline(p, reg, visible_1_q1(out));
  ASSERT_EQ(s.episodes.size(), 1u);
  ASSERT_EQ(s.episodes[0].status, EpisodeResult::Status::Success)
      << s.episodes[0].cause << " (a cache miss means this build renders or encodes the frames differently from the "
      << "recording; re-record with BCSE_OPENAI_RECORD=1)";
  const json v = json::parse(s.episodes[0].values_json);
  EXPECT_EQ(v.at("target"), answers.at("select").at("target"));
  EXPECT_EQ(v.at("events").size(), answers.at("record").at("events").size());
  EXPECT_TRUE(v.at("inside").get<bool>()) << v.dump();
  int lines = 0;
  for (const auto& f : fs::recursive_directory_iterator(out))
    if (f.path().filename() == "reasoner.requests.jsonl") {
      std::ifstream is(f.path());
      for (std::string line; std::getline(is, line); ++lines) EXPECT_TRUE(json::parse(line).at("cached").get<bool>());
    }
  EXPECT_EQ(lines, 4);
}

// The recorded answers served by the local server drive Record, Select, Locate and Point in the
// simulated world; the requests are exactly the recorded ones (the same cache files) and the
// offline replay gives the same values.
TEST(ReasonerOpenAi, RecordedAnswersDriveASimulatedEpisodeEndToEnd) {
  Registry reg;
  load_plugins({fs::path(BCSE_PLUGIN_DIR)}, reg);
  if (!reg.find("robot_driver.sim") || !reg.find("reasoner.openai") || !reg.find("metric.localization"))
    GTEST_SKIP() << "needs the sim driver, std, metric and reasoner.openai modules";
  const json answers = json::parse(std::ifstream(fs::path(BCSE_OPENAI_TESTDATA) / "visible_1_q1.json"));
  FakeServer server([&](const json& r) { return std::pair{200, answers.at(op_of(r)).dump()}; });
  ::setenv("BCSE_TEST_OPENAI_KEY", kKey, 1);
  const bool recording = std::getenv("BCSE_OPENAI_RECORD") != nullptr;
  const fs::path out = temp_dir("episode"), cache = recording ? recorded_cache() : temp_dir("episode_cache");
  if (recording) fs::remove_all(cache);
  const fs::path pipeline = fs::path(BCSE_OPENAI_TESTDATA) / "reason.yaml";
  const std::vector<Override> set = {{"reasoner.endpoint", server.endpoint()}, {"reasoner.cache_dir", cache.string()},
                                     {"reasoner.api_key_env", "BCSE_TEST_OPENAI_KEY"}};
  const Pipeline p = load_pipeline(pipeline, reg, set);
  const RunSummary s = run_pipeline(p, reg, visible_1_q1(out));
  ASSERT_EQ(s.episodes.size(), 1u);
  ASSERT_EQ(s.episodes[0].status, EpisodeResult::Status::Success) << s.episodes[0].cause;
  const json v = json::parse(s.episodes[0].values_json);
  EXPECT_EQ(v.at("target"), answers.at("select").at("target"));
  EXPECT_TRUE(v.at("inside").get<bool>()) << v.dump();
  // The four stages asked once each.
  std::vector<std::string> ops;
  for (const auto& r : server.requests()) ops.push_back(op_of(r));
  EXPECT_EQ(ops, (std::vector<std::string>{"record", "select", "locate", "point"}));
  // Tokens and latency of every request are in the episode's record file.
  bool found_record = false;
  for (const auto& f : fs::recursive_directory_iterator(out))
    if (f.path().filename() == "reasoner.requests.jsonl") {
      found_record = true;
      std::ifstream is(f.path());
      std::string line;
      int lines = 0;
      while (std::getline(is, line)) {
        const json l = json::parse(line);
        EXPECT_GT(l.at("total_tokens").get<int>(), 1000);
        EXPECT_GE(l.at("latency_ms").get<double>(), 0.0);
        ++lines;
      }
      EXPECT_EQ(lines, 4);
    }
  EXPECT_TRUE(found_record);
  // The same requests as the recording: the same four cache files, byte for byte.
  EXPECT_EQ(files_in(cache), files_in(recorded_cache()));
  // Replayed offline from the committed cache with the server stopped: the same values.
  server.stop();
  const fs::path out2 = temp_dir("episode_replay");
  const Pipeline replay = load_pipeline(pipeline, reg,
                                        {set[0], {"reasoner.cache_dir", recorded_cache().string()},
                                         {"reasoner.cache", "replay"}});
  const RunSummary s2 = run_pipeline(replay, reg, visible_1_q1(out2));
  ASSERT_EQ(s2.episodes[0].status, EpisodeResult::Status::Success) << s2.episodes[0].cause;
  EXPECT_EQ(s2.episodes[0].values_json, s.episodes[0].values_json);
  // The key is in no file the runs wrote.
  for (const fs::path& d : {out, out2, cache})
    for (const auto& f : fs::recursive_directory_iterator(d)) {
      if (!f.is_regular_file()) continue;
      std::ifstream is(f.path(), std::ios::binary);
      std::stringstream ss;
      ss << is.rdbuf();
      EXPECT_EQ(ss.str().find(kKey), std::string::npos) << f.path();
    }
}

namespace {

fs::path frame_folder(const std::string& name, int frames) {
  const fs::path d = temp_dir(name);
  for (int i = 0; i < frames; ++i) {
    ColorImage c(200, 100, 3);
    for (int y = 0; y < 100; ++y)
      for (int x = 0; x < 200; ++x) c.at(x, y, 0) = std::uint8_t(x), c.at(x, y, 1) = std::uint8_t(2 * y + i);
    const EncodedImage e = encode_jpeg(c, crop_rect(c, nullptr), 1000, 95);
    std::ofstream(d / ("frame_" + std::to_string(100 + i) + ".jpg"), std::ios::binary) << e.jpeg;
  }
  return d;
}

/// "pixels of the image (W x H" in the prompt names the size of the image Point was sent.
std::string sent_size(const json& req) {
  const std::string t = all_text(req);
  const auto a = t.find("pixels of the image (");
  if (a == std::string::npos) return "?";
  const auto b = t.find(',', a);
  return t.substr(a + 21, b - a - 21);
}

fs::path project_pipelines() { return fs::path(BCSE_PIPELINES); }

}  // namespace

// The grounding of pipelines/reason.yaml, on a plain frame folder: Point in the
// located crop, then an expanded crop, then the full image; each path taken.
TEST(ReasonerOpenAi, GroundingFallsBackFromCropToExpandedCropToFullImage) {
  Registry reg;
  load_plugins({fs::path(BCSE_PLUGIN_DIR)}, reg);
  if (!reg.find("robot_driver.video") || !reg.find("video.expand_box") || !reg.find("reasoner.openai"))
    GTEST_SKIP() << "needs the robot_driver.video, video and reasoner.openai modules";
  const fs::path frames = frame_folder("grounding", 5);
  struct Case {
    int misses;                       // Point answers NOT_VISIBLE this many times first
    std::vector<std::string> sizes;   // the images Point was sent, in order
    Pixel pixel;                      // [20, 10] in pixels of the last image sent, in the full image
  };
  // Locate: [80, 40, 120, 60] of the 200 x 100 image; expanded x2: [60, 30, 140, 70].
  const std::vector<Case> cases = {{0, {"40 x 20"}, {100, 50}},
                                   {1, {"40 x 20", "80 x 40"}, {80, 40}},
                                   {2, {"40 x 20", "80 x 40", "200 x 100"}, {20, 10}},
                                   {3, {"40 x 20", "80 x 40", "200 x 100"}, {0, 0}}};
  for (const Case& c : cases) {
    std::atomic<int> points{0};
    FakeServer server([&](const json& r) {
      const std::string op = op_of(r);
      if (op == "locate") return std::pair{200, std::string(R"({"found": true, "box": [80, 40, 120, 60]})")};
      if (op == "point")
        return std::pair{200, std::string(points++ < c.misses ? R"({"visible": false, "point": [0, 0]})"
                                                                : R"({"visible": true, "point": [20, 10]})")};
      return good(r);
    });
    const fs::path out = temp_dir("grounding_run");
    const Pipeline p = load_pipeline(project_pipelines() / "reason.yaml", reg,
                                     {{"reasoner.endpoint", server.endpoint()}, {"reasoner.cache", "off"},
                                      {"reasoner.coordinates", "pixels"}, {"reasoner.prompts_dir", BCSE_OPENAI_PROMPTS},
                                      {"robot.instruction", "pick up the mug"}});
    const RunSummary s = run_pipeline(p, reg, {.scene = frames.string(), .out_dir = out});
    ASSERT_EQ(s.episodes.size(), 1u);
    ASSERT_NE(s.episodes[0].status, EpisodeResult::Status::Error) << s.episodes[0].cause;
    std::vector<std::string> sizes;
    for (const auto& r : server.requests())
      if (op_of(r) == "point") sizes.push_back(sent_size(r));
    EXPECT_EQ(sizes, c.sizes) << c.misses << " misses";
    const json v = json::parse(s.episodes[0].values_json);
    EXPECT_EQ(v.at("visible").get<bool>(), c.misses < 3);
    if (c.misses < 3) {
      EXPECT_NEAR(v.at("pixel")[0].get<double>(), c.pixel.u, 1e-9);
      EXPECT_NEAR(v.at("pixel")[1].get<double>(), c.pixel.v, 1e-9);
    }
    EXPECT_TRUE(fs::exists(out / "episode-0" / "reasoner.frames_seen.jpg"));
    EXPECT_TRUE(fs::exists(out / "episode-0" / ("reasoner.point_" + std::to_string(c.sizes.size()) + ".jpg")));
  }
}

// `bcse reason` on a folder of frames writes the record, the selection and the pictures.
TEST(ReasonerOpenAi, BcseReasonWritesTheRecordSelectionAndPictures) {
  if (!fs::exists(BCSE_BIN)) GTEST_SKIP() << "needs the bcse binary";
  const fs::path frames = frame_folder("cli", 6), out = temp_dir("cli_out");
  FakeServer server(good);
  const std::string cmd = std::string(BCSE_BIN) + " reason " + frames.string() +
                          " \"pick up the handle of the first mug\" --out " + out.string() +
                          " --set reasoner.endpoint=" + server.endpoint() + " --set reasoner.cache=off > " +
                          (out / "stdout.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << std::ifstream(out / "stdout.txt").rdbuf();
  const json v = json::parse(std::ifstream(out / "reason.json"));
  EXPECT_EQ(v.at("target"), "the handle of the pink mug");
  EXPECT_EQ(v.at("events").size(), 1u);
  // Locate [250, 500, 750, 1000] of 200 x 100 -> box [50, 50, 150, 100]; Point [500, 250] of it -> (100, 62.5).
  EXPECT_NEAR(v.at("pixel")[0].get<double>(), 100.0, 1e-9);
  EXPECT_NEAR(v.at("pixel")[1].get<double>(), 62.5, 1e-9);
  EXPECT_TRUE(fs::exists(out / "frames_seen.jpg"));
  EXPECT_TRUE(fs::exists(out / "last_frame_point.jpg"));
  EXPECT_EQ(images_in(server.requests().front()), 6);
}
