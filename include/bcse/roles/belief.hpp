// Belief model: the target-location density b_t over the admissible workspace.
#pragma once

#include "bcse/roles/mapping.hpp"

namespace bcse {

/// b_t as weighted hypotheses x in Omega (cell centres of equal volume);
/// weights sum to one.
struct Belief {
  std::vector<Vec3> points;
  std::vector<double> weights;
  double cell_volume = 0;
};

class BCSE_API BeliefModel : public Stage {
 public:
  static constexpr const char* role = "belief";
  static std::vector<OpSpec> role_ops();

  /// b_0 from the map and the event track (empty track: uniform over Omega).
  virtual Belief init(const Map& map, const Track3D& track, Context& ctx) = 0;
  /// b_{t+1} from a new frame; `missed` when Point returned NOT_VISIBLE there.
  virtual void update(Belief& belief, const Map& map, const RgbdFrame& frame, bool missed, Context& ctx) = 0;

  void run(std::string_view op, Io& io, Context& ctx) final;
};

}  // namespace bcse
