// reasoner.openai: Record, Select, Locate, Point and the appearance check over
// an OpenAI-compatible chat-completions endpoint with images (vLLM, llama.cpp's
// server, Ollama serving Qwen3-VL, or any other VLM). Prompts are text files
// beside the plugin; answers are JSON checked against each op's shape; every
// request can be cached on disk for exact offline replay; tokens and latency of
// each request go to <instance>.requests.jsonl in the episode's output folder.
#pragma once

#include "answers.hpp"
#include "client.hpp"
#include "images.hpp"

#include <bcse/roles/reasoner.hpp>

#include <map>
#include <memory>

namespace bcse::reasoner_openai {

class OpenAiReasoner final : public Reasoner {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  void reset(const EpisodeSpec& episode, Context& ctx) override;

  EventRecord record(const Video& video, Context& ctx) override;
  Selection select(const EventRecord& events, const std::string& instruction, Context& ctx) override;
  std::optional<Box2D> locate(const Video& video, const std::string& cue, const RgbdFrame& frame,
                              Context& ctx) override;
  std::optional<Pixel> point(const std::string& target, const RgbdFrame& frame, const Box2D* box,
                             Context& ctx) override;
  bool verify(const std::string& target, const RgbdFrame& frame, const Pixel& pixel, Context& ctx) override;

  /// The message parts for the sampled frames of a video (for tests and benchmarks).
  nlohmann::json frame_parts(const Video& video, std::vector<std::size_t>* indices = nullptr);
  /// For tests: replaces the sleep between HTTP attempts.
  ChatClient& client() { return *client_; }

 private:
  /// Sends one request (and one corrected retry on a bad answer); `parse` throws BadAnswer.
  nlohmann::json ask(const std::string& op, nlohmann::json user_content, Context& ctx,
                     const std::function<void(const nlohmann::json&)>& parse);
  nlohmann::json image_part(const EncodedImage& img) const;
  void note(Context& ctx, const std::string& op, const Response& r, const nlohmann::json& answer);
  std::string prompt(const std::string& op, const std::map<std::string, std::string>& vars) const;

  std::unique_ptr<ChatClient> client_;
  std::map<std::string, std::string> prompts_;
  std::string model_, response_format_;
  Convention convention_ = Convention::Grid1000;
  int frames_ = 96, video_max_side_ = 448, image_max_side_ = 1024, quality_ = 90, max_tokens_ = 1024;
  double temperature_ = 0;
  std::int64_t seed_ = 0;
  bool write_images_ = false;
  // per episode
  std::map<const RgbdFrame*, EncodedImage> encoded_;
  int requests_ = 0, points_ = 0;
};

}  // namespace bcse::reasoner_openai
