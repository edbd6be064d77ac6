// Metrics scored against simulation ground truth; episodes that use them are
// marked as having read it.
#pragma once

#include <bcse/plugin.hpp>

namespace bcse::metric {

/// The paper's localization metric: the action point p* lies in the target's
/// annotated 3D oriented box (base frame).
class Localization : public Stage {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  void run(std::string_view op, Io& io, Context& ctx) override;

 private:
  double margin_ = 0;
};

/// Grasp success: the driver lifted something, and it is the target (the
/// requested part, when the target is a part).
class GraspSuccess : public Stage {
 public:
  static StageSpec spec();
  void run(std::string_view op, Io& io, Context& ctx) override;
  /// "mug.handle" lifted for target "mug" counts; "mug.body" for "mug.handle" does not.
  static bool matches(const std::string& target, const std::string& grasped);
};

/// Belief mass inside the target's true box, step by step (evaluation of the
/// search, never input to it): whether every observation folded into b_t so far
/// moved mass towards the truth.
class BeliefMass : public Stage {
 public:
  static StageSpec spec();
  void reset(const EpisodeSpec& episode, Context& ctx) override;
  void run(std::string_view op, Io& io, Context& ctx) override;

 private:
  double last_ = -1;   ///< mass at the previous call this episode, -1 before the first
  bool rising_ = true;
};

}  // namespace bcse::metric
