// A map's cells as the arm's obstacles: box merging and the shared policy.
#include <bcse/robot/collision_checker.hpp>
#include <bcse/robot/map_obstacles.hpp>

#include <gtest/gtest.h>

using namespace bcse;
using namespace bcse::robot;

namespace {

// 40 x 40 x 30 cells of 1 cm from (0.2, -0.2, 0): Free, with a solid block of
// occupied cells and an unknown slab.
VoxelGrid test_grid() {
  VoxelGrid g;
  g.lattice.origin = Vec3(0.2, -0.2, 0.0);
  g.lattice.voxel = 0.01;
  g.lattice.nx = 40, g.lattice.ny = 40, g.lattice.nz = 30;
  g.cells.assign(g.lattice.size(), Cell::Free);
  for (int z = 0; z < 10; ++z)
    for (int y = 10; y < 15; ++y)
      for (int x = 5; x < 12; ++x) g.cells[std::size_t(g.lattice.index(x, y, z))] = Cell::Occupied;
  for (int z = 0; z < 5; ++z)
    for (int y = 25; y < 40; ++y)
      for (int x = 20; x < 40; ++x) g.cells[std::size_t(g.lattice.index(x, y, z))] = Cell::Unknown;
  return g;
}

const CollisionObject* find(const MapObstacles& m, const std::string& name) {
  for (const auto& o : m.objects)
    if (o.name == name) return &o;
  return nullptr;
}

}  // namespace

TEST(MapObstacles, MergedBoxesCoverExactlyTheCells) {
  // A solid 7 x 5 x 10 block is one box; an L of two bars is two.
  std::vector<Vec3> block;
  for (int z = 0; z < 10; ++z)
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x < 7; ++x) block.push_back(Vec3(0.005 + 0.01 * x, 0.005 + 0.01 * y, 0.005 + 0.01 * z));
  const auto one = merge_voxels(CollisionShape::voxels(block, 0.01));
  ASSERT_EQ(one.size(), 1u);
  EXPECT_TRUE(one[0].shape.size.isApprox(Vec3(0.07, 0.05, 0.10)));
  EXPECT_TRUE(one[0].pose.translation().isApprox(Vec3(0.035, 0.025, 0.05)));

  std::vector<Vec3> ell;
  for (int x = 0; x < 6; ++x) ell.push_back(Vec3(0.01 * x, 0, 0));
  for (int y = 1; y < 4; ++y) ell.push_back(Vec3(0, 0.01 * y, 0));
  const auto two = merge_voxels(CollisionShape::voxels(ell, 0.01));
  ASSERT_EQ(two.size(), 2u);
  double volume = 0;
  for (const auto& b : two) volume += b.shape.size.prod();
  EXPECT_NEAR(volume, 9 * 1e-6, 1e-12);
}

TEST(MapObstacles, PolicyDecidesWhatBlocks) {
  const VoxelGrid g = test_grid();
  CollisionPolicy policy{g.lattice.box(), false};
  const MapObstacles m = map_obstacles(g, policy);
  EXPECT_EQ(m.occupied_cells, 7u * 5 * 10);
  EXPECT_EQ(m.unknown_cells, 20u * 15 * 5);
  ASSERT_NE(find(m, kOccupiedMapSpace), nullptr);
  ASSERT_NE(find(m, kUnknownMapSpace), nullptr);
  EXPECT_FALSE(m.unknown_blocks_arm);

  // Outside the workspace unknown is free; occupied still blocks.
  OrientedBox3 small;
  small.center = Vec3(0.3, -0.05, 0.1);
  small.extents = Vec3(0.2, 0.2, 0.2);
  const MapObstacles outside = map_obstacles(g, {small, true});
  EXPECT_EQ(outside.unknown_cells, 0u);
  EXPECT_EQ(outside.occupied_cells, m.occupied_cells);
  EXPECT_TRUE(outside.unknown_blocks_arm);

  // Where the arm has been, and inside an ignored box, nothing blocks.
  OrientedBox3 swept;
  swept.center = Vec3(0.2 + 0.30, -0.2 + 0.325, 0.025);  // x 20..39, y 25..39 (the whole slab)
  swept.extents = Vec3(0.2, 0.151, 0.1);
  OrientedBox3 held;
  held.center = Vec3(0.2 + 0.085, -0.2 + 0.125, 0.05);  // the block
  held.extents = Vec3(0.071, 0.051, 0.101);
  const MapObstacles carved = map_obstacles(g, policy, {{swept}, {held}});
  EXPECT_EQ(carved.unknown_cells, 0u);
  EXPECT_EQ(carved.occupied_cells, 0u);
  EXPECT_TRUE(carved.objects.empty());
  const MapObstacles half = map_obstacles(g, policy, {{held}, {}});
  EXPECT_EQ(half.occupied_cells, 0u);
  EXPECT_EQ(half.unknown_cells, m.unknown_cells);
}

