// Top-down parallel-jaw grasps at an action point: the simplest grasp proposal,
// needing no map. Grasp frame: z is the approach (down), y the closing axis.
#pragma once

#include <bcse/plugin.hpp>

namespace bcse::grasp {

class TopDown : public Stage {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  void run(std::string_view op, Io& io, Context& ctx) override;
  /// Grasps at p (the surface point p*), `steps` closing directions over 180
  /// degrees; the grasp centre stays at least `min_height` above the table (z = 0).
  static GraspList propose(const Vec3& p, double depth, double min_height, double width, int steps);

 private:
  double depth_ = 0.03, min_height_ = 0.032, width_ = 0.1;
  int steps_ = 4;
};

}  // namespace bcse::grasp
