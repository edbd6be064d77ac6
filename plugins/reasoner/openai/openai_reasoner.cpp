#include "openai_reasoner.hpp"

#include <dlfcn.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace bcse::reasoner_openai {

using nlohmann::json;

namespace {

const char* const kOps[] = {"record", "select", "locate", "point", "verify"};

// Installed beside the plugin: <plugin dir>/bcse_reasoner_openai.prompts/
std::filesystem::path default_prompts_dir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&default_prompts_dir), &info) && info.dli_fname)
    return std::filesystem::path(info.dli_fname).parent_path() / "bcse_reasoner_openai.prompts";
  return {};
}

std::string read_text(const std::filesystem::path& f) {
  std::ifstream in(f);
  if (!in) throw std::runtime_error("reasoner.openai: cannot read the prompt " + f.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string fixed(double v, int digits) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(digits);
  os << v;
  return os.str();
}

json events_json(const EventRecord& ev) {
  json a = json::array();
  for (const Event& e : ev)
    a.push_back({{"action", e.action}, {"object", e.object}, {"other", e.other}, {"t_start", e.t_start},
                 {"t_end", e.t_end}});
  return a;
}

}  // namespace

StageSpec OpenAiReasoner::spec() {
  return {
      .type = "reasoner.openai",
      .description = "video reasoning by a multimodal LLM over an OpenAI-compatible chat-completions endpoint "
                     "(vLLM, llama.cpp server, Ollama; Qwen3-VL in the paper)",
      .params = {
          param_string("endpoint", "http://127.0.0.1:8000/v1", {}, "base URL; requests go to <endpoint>/chat/completions"),
          param_string("model", "Qwen/Qwen3-VL-8B-Instruct", {}, "model name the server knows"),
          param_string("api_key_env", "OPENAI_API_KEY", {},
                       "environment variable holding the API key (unset: no key sent); the key is never logged or "
                       "written"),
          param_int("frames", 96, 1, 1024, "frames sampled uniformly from the video for Record and Locate"),
          param_int("video_max_side", 448, 32, 4096, "longer side of each sampled video frame as sent, pixels"),
          param_int("image_max_side", 1024, 32, 4096, "longer side of the Point / Locate / check image as sent"),
          param_int("jpeg_quality", 90, 10, 100, "JPEG quality of the images sent"),
          param_double("temperature", 0.0, 0.0, 2.0, "sampling temperature (the paper: 0)"),
          param_int("seed", 0, 0, 2147483647, "sampling seed sent with every request"),
          param_int("max_tokens", 1024, 16, 32768, "largest answer, tokens"),
          param_string("response_format", "json_schema", {"json_schema", "json_object", "none"},
                       "how JSON answers are requested (servers differ in what they support)"),
          param_string("coordinates", "grid1000", {"grid1000", "pixels", "unit"},
                       "the model's image coordinates: Qwen3-VL 0-1000 grid, absolute pixels of the sent image "
                       "(Qwen2.5-VL), or 0-1"),
          param_double("timeout", 120.0, 0.05, 3600.0, "seconds one HTTP attempt may take"),
          param_int("retries", 2, 0, 10, "HTTP attempts after the first (refused, timed out, 5xx, 429)"),
          param_double("backoff", 1.0, 0.0, 60.0, "seconds before the first retry, doubling after"),
          param_string("cache", "off", {"off", "use", "replay"},
                       "request cache: off; use (answers read and written by request hash); replay (read only, a "
                       "missing answer is an error)"),
          param_string("cache_dir", "", {}, "folder of the request cache"),
          param_string("prompts_dir", "", {}, "folder of the prompt files (empty: the ones installed with the plugin)"),
          param_bool("write_images", false,
                     "write a contact sheet of the frames sent and each Point image with its box and point"),
      }};
}

void OpenAiReasoner::configure(const Params& p, Context&) {
  model_ = p.get_string("model");
  response_format_ = p.get_string("response_format");
  convention_ = parse_convention(p.get_string("coordinates"));
  frames_ = int(p.get_int("frames"));
  video_max_side_ = int(p.get_int("video_max_side"));
  image_max_side_ = int(p.get_int("image_max_side"));
  quality_ = int(p.get_int("jpeg_quality"));
  max_tokens_ = int(p.get_int("max_tokens"));
  temperature_ = p.get_double("temperature");
  seed_ = p.get_int("seed");
  write_images_ = p.get_bool("write_images");
  ClientOptions o;
  o.endpoint = p.get_string("endpoint");
  const std::string env = p.get_string("api_key_env");
  if (const char* key = env.empty() ? nullptr : std::getenv(env.c_str())) o.api_key = key;
  o.timeout_s = p.get_double("timeout");
  o.retries = int(p.get_int("retries"));
  o.backoff_s = p.get_double("backoff");
  const std::string cache = p.get_string("cache");
  const CacheMode mode = cache == "use" ? CacheMode::Use : cache == "replay" ? CacheMode::Replay : CacheMode::Off;
  client_ = std::make_unique<ChatClient>(o, p.get_string("cache_dir"), mode);
  std::filesystem::path dir = p.get_string("prompts_dir");
  if (dir.empty()) dir = default_prompts_dir();
  for (const char* op : kOps) prompts_[op] = read_text(dir / (std::string(op) + ".txt"));
}

