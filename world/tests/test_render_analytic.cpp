// Rendering against analytic geometry: the table plane and a sphere at known poses.
#include <bcse/world/renderer.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace bcse::world;
using bcse::Vec3;

namespace {

Scene analytic() { return load_scene(BCSE_WORLD_TEST_DIR "/scenes/good/analytic.yaml"); }

RenderOptions exact() {
  RenderOptions o;
  o.ideal = true;
  o.shadows = false;
  return o;
}

Vec3 ray_dir(const bcse::CameraIntrinsics& K, const bcse::Pose& T, int x, int y) {
  return T.linear() * Vec3((x - K.cx) / K.fx, (y - K.cy) / K.fy, 1.0);  // z = 1: t is the depth
}

// Smaller root of |o + t d - c| = r, or -1.
double sphere_t(const Vec3& o, const Vec3& d, const Vec3& c, double r, double* miss_distance = nullptr) {
  const Vec3 oc = o - c;
  const double a = d.squaredNorm(), b = 2 * oc.dot(d), cc = oc.squaredNorm() - r * r;
  const double tc = -oc.dot(d) / a;
  if (miss_distance) *miss_distance = (oc + tc * d).norm();
  const double disc = b * b - 4 * a * cc;
  if (disc < 0) return -1;
  return (-b - std::sqrt(disc)) / (2 * a);
}

}  // namespace

TEST(RenderAnalytic, PlaneDepthWithin1mmFromTiltedCamera) {
  const Scene s = analytic();
  Renderer r(s);
  const bcse::Pose T = look_at(Vec3(0.05, -0.1, 0.45), Vec3(0.6, 0.15, 0.0));
  const auto out = r.render(T, s.intrinsics, exact());
  const auto& K = s.intrinsics;
  int n = 0;
  double worst = 0;
  for (int y = 0; y < K.height; y += 3)
    for (int x = 0; x < K.width; x += 3) {
      if (out.instance.at(x, y) != Scene::instance_id(0)) continue;  // table pixels only
      const Vec3 d = ray_dir(K, T, x, y);
      const double t = -T.translation().z() / d.z();
      worst = std::max(worst, std::abs(out.depth.at(x, y) - t));
      ++n;
    }
  EXPECT_GT(n, 20000);
  EXPECT_LT(worst, 1e-3);
}

TEST(RenderAnalytic, SphereDepthWithin1mmAndMasksCarryIds) {
  const Scene s = analytic();
  const int ball = s.find("ball");
  Renderer r(s);
  const bcse::Pose T = look_at(Vec3(0.3, -0.1, 0.35), Vec3(0.55, 0.05, 0.05));
  const auto out = r.render(T, s.intrinsics, exact());
  const auto& K = s.intrinsics;
  const Vec3 c(0.55, 0.05, 0.05);
  int on = 0, wrong_id = 0;
  double worst = 0;
  for (int y = 0; y < K.height; ++y)
    for (int x = 0; x < K.width; ++x) {
      const Vec3 d = ray_dir(K, T, x, y);
      double miss = 0;
      const double t = sphere_t(T.translation(), d, c, 0.05, &miss);
      const std::uint16_t id = out.instance.at(x, y);
      if (miss < 0.045) {  // well inside the silhouette
        ++on;
        if (id != Scene::instance_id(ball) || out.part.at(x, y) != s.part_id(ball, 0)) ++wrong_id;
        const Vec3 p = T.translation() + t * d;
        const double cosv = std::abs((p - c).normalized().dot(d.normalized()));
        if (cosv > 0.3) worst = std::max(worst, std::abs(out.depth.at(x, y) - t));
      } else if (miss > 0.055) {  // well outside: table or background
        if (id == Scene::instance_id(ball)) ++wrong_id;
      }
    }
  EXPECT_GT(on, 5000);
  EXPECT_EQ(wrong_id, 0);
  EXPECT_LT(worst, 1e-3);
}

TEST(RenderAnalytic, LiftedPixelsReprojectOntoThemselvesAndOntoTheSurface) {
  const Scene s = analytic();
  Renderer r(s);
  const bcse::Pose T = look_at(Vec3(0.1, 0.2, 0.5), Vec3(0.55, 0.0, 0.0));
  const auto out = r.render(T, s.intrinsics, exact());
  const auto& K = s.intrinsics;
  int n = 0;
  for (int y = 0; y < K.height; y += 7)
    for (int x = 0; x < K.width; x += 7) {
      const float z = out.depth.at(x, y);
      if (z <= 0) continue;
      const Vec3 p_base = T * K.unproject(x, y, z);
      const auto px = K.project(T.inverse() * p_base);
      ASSERT_TRUE(px.has_value());
      EXPECT_NEAR(px->x(), x, 1e-6);
      EXPECT_NEAR(px->y(), y, 1e-6);
      if (out.instance.at(x, y) == Scene::instance_id(0)) {
        EXPECT_NEAR(p_base.z(), 0.0, 1e-3);
      } else {
        EXPECT_NEAR((p_base - Vec3(0.55, 0.05, 0.05)).norm(), 0.05, 1e-3);
      }
      ++n;
    }
  EXPECT_GT(n, 3000);
}

TEST(RenderAnalytic, StraightDownIsUniformDepth) {
  const Scene s = analytic();
  Renderer r(s);
  // Camera 0.5 m above the table at a spot away from the ball.
  const bcse::Pose T = look_at(Vec3(0.2, -0.4, 0.5), Vec3(0.2, -0.4, 0.0), Vec3::UnitX());
  const auto out = r.render(T, s.intrinsics, exact());
  for (int y = 0; y < out.depth.height; y += 5)
    for (int x = 0; x < out.depth.width; x += 5) ASSERT_NEAR(out.depth.at(x, y), 0.5, 1e-4) << x << "," << y;
}

TEST(RenderAnalytic, MovedBodyMovesInTheImage) {
  const Scene s = analytic();
  const int ball = s.find("ball");
  Renderer r(s);
  const bcse::Pose T = look_at(Vec3(0.5, 0.0, 0.6), Vec3(0.5, 0.0, 0.0), Vec3::UnitX());
  auto centroid = [&](const RenderResult& o) {
    double sx = 0, n = 0;
    for (int y = 0; y < o.instance.height; ++y)
      for (int x = 0; x < o.instance.width; ++x)
        if (o.instance.at(x, y) == Scene::instance_id(ball)) sx += x, ++n;
    return n > 0 ? sx / n : -1;
  };
  const double before = centroid(r.render(T, s.intrinsics, exact()));
  bcse::Pose P = s.bodies[ball].pose;
  P.translation().y() -= 0.1;  // -y is image +x for this camera
  r.set_pose(ball, P);
  const double after = centroid(r.render(T, s.intrinsics, exact()));
  ASSERT_GT(before, 0);
  EXPECT_NEAR(after - before, 0.1 * 615.0 / 0.55, 3.0);  // depth of the ball centre is 0.55 m
  r.set_visible(ball, false);
  EXPECT_LT(centroid(r.render(T, s.intrinsics, exact())), 0);
}