TEST(MapObstacles, CellsComputedOnceGiveEveryIgnoreSetTheSameObjects) {
  // The planner's path: the map's blocking cells once per revision, then each
  // grasp's boxes between the fingers left out; cell for cell what the one-call
  // form gives, in the same order (the merged boxes depend on it).
  const VoxelGrid g = test_grid();
  const CollisionPolicy policy{g.lattice.box(), false};
  OrientedBox3 swept;
  swept.center = Vec3(0.45, 0.1, 0.02);
  swept.extents = Vec3(0.06, 0.04, 0.1);
  MapObstacleOptions base;
  base.known_free = {swept};
  const MapObstacleCells cells = map_obstacle_cells(g, policy, base);
  OrientedBox3 a, b;
  a.center = Vec3(0.28, -0.07, 0.05);  // a corner of the occupied block
  a.extents = Vec3(0.03, 0.02, 0.04);
  b.center = Vec3(0.5, 0.15, 0.02);  // inside the unknown slab, turned
  b.extents = Vec3(0.05, 0.03, 0.02);
  b.rotation = Eigen::AngleAxisd(0.6, Vec3::UnitZ()).toRotationMatrix();
  for (const std::vector<OrientedBox3>& ignore : {std::vector<OrientedBox3>{}, {a}, {b}, {a, b}}) {
    MapObstacleOptions o = base;
    o.ignore = ignore;
    const MapObstacles direct = map_obstacles(g, policy, o), cached = map_obstacles(cells, ignore);
    ASSERT_EQ(direct.objects.size(), cached.objects.size());
    EXPECT_EQ(direct.occupied_cells, cached.occupied_cells);
    EXPECT_EQ(direct.unknown_cells, cached.unknown_cells);
    for (std::size_t k = 0; k < direct.objects.size(); ++k) {
      EXPECT_EQ(direct.objects[k].name, cached.objects[k].name);
      EXPECT_EQ(direct.objects[k].shape.vertices, cached.objects[k].shape.vertices);
    }
  }
  // The boxes do leave cells out (else the comparison above proves little).
  EXPECT_LT(map_obstacles(cells, {a}).occupied_cells, map_obstacles(cells).occupied_cells);
  EXPECT_LT(map_obstacles(cells, {b}).unknown_cells, map_obstacles(cells).unknown_cells);
  EXPECT_LT(map_obstacles(cells).unknown_cells, 20u * 15 * 5);  // the swept box freed some
}

TEST(MapObstacles, CheckerSeesTheMergedCellsAndNamesMapSpace) {
  auto c = std::make_shared<CollisionChecker>(RobotModel::load(default_robot_urdf()));
  const JointVector q{0.0, -0.5, 1.3, -0.3, 1.5708, 0.0};
  const Pose T = c->model().fk_grasp(q);
  // Occupied cells around the grasp frame, wider than the open fingers: the
  // gripper collides with them.
  VoxelGrid g;
  g.lattice.voxel = 0.01;
  g.lattice.origin = T.translation() - Vec3(0.08, 0.08, 0.08);
  g.lattice.nx = g.lattice.ny = g.lattice.nz = 16;
  g.cells.assign(g.lattice.size(), Cell::Occupied);
  const MapObstacles m = map_obstacles(g, {g.lattice.box(), false});
  c->set_scene(m.objects);
  const auto r = c->check_configuration(q);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("occupied map space"), std::string::npos) << r.reason;
  // The same cells unknown: they block the gripper (an object of its own, so a
  // driver can let the arm's links through when the policy says so).
  std::fill(g.cells.begin(), g.cells.end(), Cell::Unknown);
  c->set_scene(map_obstacles(g, {g.lattice.box(), false}).objects);
  const auto u = c->check_configuration(q);
  ASSERT_FALSE(u.ok);
  EXPECT_NE(u.reason.find("unknown map space"), std::string::npos) << u.reason;
  EXPECT_EQ(u.reason.find("link"), std::string::npos) << "the gripper, not an arm link: " << u.reason;
}

