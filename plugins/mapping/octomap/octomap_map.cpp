#include "octomap_map.hpp"

#include "../common/dda.hpp"

#include <octomap/OcTree.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace bcse::mapping {
namespace {
octomap::point3d pt(const Vec3& v) { return octomap::point3d(float(v.x()), float(v.y()), float(v.z())); }
Vec3 vec(const octomap::point3d& p) { return Vec3(p.x(), p.y(), p.z()); }

// Bounds snapped outwards to multiples of the resolution, where octree voxels lie.
VoxelLattice snapped_lattice(const std::vector<double>& b, double res) {
  if (b.size() != 6)
    throw std::invalid_argument("bounds needs 6 numbers [xmin, ymin, zmin, xmax, ymax, zmax], got " +
                                std::to_string(b.size()));
  auto snap = [&](double v, bool up) {
    const double g = v / res, r = std::round(g);
    if (std::abs(g - r) < 1e-6) return r;
    return up ? std::ceil(g) : std::floor(g);
  };
  VoxelLattice l;
  l.voxel = res;
  int* n[3] = {&l.nx, &l.ny, &l.nz};
  const char* axis = "xyz";
  for (int a = 0; a < 3; ++a) {
    if (!(b[a + 3] > b[a]))
      throw std::invalid_argument(std::string("bounds: ") + axis[a] + "max " + std::to_string(b[a + 3]) +
                                  " is not above " + axis[a] + "min " + std::to_string(b[a]));
    const double lo = snap(b[a], false), hi = snap(b[a + 3], true);
    l.origin[a] = lo * res;
    *n[a] = static_cast<int>(hi - lo);
  }
  if (double(l.nx) * l.ny * l.nz > 4e8) throw std::invalid_argument("bounds hold too many octree voxels for grid()");
  return l;
}

// Length of o + t d inside the axis-aligned cube of edge s around c, as [t0, t1].
bool cube_span(const Vec3& o, const Vec3& d, const Vec3& c, double s, double& t0, double& t1) {
  t0 = -std::numeric_limits<double>::infinity();
  t1 = std::numeric_limits<double>::infinity();
  return clip_to_box(o, d, c - Vec3::Constant(0.5 * s), c + Vec3::Constant(0.5 * s), t0, t1);
}
}  // namespace

OctomapMap::OctomapMap(const OctomapConfig& config)
    : config_(config), lattice_(snapped_lattice(config.bounds, config.resolution)),
      tree_(std::make_unique<octomap::OcTree>(config.resolution)) {
  tree_->setProbHit(config.prob_hit);
  tree_->setProbMiss(config.prob_miss);
}

OctomapMap::~OctomapMap() = default;

bool OctomapMap::integrate(const RgbdFrame& frame, const MaskImage* exclude) {
  const auto& k = frame.intrinsics;
  const auto& depth = frame.depth;
  if (depth.width != k.width || depth.height != k.height || depth.channels != 1 || depth.empty())
    throw std::invalid_argument("depth image is " + std::to_string(depth.width) + "x" + std::to_string(depth.height) +
                                "x" + std::to_string(depth.channels) + " but the intrinsics say " +
                                std::to_string(k.width) + "x" + std::to_string(k.height) + "x1");
  if (exclude && (exclude->width != depth.width || exclude->height != depth.height || exclude->channels != 1))
    throw std::invalid_argument("exclude mask is " + std::to_string(exclude->width) + "x" +
                                std::to_string(exclude->height) + ", the depth image " + std::to_string(depth.width) +
                                "x" + std::to_string(depth.height));
  if (!config_.keyframes.is_new(last_keyframe_, frame.T_base_camera)) return false;

  // One ray per distinct endpoint voxel (octomap's discretised update).
  const Pose& T = frame.T_base_camera;
  octomap::KeySet ends;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const float z = depth.at(u, v);
      if (!(z > 0 && z >= k.min_depth && z <= k.max_depth) || (exclude && exclude->at(u, v))) continue;
      octomap::OcTreeKey key;
      if (tree_->coordToKeyChecked(pt(T * k.unproject(u, v, z)), key)) ends.insert(key);
    }
  const Vec3 o = T.translation(), lo = lattice_.origin, hi = lattice_.box().center + 0.5 * lattice_.box().extents;
  octomap::KeySet free_cells, occupied_cells;
  octomap::KeyRay ray;
  for (const auto& key : ends) {
    const Vec3 p = vec(tree_->keyToCoord(key));
    const Vec3 d = p - o;
    double t0 = 0, t1 = 1;
    if (!clip_to_box(o, d, lo, hi, t0, t1)) continue;
    const bool inside = t1 >= 1.0;
    if (tree_->computeRayKeys(pt(o + t0 * d), pt(o + t1 * d), ray)) free_cells.insert(ray.begin(), ray.end());
    if (inside) {
      occupied_cells.insert(key);
    } else if (octomap::OcTreeKey last; tree_->coordToKeyChecked(pt(o + t1 * d), last)) {
      free_cells.insert(last);  // computeRayKeys leaves out the end voxel
    }
  }
  for (const auto& key : free_cells)
    if (!occupied_cells.count(key)) tree_->updateNode(key, false, true);
  for (const auto& key : occupied_cells) tree_->updateNode(key, true, true);
  tree_->updateInnerOccupancy();

  if (!last_keyframe_) {
    const VoxelGrid g = grid();
    std::size_t occ = 0, seen = 0;
    for (const Cell c : g.cells) {
      occ += c == Cell::Occupied;
      seen += c != Cell::Unknown;
    }
    if (seen > 0) initial_occupied_ = double(occ) / double(seen);
  }
  last_keyframe_ = T;
  ++revision_;
  return true;
}

