// View generation and scoring for active perception.
#pragma once

#include "bcse/roles/belief.hpp"

namespace bcse {

/// What a view generator or scorer may look at. The map is always there; the
/// belief (the method) or a target box (Breyer et al.'s baseline, given the box)
/// only when the step binds them: a stage that needs one throws without it.
struct ViewRequest {
  const Map& map;
  const Belief* belief = nullptr;
  const OrientedBox3* box = nullptr;
  /// A frame of the camera that will take the views (its intrinsics); scorers only.
  const RgbdFrame* camera = nullptr;
};

class BCSE_API ViewGenerator : public Stage {
 public:
  static constexpr const char* role = "view_generator";
  static std::vector<OpSpec> role_ops();

  /// Candidate camera poses; only feasible ones (IK solution, no self-collision,
  /// no collision with the map where unknown space counts as occupied).
  virtual ViewList generate(const ViewRequest& request, Context& ctx) = 0;

  void run(std::string_view op, Io& io, Context& ctx) final;
};

class BCSE_API ViewScorer : public Stage {
 public:
  static constexpr const char* role = "view_scorer";
  static std::vector<OpSpec> role_ops();

  /// Sets every candidate's score; the framework returns them best first.
  virtual void score(ViewList& views, const ViewRequest& request, Context& ctx) = 0;

  void run(std::string_view op, Io& io, Context& ctx) final;
};

}  // namespace bcse
