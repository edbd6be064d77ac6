// The framework's own general-purpose stages (std.*).
#pragma once

#include "bcse/plugin.hpp"

#include <random>

namespace bcse::std_stages {

/// Lifts an image pixel to a 3D point in the base frame with valid depth
/// (the median of the valid depths in a small window, grown on a hole up to
/// max_radius) and the camera pose.
class Lift : public Stage {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  void run(std::string_view op, Io& io, Context& ctx) override;

 private:
  int window_ = 2;
  int max_radius_ = 8;
};

/// A seeded coin: `draw` is true with probability p. For toy pipelines and tests
/// of the scheduler; the seed comes from the run seed, so runs repeat exactly.
class Chance : public Stage {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  void reset(const EpisodeSpec& episode, Context& ctx) override;
  void run(std::string_view op, Io& io, Context& ctx) override;

 private:
  double p_ = 0.5;
  std::mt19937_64 rng_;
};

/// Counts calls within an episode; `done` once the count reaches `limit`.
class Counter : public Stage {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  void reset(const EpisodeSpec& episode, Context& ctx) override;
  void run(std::string_view op, Io& io, Context& ctx) override;

 private:
  std::int64_t limit_ = 1, count_ = 0;
};

/// A bool constant, for the arm of a branch that has nothing to compute.
class Flag : public Stage {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  void run(std::string_view op, Io& io, Context& ctx) override;

 private:
  bool value_ = false;
};

/// A string constant, e.g. the reason written by a branch that gives up.
class Text : public Stage {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  void run(std::string_view op, Io& io, Context& ctx) override;

 private:
  std::string text_;
};

void register_stages(Registrar& r);

}  // namespace bcse::std_stages
