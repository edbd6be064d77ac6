// grasp_generator.antipodal in the simulated world: the sim driver and the TSDF
// backend are loaded as the shipped modules; the test plays the reasoner (p* is
// the target's visible pixel nearest its mask's middle, lifted with depth) and
// the program (plan -> grasp, refine -> move, observe, integrate, regenerate).
#include "search_map_clearance.hpp"
#include "test_episode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <unistd.h>

using namespace bcse;
namespace fs = std::filesystem;

namespace {

using namespace bcse::grasp::testing_support;

bool is_target(const std::string& target, const std::string& grasped) {
  if (grasped.empty()) return false;
  if (target.find('.') == std::string::npos) return grasped.substr(0, grasped.find('.')) == target;
  return grasped == target;
}

void lifts_in_nine_of_ten(const std::string& scene) {
  int lifted = 0;
  std::string log;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Episode e(scene, seed);
    const std::string target = e.driver.ground_truth()->target();
    const Outcome o = e.run();
    EXPECT_TRUE(o.collided.empty()) << scene << " seed " << seed << ": " << o.collided;
    if (o.lifted && is_target(target, o.grasped)) ++lifted;
    log += "seed " + std::to_string(seed) + ": " + (o.grasped.empty() ? "-" : o.grasped) + " (" + o.reason + ")\n";
  }
  EXPECT_GE(lifted, 9) << scene << "\n" << log;
}

}  // namespace

TEST(Antipodal, LiftsACylinder) { lifts_in_nine_of_ten("single_cylinder.yaml"); }

TEST(Antipodal, LiftsABox) { lifts_in_nine_of_ten("single_box.yaml"); }
TEST(Antipodal, LiftsASphere) { lifts_in_nine_of_ten("single_sphere.yaml"); }

// The mug by its handle: p* lies on the handle's bar, and the body's wall
// within r = 3 cm of it counts as target surface; candidates are ranked by how
// near p* the surface each finger meets lies, so the pinch across the bar wins
// over closings from the bar to the wall (which lift the body).
// BCSE_GRASP_TEST_OUT=<dir> writes the grasps_<n>.png pictures of the last trial there.
TEST(Antipodal, LiftsAMugByItsHandle) { lifts_in_nine_of_ten("single_mug.yaml"); }
TEST(Antipodal, LiftsThePearMesh) { lifts_in_nine_of_ten("single_pear.yaml"); }

TEST(Antipodal, FlowerByItsStemIsLiftedOrAbstainedNeverClosedOnAir) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Episode e("single_flower.yaml", seed);
    const Outcome o = e.run();
    EXPECT_TRUE(o.abstained || (o.lifted && o.grasped == "flower.stem"))
        << "seed " << seed << ": grasped '" << o.grasped << "': " << o.reason;
    if (o.abstained) {
      EXPECT_NE(o.reason.find("abstain: "), std::string::npos) << o.reason;
    }
    EXPECT_EQ(o.reason.find("closed on air"), std::string::npos) << o.reason;
  }
}

TEST(Antipodal, ClutterNeverCollidesWithOrGraspsANeighbour) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Episode e("clutter.yaml", seed);
    const Outcome o = e.run();
    EXPECT_TRUE(o.collided.empty()) << "seed " << seed << ": " << o.collided;
    EXPECT_TRUE(o.grasped.empty() || o.grasped == "can") << "seed " << seed << ": grasped " << o.grasped;
    EXPECT_TRUE(o.lifted || o.abstained) << "seed " << seed << ": " << o.reason;
  }
}

TEST(Antipodal, TargetSeenFromOneSideAsksForARefinementView) {
  Episode e("single_cylinder.yaml", 1);
  WithRobot ctx(e.grasp_h.context(), &e.driver);
  const GraspProposal p = e.grasps.generate({*e.map, e.p_star, nullptr, &e.frame, true}, ctx);
  ASSERT_TRUE(p.refine.has_value()) << p.reason;
  EXPECT_FALSE(p.plan.has_value());
  EXPECT_NE(p.reason.find("refinement view requested"), std::string::npos) << p.reason;
  // The view looks at p* and the arm reaches it.
  const Vec3 to_target = (e.p_star - p.refine->T_base_camera.translation()).normalized();
  EXPECT_GT(to_target.dot(p.refine->T_base_camera.linear().col(2)), 0.999);
  EXPECT_FALSE(p.refine->joints.empty());
  // Without budget left it plans or abstains, never asks.
  Episode f("single_cylinder.yaml", 1);
  WithRobot ctx2(f.grasp_h.context(), &f.driver);
  const GraspProposal q = f.grasps.generate({*f.map, f.p_star, nullptr, &f.frame, false}, ctx2);
  EXPECT_FALSE(q.refine.has_value());
}

