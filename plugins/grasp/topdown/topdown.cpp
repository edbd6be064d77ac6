#include "topdown.hpp"

#include <algorithm>
#include <cmath>

namespace bcse::grasp {

StageSpec TopDown::spec() {
  return {.type = "grasp.topdown",
          .description = "top-down parallel-jaw grasps at the action point, several closing directions",
          .params = {param_double("depth", 0.03, 0.0, 0.1, "grasp centre below the surface point p* (m)"),
                     param_double("min_height", 0.032, 0.0, 0.3,
                                  "lowest grasp centre above the table top, so the fingertips clear it (m)"),
                     param_double("width", 0.1, 0.01, 0.2, "opening before closing (m)"),
                     param_int("directions", 4, 1, 36, "closing directions spread over 180 degrees")},
          .ops = {{"propose", "grasps at the action point, in order of preference",
                   {in_port("point", "Point3", "action point p* in the base frame"),
                    out_port("grasps", "GraspList", "grasps, first preferred")}}}};
}

void TopDown::configure(const Params& p, Context&) {
  depth_ = p.get_double("depth");
  min_height_ = p.get_double("min_height");
  width_ = p.get_double("width");
  steps_ = static_cast<int>(p.get_int("directions"));
}

GraspList TopDown::propose(const Vec3& p, double depth, double min_height, double width, int steps) {
  GraspList out;
  for (int k = 0; k < steps; ++k) {
    const double yaw = M_PI * k / steps;
    const Vec3 z(0, 0, -1), y(std::cos(yaw), std::sin(yaw), 0);
    Grasp g;
    g.T_base_grasp.linear() << y.cross(z), y, z;
    g.T_base_grasp.translation() = p + depth * z;
    g.T_base_grasp.translation().z() = std::max(g.T_base_grasp.translation().z(), min_height);
    g.width = width;
    g.score = 1.0 - static_cast<double>(k) / steps;
    out.push_back(g);
  }
  return out;
}

void TopDown::run(std::string_view, Io& io, Context&) {
  io.out("grasps", propose(io.in<Vec3>("point"), depth_, min_height_, width_, steps_));
}

static void register_stages(Registrar& r) { r.add<TopDown>(TopDown::spec()); }

}  // namespace bcse::grasp

BCSE_PLUGIN("bcse_grasp_topdown", "0.1.0", bcse::grasp::register_stages)