Map::Cell OctomapMap::state(const Vec3& p) const {
  if (!lattice_.locate(p)) return Cell::Unknown;
  const octomap::OcTreeNode* n = tree_->search(pt(p));
  if (!n) return Cell::Unknown;
  return tree_->isNodeOccupied(n) ? Cell::Occupied : Cell::Free;
}

Map::Ray OctomapMap::cast(const Vec3& origin, const Vec3& direction, double max_range) const {
  const double len = direction.norm();
  if (!(len > 0) || !std::isfinite(len)) throw std::invalid_argument("Map::cast: direction has no length");
  const Vec3 d = direction / len;
  Ray out;
  const OrientedBox3 box = lattice_.box();
  double t0 = 0, t1 = max_range;
  if (!clip_to_box(origin, d, box.center - 0.5 * box.extents, box.center + 0.5 * box.extents, t0, t1)) return out;
  const Vec3 a = origin + t0 * d, b = origin + t1 * d;
  octomap::KeyRay ray;
  if (!tree_->computeRayKeys(pt(a), pt(b), ray)) return out;
  const double s = tree_->getResolution();
  auto visit = [&](const octomap::OcTreeKey& key) {
    double c0, c1;
    if (!cube_span(origin, d, vec(tree_->keyToCoord(key)), s, c0, c1)) return true;
    c0 = std::max(c0, t0);
    c1 = std::min(c1, t1);
    if (c1 <= c0) return true;
    const octomap::OcTreeNode* n = tree_->search(key);
    if (!n) {
      out.unknown_length += c1 - c0;
    } else if (tree_->isNodeOccupied(n)) {
      out.hit = c0;
      return false;
    }
    return true;
  };
  for (const auto& key : ray)
    if (!visit(key)) return out;
  if (octomap::OcTreeKey last; tree_->coordToKeyChecked(pt(b), last)) visit(last);
  return out;
}

