#include "belief_topdown.hpp"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace bcse::viz {

namespace {
struct Rgb {
  double r, g, b;
};
Rgb heat(double t) {  // black-body-like: dark red -> orange -> yellow
  t = std::clamp(t, 0.0, 1.0);
  return {255 * std::min(1.0, 0.3 + 1.4 * t), 255 * std::clamp(1.6 * t - 0.4, 0.0, 1.0), 120 * std::clamp(3 * t - 2, 0.0, 1.0)};
}
Rgb score_colour(double t) {  // blue -> red
  t = std::clamp(t, 0.0, 1.0);
  return {255 * t, 60, 255 * (1 - t)};
}

struct Canvas {
  ColorImage img;
  Vec3 lo;
  double scale;  // pixels per metre
  void put(int x, int y, Rgb c, double a = 1) {
    if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
    const double v[3] = {c.r, c.g, c.b};
    for (int k = 0; k < 3; ++k) img.at(x, y, k) = std::uint8_t(std::lround((1 - a) * img.at(x, y, k) + a * v[k]));
  }
  // Top-down: x to the right, y up in the picture.
  Eigen::Vector2d at(const Vec3& p) const { return {(p.x() - lo.x()) * scale, img.height - 1 - (p.y() - lo.y()) * scale}; }
  void disc(const Vec3& p, double r, Rgb c) {
    const auto q = at(p);
    for (int y = int(q.y() - r); y <= int(q.y() + r); ++y)
      for (int x = int(q.x() - r); x <= int(q.x() + r); ++x)
        if ((x - q.x()) * (x - q.x()) + (y - q.y()) * (y - q.y()) <= r * r) put(x, y, c);
  }
  void ring(const Vec3& p, double r, double w, Rgb c) {
    const auto q = at(p);
    for (int y = int(q.y() - r - w); y <= int(q.y() + r + w); ++y)
      for (int x = int(q.x() - r - w); x <= int(q.x() + r + w); ++x) {
        const double d = std::hypot(x - q.x(), y - q.y());
        if (std::abs(d - r) <= w) put(x, y, c);
      }
  }
  void line(const Vec3& a, const Vec3& b, Rgb c) {
    const auto p = at(a), q = at(b);
    const int n = int(std::max(std::abs(q.x() - p.x()), std::abs(q.y() - p.y()))) + 1;
    for (int i = 0; i <= n; ++i) {
      const double t = double(i) / n;
      put(int(std::lround(p.x() + t * (q.x() - p.x()))), int(std::lround(p.y() + t * (q.y() - p.y()))), c);
    }
  }
};
}  // namespace

