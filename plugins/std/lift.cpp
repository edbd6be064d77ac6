#include "stages.hpp"

#include <algorithm>
#include <cmath>

namespace bcse::std_stages {

StageSpec Lift::spec() {
  return {"std.lift", "generic", "lift a pixel to a 3D point in the base frame with valid depth and the camera pose",
          {param_int("window", 2, 0, 20, "half-size in pixels of the window whose median valid depth is used"),
           param_int("max_radius", 8, 0, 50,
                     "on a hole, the window grows up to this half-size until it holds valid depth (nearest first)")},
          {{"lift",
            "pixel + frame -> point p* in the base frame",
            {in_port("pixel", "Pixel", "pixel in the frame"), in_port("frame", "RgbdFrame", "RGB-D frame with pose"),
             out_port("point", "Point3", "lifted point (zero when not valid)"),
             out_port("valid", "bool", "false when no valid depth is near the pixel")}}}};
}

void Lift::configure(const Params& params, Context&) {
  window_ = static_cast<int>(params.get_int("window"));
  max_radius_ = static_cast<int>(params.get_int("max_radius"));
}

void Lift::run(std::string_view, Io& io, Context&) {
  const Pixel& px = io.in<Pixel>("pixel");
  const RgbdFrame& f = io.in<RgbdFrame>("frame");
  const CameraIntrinsics& k = f.intrinsics;
  const int u0 = static_cast<int>(std::floor(px.u)), v0 = static_cast<int>(std::floor(px.v));
  // The smallest window that holds valid depth: a hole at the pixel takes the
  // depth of its nearest valid neighbours, never of a surface farther away.
  std::vector<float> depths;
  for (int r = window_; r <= std::max(window_, max_radius_) && depths.empty(); ++r)
    for (int v = v0 - r; v <= v0 + r; ++v)
      for (int u = u0 - r; u <= u0 + r; ++u) {
        if (u < 0 || v < 0 || u >= f.depth.width || v >= f.depth.height) continue;
        float z = f.depth.at(u, v);
        if (std::isfinite(z) && z >= k.min_depth && z <= k.max_depth) depths.push_back(z);
      }
  if (depths.empty()) {
    io.out("valid", false);
    io.out("point", Vec3(Vec3::Zero()));
    return;
  }
  auto mid = depths.begin() + depths.size() / 2;
  std::nth_element(depths.begin(), mid, depths.end());
  const Vec3 p_cam = k.unproject(px.u, px.v, *mid);
  io.out("valid", true);
  io.out("point", Vec3(f.T_base_camera * p_cam));
}

}  // namespace bcse::std_stages
