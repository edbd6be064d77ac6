// Video reasoning: Record, Select, Locate, Point (and the appearance check used
// when recovering a hidden target from past frames).
#pragma once

#include "bcse/stage.hpp"

#include <optional>

namespace bcse {

struct Selection {
  std::string target;  ///< appearance description of the requested object or part
  std::string cue;     ///< event description that distinguishes it
};

class BCSE_API Reasoner : public Stage {
 public:
  static constexpr const char* role = "reasoner";
  static std::vector<OpSpec> role_ops();

  /// Record: video -> time-ordered events (a_i, o_i, r_i). No instruction.
  virtual EventRecord record(const Video& video, Context& ctx) = 0;
  /// Select: events + instruction -> target and cue.
  virtual Selection select(const EventRecord& events, const std::string& instruction, Context& ctx) = 0;
  /// Locate: a box in `frame` for the cue, or nullopt.
  virtual std::optional<Box2D> locate(const Video& video, const std::string& cue, const RgbdFrame& frame,
                                      Context& ctx) = 0;
  /// Point: an action pixel for the target in `frame` (inside `box` when given), or
  /// nullopt for NOT_VISIBLE.
  virtual std::optional<Pixel> point(const std::string& target, const RgbdFrame& frame,
                                     const Box2D* box, Context& ctx) = 0;
  /// Appearance check: does the pixel show the target?
  virtual bool verify(const std::string& target, const RgbdFrame& frame, const Pixel& pixel, Context& ctx) = 0;

  void run(std::string_view op, Io& io, Context& ctx) final;
};

}  // namespace bcse
