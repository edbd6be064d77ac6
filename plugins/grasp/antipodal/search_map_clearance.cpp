#include "search_map_clearance.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace bcse::grasp {

SearchMapClearance SearchMapClearance::of(const VoxelGrid& grid, const CollisionPolicy& policy,
                                          const std::vector<char>& resting, double padding,
                                          double approach_distance) {
  SearchMapClearance out;
  out.padding = padding;
  out.approach_distance = approach_distance;
  out.lattice = grid.lattice;
  if (grid.cells.size() != grid.lattice.size()) return out;
  out.blocking.assign(grid.cells.size(), 0);
  for (std::size_t i = 0; i < grid.cells.size(); ++i) {
    const Cell c = grid.cells[i];
    if (c == Cell::Free) continue;
    const Vec3 p = grid.lattice.center(std::int64_t(i));
    if (c == Cell::Occupied) out.blocking[i] = policy.blocks(c, p, BodyKind::ArmLink);
    else out.blocking[i] = (resting.empty() || resting[i]) && policy.blocks(c, p, BodyKind::Gripper);
  }
  out.index_rows();
  return out;
}

void SearchMapClearance::index_rows() {
  next_blocking.clear();
  if (blocking.size() != lattice.size()) return;
  next_blocking.resize(blocking.size());
  for (int z = 0; z < lattice.nz; ++z)
    for (int y = 0; y < lattice.ny; ++y) {
      const auto row = std::size_t(lattice.index(0, y, z));
      std::int32_t next = lattice.nx;
      for (int x = lattice.nx - 1; x >= 0; --x) {
        if (blocking[row + std::size_t(x)]) next = x;
        next_blocking[row + std::size_t(x)] = next;
      }
    }
}

bool SearchMapClearance::box_blocked(const OrientedBox3& box, const OrientedBox3* ignore) const {
  if (blocking.empty()) return false;
  const Mat3& R = box.rotation;
  const Vec3 half = 0.5 * box.extents + Vec3::Constant(padding);
  const Vec3 reach = R.cwiseAbs() * half;  // the grown box's world half size
  const double h = 0.5 * lattice.voxel;
  // A cube (world axes, half size h) and the grown box overlap only if they do
  // on the world axes (the loop's range) and on the box's axes (the test below);
  // the remaining separating axes are left out, so the test errs on refusing.
  const Vec3 cube_on_box = h * R.cwiseAbs().transpose() * Vec3::Ones();
  const Vec3 lo = (box.center - reach - Vec3::Constant(h) - lattice.origin) / lattice.voxel;
  const Vec3 hi = (box.center + reach + Vec3::Constant(h) - lattice.origin) / lattice.voxel;
  const int x0 = std::max(0, int(std::floor(lo.x() - 0.5))), x1 = std::min(lattice.nx - 1, int(std::ceil(hi.x() - 0.5)));
  const int y0 = std::max(0, int(std::floor(lo.y() - 0.5))), y1 = std::min(lattice.ny - 1, int(std::ceil(hi.y() - 0.5)));
  const int z0 = std::max(0, int(std::floor(lo.z() - 0.5))), z1 = std::min(lattice.nz - 1, int(std::ceil(hi.z() - 0.5)));
  // Only blocking cells can answer (in any order: one is enough), so each row
  // steps from one to the next when it is indexed.
  const bool indexed = next_blocking.size() == blocking.size();
  for (int z = z0; z <= z1; ++z)
    for (int y = y0; y <= y1; ++y) {
      const auto row = std::size_t(lattice.index(0, y, z));
      const auto next = [&](int x) { return indexed ? (x < lattice.nx ? int(next_blocking[row + std::size_t(x)]) : x) : x; };
      for (int x = next(x0); x <= x1; x = next(x + 1)) {
        if (!blocking[row + std::size_t(x)]) continue;
        const Vec3 c = lattice.center(x, y, z);
        const Vec3 d = c - box.center;
        if ((d.cwiseAbs().array() > (reach + Vec3::Constant(h)).array()).any()) continue;
        if (((R.transpose() * d).cwiseAbs().array() > (half + cube_on_box).array()).any()) continue;
        if (ignore && ignore->contains(c)) continue;
        return true;
      }
    }
  return false;
}

OrientedBox3 SearchMapClearance::between_fingers(const GripperGeometry& gr, const Grasp& g) const {
  const double v = lattice.voxel;
  OrientedBox3 b;
  b.rotation = g.T_base_grasp.linear();
  b.center = g.T_base_grasp * Vec3(0, 0, gr.finger_centre_z);
  b.extents = Vec3(gr.finger_size.x() + 2 * v, g.width + 2 * v, gr.finger_size.z() + 2 * v);
  return b;
}

namespace {

struct Part {
  const char* name;
  OrientedBox3 box;
};

// The fingers (open to the grasp's width) and the palm at grasp pose T, each
// swept straight back along the approach by `sweep` (a box again).
std::array<Part, 3> gripper_boxes(const GripperGeometry& gr, const Pose& T, double width, double sweep) {
  const Vec3 back(0, 0, -0.5 * sweep);
  std::array<Part, 3> out{};
  for (int i = 0; i < 2; ++i) {
    const double side = i ? 1.0 : -1.0;
    OrientedBox3& f = out[std::size_t(i)].box;
    out[std::size_t(i)].name = "finger";
    f.rotation = T.linear();
    f.center = T * (Vec3(0, side * (0.5 * width + 0.5 * gr.finger_size.y()), gr.finger_centre_z) + back);
    f.extents = gr.finger_size + Vec3(0, 0, sweep);
  }
  const Pose P = T * gr.T_grasp_palm;
  OrientedBox3& palm = out[2].box;
  out[2].name = "palm";
  palm.rotation = P.linear();
  palm.center = P.translation() + T.linear() * back;
  // The sweep in the palm box's own axes: exact when one of them is the approach, else a box around it.
  palm.extents = gr.palm_size + (gr.T_grasp_palm.linear().transpose() * Vec3(0, 0, sweep)).cwiseAbs();
  return out;
}

}  // namespace

bool SearchMapClearance::gripper_clear(const GripperGeometry& gr, const Grasp& g, std::string* why) const {
  if (blocking.empty()) return true;
  const OrientedBox3 ignore = between_fingers(gr, g);
  const auto first_blocked = [&](const std::array<Part, 3>& parts, const OrientedBox3* ig) -> const char* {
    for (const Part& p : parts)
      if (box_blocked(p.box, ig)) return p.name;
    return nullptr;
  };
  // The approach from the pre-grasp to the grasp with the cells between the
  // fingers left out, as the driver plans it; the pre-grasp itself against the whole map.
  const char* where = " on the approach";
  const char* part = first_blocked(gripper_boxes(gr, g.T_base_grasp, g.width, approach_distance), &ignore);
  if (!part) {
    Pose pre = g.T_base_grasp;
    pre.translation() -= approach_distance * g.T_base_grasp.linear().col(2);
    part = first_blocked(gripper_boxes(gr, pre, g.width, 0.0), nullptr);
    where = " at the pre-grasp";
  }
  if (part && why) *why = std::string("search map (padded) ") + part + where;
  return part == nullptr;
}

}  // namespace bcse::grasp
