#include "spherical.hpp"

#include "../../../tests/support/grid_map.hpp"

#include <bcse/roles/robot_driver.hpp>
#include <gtest/gtest.h>

using namespace bcse;
using bcse::testing::GridMap;
using bcse::views::look_at;

namespace {

// A driver double that only answers reachability: reachable iff the camera is at
// y >= 0 (one side of the table), counting the checks it is asked for.
struct HalfReach : RobotDriver {
  int checks = 0;
  std::vector<EpisodeSpec> episodes(const std::string&, Context&) override { return {}; }
  Video history(Context&) override { return {}; }
  RgbdFrame observe(Context&) override { return {}; }
  std::optional<JointVector> reach_camera(const Pose& T, const Map*, Context&) override {
    ++checks;
    if (T.translation().y() < 0) return std::nullopt;
    return JointVector(6, 0.0);
  }
  MotionResult move_camera(const Pose&, const Map*, Context&) override { return {}; }
  MotionResult move_joints(const std::vector<JointVector>&, const Map*, Context&) override { return {}; }
  GraspResult grasp(const Grasp&, const Map*, Context&) override { return {}; }
  JointVector joints(Context&) override { return {}; }
};

struct Ctx : Context {
  RobotDriver* driver = nullptr;
  std::string name = "views";
  const std::string& instance_name() const override { return name; }
  std::uint64_t seed() const override { return 1; }
  void log(LogLevel, std::string_view) const override {}
  std::filesystem::path output_dir() const override { return "."; }
  const GroundTruth* ground_truth() override { return nullptr; }
  RobotDriver* robot() override { return driver; }
};

}  // namespace

TEST(LookAt, OpticalAxisAtTheTargetImageUpTowardsZ) {
  const Vec3 eye(0.4, -0.2, 0.5), target(0.5, 0.1, 0.05);
  const Pose T = look_at(eye, target);
  EXPECT_TRUE(T.linear().isUnitary(1e-12));
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
  EXPECT_LT((T.linear().col(2) - (target - eye).normalized()).norm(), 1e-12);
  EXPECT_LT(T.linear().col(1).z(), 0.0);  // image y (down) points down in the world
  EXPECT_TRUE(look_at(Vec3(0, 0, 1), Vec3(0, 0, 0)).linear().isUnitary(1e-12));  // straight down
}

TEST(TargetSphere, SixteenViewsOfBreyerEtAl) {
  OrientedBox3 box;
  box.center = Vec3(0.5, 0.0, 0.06);
  box.extents = Vec3(0.05, 0.05, 0.12);
  const auto v = views::TargetSphere::candidates(box);
  ASSERT_EQ(v.size(), 16u);
  int at15 = 0, at30 = 0;
  for (const Pose& T : v) {
    const Vec3 r = T.translation() - box.center;
    EXPECT_NEAR(r.norm(), 0.5 * 0.12 + 0.3, 1e-12);
    const double theta = std::acos(r.z() / r.norm()) * 180 / M_PI;
    (std::abs(theta - 15) < 1e-9 ? at15 : at30) += 1;
    EXPECT_LT((T.linear().col(2) + r.normalized()).norm(), 1e-12);  // looks at the centre
  }
  EXPECT_EQ(at15, 8);
  EXPECT_EQ(at30, 8);
}

TEST(BeliefRegions, HeaviestBlockFirstAtItsMassCentroid) {
  const VoxelGrid g = GridMap::make(Vec3(0, 0, 0), 0.01, 30, 10, 5, Cell::Unknown);
  auto cells = admissible_cells(g, 0.0);
  std::vector<double> w(cells.size(), 1e-6);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Vec3 p = g.lattice.center(cells[i]);
    if (p.x() > 0.24 && p.x() < 0.26) w[i] = 1.0;  // the heavy slice x in (0.24, 0.26)
  }
  const Belief b = make_belief(g.lattice, cells, w, {});
  const auto r = views::belief_regions(b, 0.06, 2);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0].x(), 0.25, 0.01);
  EXPECT_GE((r[1] - r[0]).norm(), 0.06);
}

// A flat belief (no event prior) over a 0.6 x 0.6 m unknown slab: every block
// weighs the same, and block order used to put the first region in the corner
// nearest the origin (0.03, 0.03), where views look at the slab's rim. The
// neighbourhood mass and the tie rule put it in the middle.
TEST(BeliefRegions, AFlatBeliefIsLookedAtInTheMiddleOfItsVolumeNotAtACorner) {
  const VoxelGrid g = GridMap::make(Vec3(0, 0, 0), 0.01, 60, 60, 12, Cell::Unknown);
  const auto cells = admissible_cells(g, 0.0);
  const Belief b = make_belief(g.lattice, cells, std::vector<double>(cells.size(), 1.0), {});
  const auto r = views::belief_regions(b, 0.06, 3);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_LT(Eigen::Vector2d(r[0].x() - 0.3, r[0].y() - 0.3).norm(), 0.07) << r[0].transpose();
  for (const Vec3& c : r) EXPECT_GT(std::min(c.x(), c.y()), 0.12) << "a region on the slab's rim: " << c.transpose();
}

