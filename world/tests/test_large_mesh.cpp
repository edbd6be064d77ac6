// Large meshes: physics and collision get a vertex-clustered copy within a triangle
// budget, the renderer keeps the full mesh, and a 1M-triangle mesh plays a scene.
#include "large_mesh.hpp"

#include "../src/mesh_simplify.hpp"

#include <bcse/world/world.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

using namespace bcse::world;
using bcse::Pose;
namespace fs = std::filesystem;

TEST(LargeMesh, ClusteringKeepsTheBudgetAndTheShapeWithinOneCell) {
  const double r = 0.04;
  const TriangleMesh ball = test::uv_sphere(r, 300, 600);  // 359k triangles
  ASSERT_GT(ball.size(), 300000u);
  const auto s = detail::cluster_vertices(ball, 20000);
  EXPECT_LE(s.mesh.size(), 20000u);
  EXPECT_GT(s.mesh.size(), 2000u);  // still a ball, not a box
  ASSERT_GT(s.cell, 0.0);
  const double tol = s.cell * std::sqrt(3.0);
  EXPECT_LT(tol, 0.01);
  for (const auto& v : s.mesh.vertices) {
    // Means of points of the sphere: inside it, at most a cell diagonal below its surface.
    const double d = v.cast<double>().norm();
    ASSERT_LE(d, r + 1e-6);
    ASSERT_GE(d, r - tol);
  }
  for (const auto& t : s.mesh.triangles) {
    ASSERT_TRUE(t.minCoeff() >= 0 && t.maxCoeff() < static_cast<int>(s.mesh.vertices.size()));
    ASSERT_TRUE(t.x() != t.y() && t.y() != t.z() && t.x() != t.z());
  }
  // Within the budget: unchanged.
  const TriangleMesh small = test::uv_sphere(r, 20, 40);
  const auto same = detail::cluster_vertices(small, 20000);
  EXPECT_EQ(same.cell, 0.0);
  EXPECT_EQ(same.mesh.size(), small.size());
}

// Bullet's BVH and hull work grow with the triangles: a million-triangle ball
// must load, settle, render and play its event in seconds (timed in
// world/bench/bench_world.cpp, BM_LoadMillionTriangleScene).
TEST(LargeMesh, MillionTriangleMeshLoadsAndPlaysItsHistory) {
  const fs::path dir = fs::temp_directory_path() / ("bcse_large_mesh_" + std::to_string(::getpid()));
  const fs::path file = test::write_large_mesh_scene(dir, 1000000);
  const Scene scene = load_scene(file);
  const int ball = scene.find("ball");
  ASSERT_GE(ball, 0);
  const Primitive& p = scene.bodies[ball].parts.at(0).primitives.at(0);
  EXPECT_GE(p.mesh->size(), 990000u);  // the renderer's mesh: in full
  ASSERT_TRUE(p.collision_mesh);
  EXPECT_LE(p.collision_mesh->size(), detail::kMaxCollisionTriangles);
  for (const Solid& s : solids(p)) EXPECT_LE(s.mesh->size(), detail::kMaxCollisionTriangles);

  World world(scene);
  // It rests where it was put, on the table (radius 4 cm).
  const Pose rest = world.pose(ball);
  EXPECT_NEAR(rest.translation().z(), 0.04, 0.01);
  EXPECT_NEAR((rest.translation().head<2>() - Eigen::Vector2d(0.42, 0.06)).norm(), 0.0, 0.015);
  HistoryOptions ho;
  ho.render_video = false;
  const History h = world.play_history(ho);
  const Pose end = world.pose(ball);
  EXPECT_NEAR((end.translation().head<2>() - Eigen::Vector2d(0.36, -0.05)).norm(), 0.0, 0.03);
  EXPECT_NEAR(end.translation().z(), 0.04, 0.01);
  // The last frame shows the full-resolution ball.
  const RenderResult view = world.render(scene.T_base_camera);
  const auto id = Scene::instance_id(ball);
  EXPECT_GT(std::count(view.instance.data.begin(), view.instance.data.end(), id), 200);
  fs::remove_all(dir);
}

// A NaN vertex would poison the bounds, the BVH and the clustering: the file is refused at its line.
TEST(LargeMesh, NonFiniteVertexIsALocatedError) {
  const fs::path dir = fs::temp_directory_path() / ("bcse_nan_mesh_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  TriangleMesh m = test::uv_sphere(0.03, 8, 16);
  m.vertices[5].y() = std::numeric_limits<float>::quiet_NaN();
  test::write_ply(m, dir / "bad.ply");
  try {
    parse_scene("objects:\n  - {name: rock, type: mesh, file: bad.ply, position: [0.5, 0.0]}\n", "nan_mesh.yaml", dir);
    ADD_FAILURE() << "accepted";
  } catch (const SceneError& e) {
    ASSERT_EQ(e.problems().size(), 1u) << e.what();
    EXPECT_EQ(e.problems()[0], "nan_mesh.yaml:2:36: error: mesh file 'bad.ply' of object 'rock' cannot be read (vertex 5 "
                               "is not finite), expected an OBJ, STL or PLY file with triangles");
  }
  fs::remove_all(dir);
}
