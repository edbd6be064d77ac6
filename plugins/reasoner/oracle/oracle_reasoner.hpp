// A reasoner that reads simulation ground truth through an explicit error model
// (miss rate, pixel noise). It stands where an MLLM would in simulation; every
// episode that uses it is marked as having used ground truth.
#pragma once

#include <bcse/roles/reasoner.hpp>

#include <random>

namespace bcse::oracle {

class OracleReasoner : public Reasoner {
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

 private:
  double uniform();
  double normal();

  double miss_rate_ = 0;
  double pixel_noise_ = 0;
  int min_pixels_ = 20;
  int box_margin_ = 8;
  std::mt19937_64 rng_;
};

}  // namespace bcse::oracle