TEST(Feasibility, KeepsReachableViewsOutsideBlockedCellsWithinTheCheckBudget) {
  // Workspace: a 0.4 m cube of unknown space in front of the base.
  VoxelGrid g = GridMap::make(Vec3(0.2, -0.2, 0), 0.01, 40, 40, 40, Cell::Unknown);
  GridMap map(g);
  HalfReach robot;
  Ctx ctx;
  ctx.driver = &robot;
  std::vector<Pose> c;
  for (double y : {-0.5, 0.5, 0.55, 0.6}) c.push_back(look_at(Vec3(0.3, y, 0.5), Vec3(0.4, 0, 0)));
  c.push_back(look_at(Vec3(0.4, 0.0, 0.2), Vec3(0.4, 0, 0)));  // inside unknown space: blocked, never asked
  c.push_back(look_at(Vec3(3.0, 0.0, 0.5), Vec3(0.4, 0, 0)));  // out of reach, never asked
  views::Feasibility f;
  f.max_views = 10;
  auto v = views::keep_feasible(c, map, f, ctx, "test");
  EXPECT_EQ(v.size(), 3u);
  EXPECT_EQ(robot.checks, 4);
  for (const auto& x : v) EXPECT_EQ(x.joints.size(), 6u);
  f.max_checks = 2;
  robot.checks = 0;
  EXPECT_EQ(views::keep_feasible(c, map, f, ctx, "test").size(), 1u);
  EXPECT_EQ(robot.checks, 2);
  Ctx none;
  EXPECT_THROW(views::keep_feasible(c, map, f, none, "test"), std::runtime_error);
}

TEST(BeliefGuided, CandidatesLookAtTheHeaviestRegionFirst) {
  const VoxelGrid g = GridMap::make(Vec3(0.3, -0.2, 0), 0.01, 30, 30, 10, Cell::Unknown);
  auto cells = admissible_cells(g, 0.0);
  std::vector<double> w(cells.size(), 1e-6);
  const Vec3 mu(0.45, 0.05, 0.03);
  for (std::size_t i = 0; i < cells.size(); ++i)
    w[i] += std::exp(-0.5 * (g.lattice.center(cells[i]) - mu).squaredNorm() / (0.02 * 0.02));
  const Belief b = make_belief(g.lattice, cells, w, {});
  views::BeliefGuided gen;
  const auto c = gen.candidates(b);
  ASSERT_FALSE(c.empty());
  // The first candidate's optical axis passes within a region block of the mean.
  const Pose& T = c.front();
  const Vec3 z = T.linear().col(2), o = T.translation();
  const double t = (mu - o).dot(z);
  EXPECT_LT((o + t * z - mu).norm(), 0.03);
  EXPECT_NEAR((o + t * z - o).norm(), 0.4, 0.05);
}

TEST(BeliefGuided, ReachableViewsWithAClearLineOfSightComeFirst) {
  // Free space, one small unknown blob (one region) and a 0.1 m high observed wall
  // between it and the base: low views from the base's side see the wall.
  VoxelGrid g = GridMap::make(Vec3(0.0, -0.5, 0), 0.01, 100, 100, 60, Cell::Free);
  for (int z = 0; z < 10; ++z)
    for (int y = 30; y < 70; ++y) g.cells[std::size_t(g.lattice.index(45, y, z))] = Cell::Occupied;
  for (int z = 0; z < 4; ++z)
    for (int y = 50; y < 54; ++y)
      for (int x = 48; x < 52; ++x) g.cells[std::size_t(g.lattice.index(x, y, z))] = Cell::Unknown;
  GridMap map(g);
  const auto cells = admissible_cells(g, 0.0);
  const Belief b = make_belief(g.lattice, cells, std::vector<double>(cells.size(), 1.0), {});
  const auto regions = views::belief_regions(b, 0.06, 3);
  ASSERT_EQ(regions.size(), 1u);
  const Vec3 c = regions.front();
  views::BeliefGuided gen;
  const auto plain = gen.candidates(b), sorted = gen.candidates(b, &map);
  ASSERT_EQ(plain.size(), sorted.size());
  auto tier = [&](const Pose& T) {
    const Vec3 o = T.translation(), axis = c - o;
    const bool outward = std::hypot(axis.x(), axis.y()) < 0.5 * axis.norm() ||
                         Eigen::Vector2d(axis.x(), axis.y()).normalized().dot(Eigen::Vector2d(o.x(), o.y()).normalized()) > 0.3;
    const bool blocked = map.cast(o, axis, axis.norm() - 0.03).hit.has_value();
    return (outward ? 0 : 2) + (blocked ? 1 : 0);
  };
  // Without the map the first view is the low one facing the base, across the wall.
  EXPECT_EQ(tier(plain.front()), 1);
  int last = 0;
  std::array<int, 4> count{};
  for (const Pose& T : sorted) {
    const int t = tier(T);
    EXPECT_GE(t, last) << "tiers out of order";
    last = t;
    ++count[std::size_t(t)];
  }
  for (int n : count) EXPECT_GT(n, 0);  // the scene has views of every tier
}