TEST(Antipodal, FullyUnknownTargetAbstainsWithAReason) {
  Episode e("single_box.yaml", 1);
  RgbdFrame blind = e.frame;
  std::fill(blind.depth.data.begin(), blind.depth.data.end(), 0.f);
  const auto map = e.mapping.create(blind, nullptr, e.mapping_h.context());
  WithRobot ctx(e.grasp_h.context(), &e.driver);
  const GraspProposal p = e.grasps.generate({*map, e.p_star, nullptr, &blind, true}, ctx);
  EXPECT_FALSE(p.plan.has_value());
  EXPECT_FALSE(p.refine.has_value());
  EXPECT_TRUE(p.grasps.empty());
  EXPECT_EQ(p.reason, "abstain: no observed surface within 30 mm of p* (the target is unobserved)");
}

// Surface observed around p* but none within r of it (a handle whose depth the
// sensor lost at its edges): a closer view is asked for while the budget
// allows, then abstention; never a grasp.
TEST(Antipodal, NoSurfaceAtAnObservedPointAsksForARefinementViewThenAbstains) {
  Episode e("single_cylinder.yaml", 1);
  WithRobot ctx(e.grasp_h.context(), &e.driver);
  const Vec3 above = e.p_star + Vec3(0, 0, 0.1);  // in free space over the can
  const GraspProposal p = e.grasps.generate({*e.map, above, nullptr, &e.frame, true}, ctx);
  EXPECT_TRUE(e.grasps.last_sample().target.empty());
  EXPECT_GE(e.grasps.last_sample().cloud.size(), 10u);
  ASSERT_TRUE(p.refine.has_value()) << p.reason;
  EXPECT_FALSE(p.plan.has_value());
  EXPECT_EQ(p.reason.rfind("refinement view requested: no observed target surface within 30 mm of p*", 0), 0u) << p.reason;
  const GraspProposal q = e.grasps.generate({*e.map, above, nullptr, &e.frame, false}, ctx);
  EXPECT_FALSE(q.refine.has_value());
  EXPECT_FALSE(q.plan.has_value());
  EXPECT_EQ(q.reason, "abstain: no observed surface within 30 mm of p* (the target is unobserved); view budget spent");
}

TEST(Antipodal, CandidatesAreDeterministicForASeed) {
  const auto sample_of = [](std::uint64_t seed) {
    Episode e("single_box.yaml", 1);  // same scene and render noise
    auto h = bcse::testing::StageHarness::of<grasp::Antipodal>({}, seed);
    auto& g = dynamic_cast<grasp::Antipodal&>(h.stage());
    WithRobot ctx(h.context(), nullptr);
    const GraspProposal p = g.generate({*e.map, e.p_star, nullptr, &e.frame, false}, ctx);
    return std::make_pair(p, g.last_sample());
  };
  const auto [pa, a] = sample_of(7);
  const auto [pb, b] = sample_of(7);
  ASSERT_FALSE(a.target.empty());
  EXPECT_GT(a.seeds, 0);
  EXPECT_EQ(a.cloud, b.cloud);
  EXPECT_EQ(a.target, b.target);
  EXPECT_EQ(a.seeds, b.seeds);
  EXPECT_EQ(a.pairs, b.pairs);
  EXPECT_EQ(a.one_sided, b.one_sided);
  EXPECT_EQ(a.rejected_collision, b.rejected_collision);
  EXPECT_EQ(a.blocked_by, b.blocked_by);
  EXPECT_EQ(pa.reason, pb.reason);
  ASSERT_EQ(pa.grasps.size(), pb.grasps.size());
  for (std::size_t i = 0; i < pa.grasps.size(); ++i) {
    EXPECT_TRUE(pa.grasps[i].T_base_grasp.matrix() == pb.grasps[i].T_base_grasp.matrix()) << i;
    EXPECT_EQ(pa.grasps[i].score, pb.grasps[i].score);
  }
}