// Objects rest on supports: unknown space above observed free space holds
// nothing, unknown space under an observed surface or with nothing observed
// below it may, and a resting object's overhang reaches sideways.
TEST(MapObstacles, UnknownHoldsSomethingOnlyWhereAnObjectCouldRest) {
  VoxelGrid g;
  g.lattice.voxel = 0.01;
  g.lattice.nx = 20, g.lattice.ny = 5, g.lattice.nz = 10;
  g.cells.assign(g.lattice.size(), Cell::Unknown);
  const auto set = [&](int x, int z, Cell c) {
    for (int y = 0; y < g.lattice.ny; ++y) g.cells[std::size_t(g.lattice.index(x, y, z))] = c;
  };
  const auto rest = [&](const std::vector<char>& r, int x, int z) { return r[std::size_t(g.lattice.index(x, 2, z))]; };
  // Columns 0-9: free from z 0 to 4, unknown above (the room over a table a low camera did not see).
  for (int x = 0; x < 10; ++x)
    for (int z = 0; z < 5; ++z) set(x, z, Cell::Free);
  // Column 5: a surface at z 3 (a box top): unknown above it again rests on it.
  set(5, 3, Cell::Occupied);
  // Columns 10-19: never observed (a shadow down to the floor).
  const std::vector<char> r0 = resting_unknown(g, 0.0);
  EXPECT_FALSE(rest(r0, 2, 7));   // over observed free space
  EXPECT_FALSE(rest(r0, 5, 6));   // over the free space above the surface
  EXPECT_FALSE(rest(r0, 5, 3));   // the surface itself is not unknown
  EXPECT_FALSE(rest(r0, 5, 4));   // observed free above the surface
  EXPECT_TRUE(rest(r0, 12, 0));   // the shadow, from the floor up
  EXPECT_TRUE(rest(r0, 12, 9));
  EXPECT_FALSE(rest(r0, 9, 9));
  // Column 6: free at z 0-4, then a shelf board at z 6 with unknown between: that
  // unknown cell (z 5) is over free space, the ones over the board rest on it.
  set(6, 6, Cell::Occupied);
  set(6, 5, Cell::Unknown);
  const std::vector<char> r1 = resting_unknown(g, 0.0);
  EXPECT_FALSE(rest(r1, 6, 5));
  EXPECT_TRUE(rest(r1, 6, 7));
  // A 3 cm overhang: columns 7-9 (within 3 cells of column 10) block, 6 over its board too, 2 does not.
  const std::vector<char> r3 = resting_unknown(g, 0.03);
  EXPECT_TRUE(rest(r3, 7, 8));
  EXPECT_TRUE(rest(r3, 9, 8));
  EXPECT_FALSE(rest(r3, 2, 8));
  EXPECT_FALSE(rest(r3, 7, 2));  // observed free stays free
  // The driver's obstacles leave the unsupported unknown out.
  CollisionPolicy policy{g.lattice.box(), false};
  MapObstacleOptions all, supported;
  supported.rest_overhang = 0.0;
  const auto a = map_obstacles(g, policy, all), s = map_obstacles(g, policy, supported);
  EXPECT_GT(a.unknown_cells, s.unknown_cells);
  std::size_t expected = 0;
  for (char c : r1) expected += c ? 1 : 0;
  EXPECT_EQ(s.unknown_cells, expected);
}
