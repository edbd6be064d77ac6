#include "placement.hpp"

#include <bcse/world/world.hpp>

#include <algorithm>

namespace bcse::world {

namespace detail {

Eigen::AlignedBox3d world_bounds(const Body& b, const Pose& T) {
  const Eigen::AlignedBox3d local = b.local_bounds();
  Eigen::AlignedBox3d out;
  for (int i = 0; i < 8; ++i) out.extend(T * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  return out;
}

// Lowest surface at (x, y) with `clearance_h` of free space above it: the table, a basket floor, the
// floor under a shelf board, or the top of whatever already stands there.
static double free_support(const PhysicsWorld& physics, const Eigen::Vector2d& p, double clearance_h) {
  const auto hits = physics.ray_test_all(Vec3(p.x(), p.y(), 2.0), Vec3(p.x(), p.y(), -0.2));
  std::vector<double> up{0.0}, down;  // the table top is always a candidate
  for (const auto& h : hits) {
    if (h.normal.z() > 0.3) up.push_back(h.point.z());
    else if (h.normal.z() < -0.3) down.push_back(h.point.z());
  }
  return lowest_free_surface(std::move(up), down, clearance_h);
}

double support_height(const PhysicsWorld& physics, const Eigen::AlignedBox3d& box, Footprint f) {
  std::vector<Eigen::Vector2d> pts;
  const Eigen::Vector2d c = box.center().head<2>();
  const Eigen::Vector2d h = 0.45 * (box.max() - box.min()).head<2>();  // just inside the corners
  if (f != Footprint::Corners) pts.push_back(c);
  if (f != Footprint::Centre)
    for (int sx : {-1, 1})
      for (int sy : {-1, 1}) pts.push_back(c + Eigen::Vector2d(sx * h.x(), sy * h.y()));
  const double height = box.max().z() - box.min().z();
  double z = 0;
  for (const auto& p : pts) z = std::max(z, free_support(physics, p, height + 0.005));
  return z;
}

Pose resting_pose(const PhysicsWorld& physics, const Body& b, const Mat3& R, double x, double y, Footprint f,
                  double clearance) {
  Pose T = Pose::Identity();
  T.linear() = R;
  T.translation() = Vec3(x, y, 0);
  const Eigen::AlignedBox3d box = world_bounds(b, T);
  T.translation().z() = support_height(physics, box, f) - box.min().z() + clearance;
  return T;
}

}  // namespace detail

World::World(Scene scene) : scene_(std::move(scene)) {
  physics_ = std::make_unique<PhysicsWorld>(scene_);
  // Bodies written without z rest on whatever is below them, in file order (occluders before objects).
  for (std::size_t i = 0; i < scene_.bodies.size(); ++i) {
    const Body& b = scene_.bodies[i];
    if (!b.rest_on_support) continue;
    const int id = static_cast<int>(i);
    physics_->hold(id);
    const Pose T = detail::resting_pose(*physics_, b, b.pose.linear(), b.pose.translation().x(), b.pose.translation().y(),
                                        detail::Footprint::CentreAndCorners, b.kind == BodyKind::Object ? 0.002 : 0.0);
    physics_->release(id, T);
  }
  physics_->settle(3.0);
  renderer_ = std::make_unique<Renderer>(scene_);
  sync_renderer();
}

World::~World() = default;

std::vector<Pose> World::poses() const {
  std::vector<Pose> out;
  for (std::size_t i = 0; i < scene_.bodies.size(); ++i) out.push_back(physics_->pose(static_cast<int>(i)));
  return out;
}

void World::sync_renderer() {
  for (std::size_t i = 0; i < scene_.bodies.size(); ++i) renderer_->set_pose(i, physics_->pose(static_cast<int>(i)));
}

RenderResult World::render(const Pose& T_base_camera, const RenderOptions& options) {
  return render(T_base_camera, scene_.intrinsics, options);
}

RenderResult World::render(const Pose& T_base_camera, const CameraIntrinsics& K, const RenderOptions& options) {
  sync_renderer();
  return renderer_->render(T_base_camera, K, options);
}

}  // namespace bcse::world
