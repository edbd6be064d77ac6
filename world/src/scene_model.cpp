// Small helpers of the scene model.
#include <bcse/world/scene.hpp>

namespace bcse::world {

int Body::part_index(const std::string& part) const {
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (parts[i].name == part) return static_cast<int>(i);
  return -1;
}

Eigen::AlignedBox3d Body::local_bounds() const {
  Eigen::AlignedBox3d b;
  for (const auto& part : parts)
    for (const auto& p : part.primitives) b.extend(bounds(p));
  return b;
}

TriangleMesh Body::mesh(int segments) const {
  TriangleMesh m;
  for (const auto& part : parts)
    for (const auto& p : part.primitives) m.append(tessellate(p, segments));
  return m;
}

int Scene::find(const std::string& name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

std::uint16_t Scene::part_id(int body_index, int part_index) const {
  int id = 1;
  for (int i = 0; i < body_index; ++i) id += static_cast<int>(bodies[i].parts.size());
  return static_cast<std::uint16_t>(id + part_index);
}

Pose look_at(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 z = (target - eye).normalized();
  Vec3 x = z.cross(up);
  if (x.norm() < 1e-9) x = z.cross(Vec3::UnitX());  // looking straight along `up`
  x.normalize();
  const Vec3 y = z.cross(x);  // image y points down
  Pose T = Pose::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

CameraIntrinsics d435i_intrinsics() {
  CameraIntrinsics K;
  K.width = 640;
  K.height = 480;
  K.fx = K.fy = 615.0;
  K.cx = 320.0;
  K.cy = 240.0;
  K.min_depth = 0.17;  // a D435i sees from about 0.17 m at 640x480 (its Min-Z grows with resolution)
  K.max_depth = 3.0;
  return K;
}

}  // namespace bcse::world
