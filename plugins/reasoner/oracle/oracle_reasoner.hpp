// A reasoner that reads simulation ground truth through an explicit error model in every stage:
// Record drops and swaps events, Select reads the instruction against the record and sometimes
// picks a wrong candidate, Locate's box jitters or misses, Point misses, jitters and needs a
// minimum visible area, the appearance check errs both ways. Seeded per episode; `perfect`
// turns every error off. It stands where an MLLM would in simulation; every operation reads the
// truth through the recorded door, so each episode that uses it is marked as having used it.
#pragma once

#include <bcse/roles/reasoner.hpp>

#include <random>

namespace bcse::oracle {

struct ErrorModel {
  double record_drop = 0, record_swap = 0;
  double select_wrong = 0;
  double locate_miss = 0, box_jitter = 0;
  double point_miss = 0, pixel_noise = 0;
  double verify_false_reject = 0, verify_false_accept = 0;
};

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
  bool chance(double p) { return p > 0 && uniform() < p; }

  ErrorModel err_;
  int min_pixels_ = 100;
  int box_margin_ = 8;
  std::mt19937_64 rng_;
};

}  // namespace bcse::oracle
