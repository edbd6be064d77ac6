// Grasp generation around a confirmed target point.
#pragma once

#include "bcse/roles/mapping.hpp"

namespace bcse {

struct GraspProposal {
  GraspList grasps;       ///< best first, associated with the target
  bool complete = true;   ///< false when target geometry is too incomplete to trust
};

class BCSE_API GraspGenerator : public Stage {
 public:
  static constexpr const char* role = "grasp_generator";
  static std::vector<OpSpec> role_ops();

  virtual GraspProposal generate(const Map& map, const Vec3& target, Context& ctx) = 0;

  void run(std::string_view op, Io& io, Context& ctx) final;
};

}  // namespace bcse