ColorImage draw_topdown(const Belief& b, const VoxelGrid& grid, const ViewList* views, const ViewCandidate* best,
                        const OrientedBox3* box, int px, double margin) {
  const VoxelLattice& L = grid.lattice;
  Canvas c;
  c.scale = px / L.voxel;
  c.lo = L.origin - Vec3(margin, margin, 0);
  const int W = int(std::ceil((L.nx * L.voxel + 2 * margin) * c.scale)), H = int(std::ceil((L.ny * L.voxel + 2 * margin) * c.scale));
  c.img = ColorImage(W, H, 3, 40);
  // Occupancy per column: occupied anywhere above the table's layer wins, then unknown, else free.
  std::vector<double> mass(std::size_t(L.nx) * L.ny, 0.0);
  for (std::size_t i = 0; i < b.size(); ++i) {
    const auto x = b.cells[i] % L.nx, y = (b.cells[i] / L.nx) % L.ny;
    mass[std::size_t(y * L.nx + x)] += b.weights[i];
  }
  const double mmax = std::max(1e-300, *std::max_element(mass.begin(), mass.end()));
  for (int y = 0; y < L.ny; ++y)
    for (int x = 0; x < L.nx; ++x) {
      bool occ = false, unk = false;
      for (int z = 1; z < L.nz; ++z) {
        const Cell s = grid.cells[L.index(x, y, z)];
        occ |= s == Cell::Occupied;
        unk |= s == Cell::Unknown;
      }
      Rgb base = occ ? Rgb{70, 70, 80} : unk ? Rgb{135, 135, 140} : Rgb{215, 215, 210};
      const double t = mass[std::size_t(y * L.nx + x)] / mmax;
      const Rgb h = heat(t);
      const double a = t > 1e-3 ? 0.25 + 0.7 * std::sqrt(t) : 0.0;
      const Vec3 p0 = L.origin + L.voxel * Vec3(x, y + 1, 0);
      const auto q = c.at(p0);
      const int qx = int(std::lround(q.x())), qy = int(std::lround(q.y())) + 1;
      for (int v = 0; v < px; ++v)
        for (int u = 0; u < px; ++u) {
          c.put(qx + u, qy + v, base);
          c.put(qx + u, qy + v, h, a);
        }
    }
  if (views && !views->empty()) {
    double lo = 1e300, hi = -1e300;
    for (const auto& v : *views) lo = std::min(lo, v.score), hi = std::max(hi, v.score);
    for (const auto& v : *views) c.disc(v.T_base_camera.translation(), std::max(2, px), score_colour(hi > lo ? (v.score - lo) / (hi - lo) : 1.0));
  }
  if (best) {
    const Vec3 o = best->T_base_camera.translation(), z = best->T_base_camera.linear().col(2);
    c.line(o, o + 0.15 * Vec3(z.x(), z.y(), 0), {255, 255, 255});
    c.ring(o, 2.5 * std::max(2, px), 1.2, {255, 255, 255});
  }
  if (box) {
    Vec3 k[4];
    for (int i = 0; i < 4; ++i)
      k[i] = box->center + box->rotation * Vec3((i == 1 || i == 2) ? 0.5 : -0.5, i >= 2 ? 0.5 : -0.5, 0).cwiseProduct(box->extents);
    for (int i = 0; i < 4; ++i) c.line(k[i], k[(i + 1) % 4], {40, 230, 60});
  }
  return c.img;
}

StageSpec BeliefTopdown::spec() {
  return {.type = "viz.belief_topdown",
          .description = "top-down picture per search step: belief heat map over occupancy, scored views, chosen view",
          .params = {param_int("pixels_per_cell", 4, 1, 32, "picture pixels per map cell"),
                     param_double("margin", 0.3, 0.0, 2.0, "margin around the workspace (m), where views sit")},
          .ops = {{"draw", "write this step's PNG into the episode folder",
                   {in_port("belief", "Belief", "b_t"), in_port("map", "Map", "map"),
                    in_port("views", "ViewList", "scored candidates", true),
                    in_port("best", "ViewCandidate", "the chosen view", true),
                    in_port("box", "OrientedBox3", "the target's true box (evaluation pictures only)", true),
                    out_port("picture", "string", "path of the PNG written")}}}};
}

void BeliefTopdown::configure(const Params& p, Context&) {
  px_ = int(p.get_int("pixels_per_cell"));
  margin_ = p.get_double("margin");
}

void BeliefTopdown::reset(const EpisodeSpec&, Context&) { step_ = 0; }

void BeliefTopdown::run(std::string_view, Io& io, Context& ctx) {
  const Belief& b = io.in<Belief>("belief");
  const VoxelGrid grid = io.in<Map>("map").grid();
  const OrientedBox3* box = io.in_opt<OrientedBox3>("box");
  const ColorImage img = draw_topdown(b, grid, io.in_opt<ViewList>("views"), io.in_opt<ViewCandidate>("best"), box, px_, margin_);
  char name[64];
  std::snprintf(name, sizeof name, "%s%s_%02d.png", box ? "eval_" : "", ctx.instance_name().c_str(), step_++);
  std::filesystem::create_directories(ctx.output_dir());
  const std::filesystem::path path = ctx.output_dir() / name;
  if (!stbi_write_png(path.c_str(), img.width, img.height, 3, img.data.data(), img.width * 3))
    throw std::runtime_error("viz.belief_topdown: cannot write " + path.string());
  if (box) {
    // Evaluation: how the belief tracks the truth from step to step.
    ctx.log(LogLevel::Info, std::string(name) + ": belief mass in the true target box " + std::to_string(b.mass_in(*box)));
  }
  io.out("picture", path.string());
}

}  // namespace bcse::viz
