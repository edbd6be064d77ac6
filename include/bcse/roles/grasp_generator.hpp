// Grasp generation and validation around a confirmed target (the paper's
// "Target Confirmation and View Refinement"): candidates associated with the
// target, checked for a feasible motion through the robot driver (a check only;
// nothing moves), a target-centred refinement view when the target's geometry
// is too incomplete, or abstention with a reason.
#pragma once

#include "bcse/roles/mapping.hpp"

#include <optional>
#include <string>

namespace bcse {

/// What a grasp generator is given. Pointers are null when the step binds nothing.
struct GraspRequest {
  const Map& map;
  Vec3 target = Vec3::Zero();          ///< action point p* in the base frame
  const OrientedBox3* box = nullptr;   ///< target box (the Breyer baseline is given one): association inside it
  const RgbdFrame* frame = nullptr;    ///< the latest view; a generator may keep a fine local map of the views it is given
  bool may_refine = true;              ///< false when the view budget is spent: plan or abstain, no view request
};

struct GraspProposal {
  GraspList grasps;                       ///< associated with the target, best first
  std::optional<Grasp> plan;              ///< the first grasp in rank order whose whole motion is feasible
  bool complete = true;                   ///< false when target geometry is too incomplete to trust
  std::optional<ViewCandidate> refine;    ///< a feasible target-centred view to take before regenerating
  std::string reason;                     ///< why there is no plan (abstention), or why a view is requested
};

class BCSE_API GraspGenerator : public Stage {
 public:
  static constexpr const char* role = "grasp_generator";
  static std::vector<OpSpec> role_ops();

  /// At most one of `plan` and `refine` is set; neither means abstain (`reason` says why).
  virtual GraspProposal generate(const GraspRequest& request, Context& ctx) = 0;

  void run(std::string_view op, Io& io, Context& ctx) final;
};

}  // namespace bcse