TEST(Antipodal, BoxAssociationTakesTheTargetSurfaceInsideTheBox) {
  Episode e("clutter.yaml", 2);
  const OrientedBox3 box = e.driver.ground_truth()->target_box();
  WithRobot ctx(e.grasp_h.context(), &e.driver);
  const GraspProposal p = e.grasps.generate({*e.map, e.p_star, &box, &e.frame, false}, ctx);
  const auto& target = e.grasps.last_sample().target;
  ASSERT_GT(target.size(), 50u) << p.reason;
  for (const Vec3& q : target) EXPECT_TRUE(box.contains(q)) << q.transpose();
  // Grasps, when there are any, stay on the boxed object.
  OrientedBox3 grown = box;
  grown.extents.array() += 0.02;
  for (const Grasp& g : p.grasps) EXPECT_TRUE(grown.contains(g.T_base_grasp.translation()));
}

TEST(Antipodal, WritesTheEpisodePicture) {
  Episode e("single_box.yaml", 1);
  const fs::path out = fs::temp_directory_path() / ("bcse-antipodal-picture-" + std::to_string(getpid()));
  fs::remove_all(out);
  WithRobot ctx(e.grasp_h.context(), &e.driver, out);
  e.grasps.generate({*e.map, e.p_star, nullptr, &e.frame, false}, ctx);
  EXPECT_TRUE(fs::exists(out / "grasps_1.png"));
  EXPECT_GT(fs::file_size(out / "grasps_1.png"), 1000u);
  fs::remove_all(out);
}

// The search map as the driver plans against it: a blocking cell is a full
// voxel cube, and a box nearer to it than the padding is blocked.
TEST(SearchMapClearance, ACellCubeBlocksWithinThePaddingUnlessBetweenTheFingers) {
  grasp::SearchMapClearance m;
  m.lattice.origin = Vec3::Zero();
  m.lattice.voxel = 0.01;
  m.lattice.nx = m.lattice.ny = m.lattice.nz = 20;
  m.blocking.assign(m.lattice.size(), 0);
  m.blocking[std::size_t(m.lattice.index(10, 10, 10))] = 1;  // cube [0.10, 0.11]^3
  m.padding = 0.005;
  for (const bool indexed : {false, true}) {  // every cell visited, then the rows' index
    SCOPED_TRACE(indexed ? "rows indexed" : "every cell");
    if (indexed) m.index_rows();
    OrientedBox3 b;
    b.extents = Vec3::Constant(0.01);
    b.center = Vec3(0.105, 0.105, 0.11 + 0.005 + 0.004);  // 4 mm above the cube's top face
    EXPECT_TRUE(m.box_blocked(b, nullptr));
    b.center.z() = 0.11 + 0.005 + 0.006;  // 6 mm above: clear of the 5 mm padding
    EXPECT_FALSE(m.box_blocked(b, nullptr));
    b.center.z() = 0.105;  // inside the cube, but the cell's centre is in the ignored region
    OrientedBox3 ignore;
    ignore.center = m.lattice.center(10, 10, 10);
    ignore.extents = Vec3::Constant(0.002);
    EXPECT_FALSE(m.box_blocked(b, &ignore));
    EXPECT_TRUE(m.box_blocked(b, nullptr));
    // A box turned 45 deg about z, its vertical edge facing the cube's face: 3 mm
    // off, blocked; 9 mm off, clear (growing the box by the padding errs on
    // refusing only near its edges and corners).
    b.rotation = Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitZ()).toRotationMatrix();
    const double edge = 0.005 * std::sqrt(2.0);  // centre to edge
    b.center = Vec3(0.11 + edge + 0.003, 0.105, 0.105);
    EXPECT_TRUE(m.box_blocked(b, nullptr));
    b.center.x() = 0.11 + edge + 0.009;
    EXPECT_FALSE(m.box_blocked(b, nullptr));
  }
}

