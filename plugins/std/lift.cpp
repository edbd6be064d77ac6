#include "stages.hpp"

#include <algorithm>
#include <cmath>

namespace bcse::std_stages {

StageSpec Lift::spec() {
  return {"std.lift", "generic", "lift a pixel to a 3D point in the base frame with valid depth and the camera pose",
          {param_int("window", 2, 0, 20, "half-size in pixels of the window whose median valid depth is used")},
          {{"lift",
            "pixel + frame -> point p* in the base frame",
            {in_port("pixel", "Pixel", "pixel in the frame"), in_port("frame", "RgbdFrame", "RGB-D frame with pose"),
             out_port("point", "Point3", "lifted point (zero when not valid)"),
             out_port("valid", "bool", "false when no valid depth is near the pixel")}}}};
}

void Lift::configure(const Params& params, Context&) { window_ = static_cast<int>(params.get_int("window")); }

void Lift::run(std::string_view, Io& io, Context&) {
  const Pixel& px = io.in<Pixel>("pixel");
  const RgbdFrame& f = io.in<RgbdFrame>("frame");
  const CameraIntrinsics& k = f.intrinsics;
  const int u0 = static_cast<int>(std::floor(px.u)), v0 = static_cast<int>(std::floor(px.v));
  std::vector<float> depths;
  for (int v = v0 - window_; v <= v0 + window_; ++v)
    for (int u = u0 - window_; u <= u0 + window_; ++u) {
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