void OpenAiReasoner::reset(const EpisodeSpec&, Context&) {
  encoded_.clear();
  requests_ = 0, points_ = 0;
}

std::string OpenAiReasoner::prompt(const std::string& op, const std::map<std::string, std::string>& vars) const {
  std::string s = prompts_.at(op);
  for (const auto& [k, v] : vars) {
    const std::string tag = "{" + k + "}";
    for (auto pos = s.find(tag); pos != std::string::npos; pos = s.find(tag, pos + v.size())) s.replace(pos, tag.size(), v);
  }
  return s;
}

json OpenAiReasoner::image_part(const EncodedImage& img) const {
  return {{"type", "image_url"}, {"image_url", {{"url", "data:image/jpeg;base64," + base64(img.jpeg)}}}};
}

json OpenAiReasoner::frame_parts(const Video& video, std::vector<std::size_t>* indices) {
  const std::size_t n = video.frames.size(), m = std::min<std::size_t>(n, std::size_t(frames_));
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < m; ++i)
    idx.push_back(m == 1 ? n - 1 : std::size_t(std::llround(double(i) * double(n - 1) / double(m - 1))));
  std::vector<const ColorImage*> todo;
  std::vector<const RgbdFrame*> keys;
  for (std::size_t i : idx)
    if (!encoded_.count(video.frames[i].get())) todo.push_back(&video.frames[i]->color), keys.push_back(video.frames[i].get());
  auto enc = encode_frames(todo, video_max_side_, quality_);
  for (std::size_t i = 0; i < keys.size(); ++i) encoded_[keys[i]] = std::move(enc[i]);
  json parts = json::array();
  for (std::size_t i : idx) {
    parts.push_back({{"type", "text"},
                     {"text", "Frame " + std::to_string(i) + " (t = " + fixed(video.frames[i]->stamp, 2) + " s):"}});
    parts.push_back(image_part(encoded_.at(video.frames[i].get())));
  }
  if (indices) *indices = idx;
  return parts;
}

void OpenAiReasoner::note(Context& ctx, const std::string& op, const Response& r, const json& answer) {
  const json usage = answer.value("usage", json::object());
  json line = {{"request", ++requests_},
               {"op", op},
               {"model", model_},
               {"cache_key", r.key},
               {"cached", r.cached},
               {"attempts", r.attempts},
               {"latency_ms", r.latency_ms},
               {"prompt_tokens", usage.value("prompt_tokens", 0)},
               {"completion_tokens", usage.value("completion_tokens", 0)},
               {"total_tokens", usage.value("total_tokens", 0)}};
  const auto dir = ctx.output_dir();
  if (dir.empty()) return;  // a run without records
  std::filesystem::create_directories(dir);
  std::ofstream(dir / (ctx.instance_name() + ".requests.jsonl"), std::ios::app) << line.dump() << "\n";
}

json OpenAiReasoner::ask(const std::string& op, json user_content, Context& ctx,
                         const std::function<void(const json&)>& parse) {
  json messages = json::array({{{"role", "user"}, {"content", std::move(user_content)}}});
  std::string problem;
  for (int round = 0; round < 2; ++round) {
    json body = {{"model", model_},     {"messages", messages},     {"temperature", temperature_},
                 {"seed", seed_},       {"max_tokens", max_tokens_}, {"stream", false}};
    if (response_format_ == "json_schema")
      body["response_format"] = {{"type", "json_schema"},
                                 {"json_schema", {{"name", op}, {"schema", answer_schema(op)}, {"strict", true}}}};
    else if (response_format_ == "json_object")
      body["response_format"] = {{"type", "json_object"}};
    const Response r = client_->post(body.dump());
    json answer;
    std::string content;
    try {
      answer = json::parse(r.body);
      content = answer.at("choices").at(0).at("message").at("content").get<std::string>();
    } catch (const json::exception& e) {
      throw std::runtime_error("reasoner.openai: " + op + ": the server's answer is not a chat completion (" +
                               e.what() + ")");
    }
    note(ctx, op, r, answer);
    try {
      const json j = extract_json(content);
      parse(j);
      return j;
    } catch (const BadAnswer& e) {
      problem = std::string(e.what()) + "; the answer was: " + content.substr(0, 200);
      messages.push_back({{"role", "assistant"}, {"content", content}});
      messages.push_back({{"role", "user"},
                          {"content", std::string("That answer cannot be used: ") + e.what() +
                                          ". Answer again with JSON only, of exactly the shape asked for."}});
    }
  }
  throw std::runtime_error("reasoner.openai: " + op + ": the model's answer is unusable after one retry: " + problem);
}