namespace {

// The sim driver, except that check_grasp refuses one wrist orientation: the
// gripper frame of the first grasp it is asked about (a cabinet board beside
// the camera, say). Every other call goes to the sim driver.
struct RefusesOneWrist : RobotDriver {
  RobotDriver& sim;
  std::optional<Mat3> refused;
  std::vector<Grasp> asked;
  explicit RefusesOneWrist(RobotDriver& d) : sim(d) {}
  std::vector<EpisodeSpec> episodes(const std::string& s, Context& c) override { return sim.episodes(s, c); }
  Video history(Context& c) override { return sim.history(c); }
  RgbdFrame observe(Context& c) override { return sim.observe(c); }
  std::optional<JointVector> reach_camera(const Pose& T, const Map* m, Context& c) override {
    return sim.reach_camera(T, m, c);
  }
  MotionResult move_camera(const Pose& T, const Map* m, Context& c) override { return sim.move_camera(T, m, c); }
  MotionResult move_joints(const std::vector<JointVector>& p, const Map* m, Context& c) override {
    return sim.move_joints(p, m, c);
  }
  GraspResult grasp(const Grasp& g, const Map* m, Context& c) override { return sim.grasp(g, m, c); }
  JointVector joints(Context& c) override { return sim.joints(c); }
  const GroundTruth* ground_truth() const override { return sim.ground_truth(); }
  MotionResult check_grasp(const Grasp& g, const Map* m, Context& c) override {
    asked.push_back(g);
    if (!refused) refused = g.T_base_grasp.linear();
    if (g.T_base_grasp.linear().isApprox(*refused, 1e-9)) return {false, "link6 collides with a board (test)"};
    return sim.check_grasp(g, m, c);
  }
};

}  // namespace

// A parallel-jaw grasp turned a half turn about its approach closes on the same
// contacts with the wrist on the other side; the sampler keeps one of the two,
// so the generator checks the other when the ranked one is refused, before the
// next ranked grasp.
TEST(Antipodal, ARefusedGraspIsTriedWithItsWristTurnedAHalfTurn) {
  Episode e("single_cylinder.yaml", 1);
  {  // the refinement views the generator asks for, as the program takes them
    WithRobot sim(e.grasp_h.context(), &e.driver);
    for (int k = 0; k < 2; ++k) {
      const GraspProposal r = e.grasps.generate({*e.map, e.p_star, nullptr, &e.frame, true}, sim);
      if (!r.refine) break;
      ASSERT_TRUE(e.driver.move_camera(r.refine->T_base_camera, e.map.get(), e.driver_h.context()).ok);
      e.frame = e.driver.observe(e.driver_h.context());
      e.mapping.integrate(*e.map, e.frame, nullptr, e.mapping_h.context());
    }
  }
  RefusesOneWrist driver(e.driver);
  WithRobot ctx(e.grasp_h.context(), &driver);
  const GraspProposal p = e.grasps.generate({*e.map, e.p_star, nullptr, &e.frame, false}, ctx);
  ASSERT_TRUE(p.plan.has_value()) << p.reason;
  ASSERT_GE(driver.asked.size(), 2u);
  const Grasp& first = p.grasps.front();
  EXPECT_TRUE(driver.asked[0].T_base_grasp.isApprox(first.T_base_grasp, 1e-12));
  // The second check and the plan: the first grasp's twin, same centre and closing line.
  const Mat3 R = first.T_base_grasp.linear(), T = p.plan->T_base_grasp.linear();
  EXPECT_TRUE(p.plan->T_base_grasp.isApprox(driver.asked[1].T_base_grasp, 1e-12));
  EXPECT_LT((p.plan->T_base_grasp.translation() - first.T_base_grasp.translation()).norm(), 1e-12);
  EXPECT_NEAR(T.col(2).dot(R.col(2)), 1.0, 1e-12);   // the same approach
  EXPECT_NEAR(T.col(1).dot(R.col(1)), -1.0, 1e-12);  // the closing axis reversed: the fingers swap
  EXPECT_NEAR(T.col(0).dot(R.col(0)), -1.0, 1e-12);  // the wrist on the other side
  EXPECT_EQ(p.plan->width, first.width);
}
