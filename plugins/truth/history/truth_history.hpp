// Stages that hand the method ground truth through the recorded door
// (Context::ground_truth): every run that uses them is marked as having read it.
//   truth.event_track: the target's true positions over the history video, the
//     stand-in for video reasoning's past-track recovery until that lands.
//   truth.target_box: the target's annotated box now (Breyer et al.'s baseline is
//     given it; evaluation pictures draw it).
#pragma once

#include <bcse/plugin.hpp>

namespace bcse::truth {

class EventTrack : public Stage {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  void run(std::string_view op, Io& io, Context& ctx) override;

 private:
  bool visible_only_ = true;
  int min_pixels_ = 30;
};

class TargetBox : public Stage {
 public:
  static StageSpec spec();
  /// The same box as `metric.target_box`: an evaluation stage (pictures, scores),
  /// whose reads the run record counts as evaluation, never as the method's.
  static StageSpec evaluation_spec();
  void run(std::string_view op, Io& io, Context& ctx) override;
};

}  // namespace bcse::truth