EventRecord OpenAiReasoner::record(const Video& video, Context& ctx) {
  if (video.frames.empty()) throw std::runtime_error("reasoner.openai: record: the video has no frames");
  std::vector<std::size_t> idx;
  json content = json::array({{{"type", "text"}, {"text", prompt("record", {{"frames", std::to_string(std::min<std::size_t>(video.frames.size(), std::size_t(frames_)))}})}}});
  for (auto& part : frame_parts(video, &idx)) content.push_back(std::move(part));
  if (write_images_ && !ctx.output_dir().empty()) {
    std::vector<EncodedImage> seen;
    for (std::size_t i : idx) seen.push_back(encoded_.at(video.frames[i].get()));
    std::filesystem::create_directories(ctx.output_dir());
    write_contact_sheet(ctx.output_dir() / (ctx.instance_name() + ".frames_seen.jpg"), seen, idx);
  }
  EventRecord out;
  ask("record", std::move(content), ctx, [&](const json& j) { out = parse_record(j); });
  return out;
}

Selection OpenAiReasoner::select(const EventRecord& events, const std::string& instruction, Context& ctx) {
  const std::string text = prompt("select", {{"events", events_json(events).dump()}, {"instruction", instruction}});
  Selection out;
  ask("select", json::array({{{"type", "text"}, {"text", text}}}), ctx, [&](const json& j) { out = parse_select(j); });
  return out;
}

std::optional<Box2D> OpenAiReasoner::locate(const Video& video, const std::string& cue, const RgbdFrame& frame,
                                            Context& ctx) {
  const EncodedImage now = encode_jpeg(frame.color, crop_rect(frame.color, nullptr), image_max_side_, quality_);
  const std::size_t n = std::min<std::size_t>(video.frames.size(), std::size_t(frames_));
  json content = json::array({{{"type", "text"},
                               {"text", prompt("locate", {{"frames", std::to_string(n)},
                                                          {"cue", cue},
                                                          {"convention", describe(convention_, now.width, now.height)}})}}});
  if (!video.frames.empty())
    for (auto& part : frame_parts(video)) content.push_back(std::move(part));
  content.push_back({{"type", "text"}, {"text", "The scene now:"}});
  content.push_back(image_part(now));
  std::optional<Box2D> out;
  ask("locate", std::move(content), ctx, [&](const json& j) { out = parse_locate(j, convention_, now); });
  return out;
}

std::optional<Pixel> OpenAiReasoner::point(const std::string& target, const RgbdFrame& frame, const Box2D* box,
                                           Context& ctx) {
  const EncodedImage img = encode_jpeg(frame.color, crop_rect(frame.color, box), image_max_side_, quality_);
  json content = json::array(
      {{{"type", "text"}, {"text", prompt("point", {{"target", target}, {"convention", describe(convention_, img.width, img.height)}})}},
       image_part(img)});
  std::optional<Pixel> out;
  ask("point", std::move(content), ctx, [&](const json& j) { out = parse_point(j, convention_, img); });
  if (write_images_ && !ctx.output_dir().empty()) {
    std::filesystem::create_directories(ctx.output_dir());
    write_annotated(ctx.output_dir() / (ctx.instance_name() + ".point_" + std::to_string(++points_) + ".jpg"),
                    frame.color, box, out ? &*out : nullptr);
  }
  return out;
}

bool OpenAiReasoner::verify(const std::string& target, const RgbdFrame& frame, const Pixel& pixel, Context& ctx) {
  const ColorImage marked = with_marker(frame.color, pixel);
  const EncodedImage img = encode_jpeg(marked, crop_rect(marked, nullptr), image_max_side_, quality_);
  json content = json::array({{{"type", "text"}, {"text", prompt("verify", {{"target", target}})}}, image_part(img)});
  bool out = false;
  ask("verify", std::move(content), ctx, [&](const json& j) { out = parse_verify(j); });
  return out;
}

}  // namespace bcse::reasoner_openai