DepthImage OctomapMap::render_depth(const CameraIntrinsics& k, const Pose& T) const {
  DepthImage out(k.width, k.height, 1, 0.0f);
  const OrientedBox3 box = lattice_.box();
  const Vec3 lo = box.center - 0.5 * box.extents, hi = box.center + 0.5 * box.extents, o = T.translation();
  const double s = tree_->getResolution();
  tbb::parallel_for(tbb::blocked_range<int>(0, k.height, 4), [&](const tbb::blocked_range<int>& r) {
    for (int v = r.begin(); v != r.end(); ++v)
      for (int u = 0; u < k.width; ++u) {
        const Vec3 dc = Vec3((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0).normalized();
        const Vec3 d = T.linear() * dc;
        double t0 = 0, t1 = k.max_depth / dc.z();
        if (!clip_to_box(o, d, lo, hi, t0, t1)) continue;
        octomap::point3d end;
        if (!tree_->castRay(pt(o), pt(d), end, true, t1)) continue;
        double c0, c1;
        const double t = cube_span(o, d, vec(end), s, c0, c1) ? std::max(0.0, c0) : (vec(end) - o).norm();
        out.at(u, v) = static_cast<float>(t * dc.z());
      }
  });
  return out;
}

VoxelGrid OctomapMap::grid() const {
  VoxelGrid g;
  g.lattice = lattice_;
  g.cells.assign(lattice_.size(), Cell::Unknown);
  tbb::parallel_for(0, lattice_.nz, [&](int z) {
    for (int y = 0; y < lattice_.ny; ++y)
      for (int x = 0; x < lattice_.nx; ++x) {
        const octomap::OcTreeNode* n = tree_->search(pt(lattice_.center(x, y, z)));
        if (n) g.cells[static_cast<std::size_t>(lattice_.index(x, y, z))] = tree_->isNodeOccupied(n) ? Cell::Occupied : Cell::Free;
      }
  });
  return g;
}

SurfaceCloud OctomapMap::surface() const {
  SurfaceCloud c;
  const VoxelGrid g = grid();
  const auto& l = g.lattice;
  for (int z = 0; z < l.nz; ++z)
    for (int y = 0; y < l.ny; ++y)
      for (int x = 0; x < l.nx; ++x) {
        if (g.cells[static_cast<std::size_t>(l.index(x, y, z))] != Cell::Occupied) continue;
        Vec3 n = Vec3::Zero();
        const int p[3] = {x, y, z}, lim[3] = {l.nx, l.ny, l.nz};
        for (int a = 0; a < 3; ++a)
          for (int sgn : {-1, 1}) {
            int q[3] = {p[0], p[1], p[2]};
            q[a] += sgn;
            if (q[a] < 0 || q[a] >= lim[a]) continue;
            if (g.cells[static_cast<std::size_t>(l.index(q[0], q[1], q[2]))] == Cell::Free) n[a] += sgn;
          }
        c.points.push_back(l.center(x, y, z));
        c.normals.push_back(n.norm() > 0 ? Vec3(n.normalized()) : Vec3::Zero());
      }
  return c;
}

StageSpec OctomapBackend::spec() {
  return {.type = "mapping.octomap",
          .description = "OctoMap occupancy octree over the workspace box; no signed distance",
          .params = {param_double("voxel_size", 0.01, 0.001, 0.2, "octree resolution (m)"),
                     param_list("bounds", {0.1, -0.4, -0.03, 0.9, 0.4, 0.37},
                                "mapped box in the base frame [xmin, ymin, zmin, xmax, ymax, zmax] (m), snapped "
                                "outwards to whole voxels"),
                     param_double("prob_hit", 0.7, 0.5, 1.0, "occupancy probability of a hit"),
                     param_double("prob_miss", 0.4, 0.0, 0.5, "occupancy probability of a miss"),
                     param_double("keyframe_translation", 0.10, 0.0, 10.0,
                                  "camera translation from the last keyframe that makes a new one (m)"),
                     param_double("keyframe_rotation", 15.0, 0.0, 180.0,
                                  "camera rotation from the last keyframe that makes a new one (deg)")}};
}

void OctomapBackend::configure(const Params& p, Context&) {
  config_.bounds = p.get_list("bounds");
  config_.resolution = p.get_double("voxel_size");
  snapped_lattice(config_.bounds, config_.resolution);  // malformed bounds fail here, at load time
  config_.prob_hit = p.get_double("prob_hit");
  config_.prob_miss = p.get_double("prob_miss");
  config_.keyframes.translation = p.get_double("keyframe_translation");
  config_.keyframes.rotation_deg = p.get_double("keyframe_rotation");
}

std::shared_ptr<Map> OctomapBackend::create(const RgbdFrame& frame, const MaskImage* exclude, Context&) {
  auto map = std::make_shared<OctomapMap>(config_);
  map->integrate(frame, exclude);
  return map;
}

bool OctomapBackend::integrate(Map& map, const RgbdFrame& frame, const MaskImage* exclude, Context&) {
  auto* m = dynamic_cast<OctomapMap*>(&map);
  if (!m) throw std::invalid_argument("mapping.octomap can only integrate into a map it created");
  return m->integrate(frame, exclude);
}

}  // namespace bcse::mapping
