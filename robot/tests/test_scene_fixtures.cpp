#include "test_scene_fixtures.hpp"

#include <bcse/robot/collision_checker.hpp>

#include <numbers>

namespace bcse::robot::fixtures {

namespace {
Pose at(double x, double y, double z) {
  Pose p = Pose::Identity();
  p.translation() = Vec3(x, y, z);
  return p;
}
}  // namespace

double table_surface_z() { return 0.0; }

CollisionScene table_scene() {
  return {
      {"table", at(0.35, 0.0, -0.025), CollisionShape::box({1.2, 1.2, 0.05})},
      {"crate", at(0.5, 0.3, 0.06), CollisionShape::box({0.12, 0.12, 0.12})},
      {"wall", at(0.45, -0.55, 0.1), CollisionShape::box({0.3, 0.02, 0.2})},
  };
}

JointVector random_configuration(const RobotModel& model, std::mt19937& rng) {
  JointVector q(model.dof());
  for (size_t i = 0; i < q.size(); ++i) {
    const auto& l = model.limits()[i];
    std::uniform_real_distribution<double> d(std::max(l.lower, -std::numbers::pi), std::min(l.upper, std::numbers::pi));
    q[i] = d(rng);
  }
  return q;
}

std::vector<SampledView> sample_table_views(const RobotModel& model, int count, unsigned seed) {
  std::mt19937 rng(seed);
  auto shared = RobotModel::load(model.urdf_path());
  CollisionChecker checker(shared);
  checker.set_scene(table_scene());
  std::vector<SampledView> out;
  for (int tries = 0; static_cast<int>(out.size()) < count && tries < 200000; ++tries) {
    const JointVector q = random_configuration(model, rng);
    const Pose T = model.fk_camera(q);
    const Vec3 z = T.linear().col(2);
    const Vec3 c = T.translation();
    if (z.z() > -0.5 || c.z() < 0.15 || c.z() > 0.9) continue;  // must look down at the table from above
    const double s = (table_surface_z() - c.z()) / z.z();
    const Vec3 hit = c + s * z;
    if (hit.x() < 0.2 || hit.x() > 0.9 || std::abs(hit.y()) > 0.5) continue;
    if (!checker.check_configuration(q).ok) continue;
    out.push_back({q, T});
  }
  return out;
}

}  // namespace bcse::robot::fixtures
