// Bullet world of a scene: things fall and rest where physics says.
#include <bcse/world/physics.hpp>
#include <bcse/world/world.hpp>

#include <gtest/gtest.h>

using namespace bcse::world;
using bcse::Vec3;

namespace {

Scene scene_of(const std::string& objects, const std::string& occluders = "") {
  return parse_scene((occluders.empty() ? "" : "occluders:\n" + occluders) + "objects:\n" + objects, "inline.yaml", ".");
}

}  // namespace

TEST(Physics, DroppedBoxComesToRestOnTheTable) {
  const Scene s = scene_of("  - {name: block, type: box, size: [0.05, 0.05, 0.05], position: [0.5, 0.0, 0.2]}\n");
  PhysicsWorld w(s);
  const int b = s.find("block");
  w.step(0.1);
  EXPECT_LT(w.pose(b).translation().z(), 0.2);  // it is falling
  w.settle(3.0);
  EXPECT_TRUE(w.at_rest());
  EXPECT_NEAR(w.pose(b).translation().z(), 0.025, 0.003);
  EXPECT_NEAR(w.pose(b).translation().x(), 0.5, 0.005);
  EXPECT_GT(w.pose(b).linear()(2, 2), 0.999);
}

TEST(Physics, RestingPositionIsFoundWithoutZ) {
  const Scene s = scene_of("  - {name: can, type: cylinder, radius: 0.03, height: 0.1, position: [0.5, 0.1]}\n");
  World w(s);
  EXPECT_NEAR(w.pose(s.find("can")).translation().z(), 0.05, 0.003);
}

TEST(Physics, BallInsideABasketStaysInside) {
  const Scene s = scene_of("  - {name: ball, type: sphere, radius: 0.03, position: [0.6, 0.0, 0.15]}\n",
                           "  - {name: basket, type: basket, size: [0.15, 0.15, 0.1], thickness: 0.008, position: [0.6, 0.0]}\n");
  World w(s);
  const Vec3 p = w.pose(s.find("ball")).translation();
  EXPECT_NEAR(p.z(), 0.008 + 0.03, 0.004);  // on the basket floor
  EXPECT_NEAR(p.x(), 0.6, 0.07);
}

TEST(Physics, RayTestsReportBodiesAndBothFaces) {
  const Scene s = scene_of("  - {name: block, type: box, size: [0.05, 0.05, 0.05], position: [0.5, 0.0, 0.025]}\n");
  PhysicsWorld w(s);
  const auto hit = w.ray_test(Vec3(0.5, 0, 1), Vec3(0.5, 0, -1));
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->body, s.find("block"));
  EXPECT_NEAR(hit->point.z(), 0.05, 2.5e-3);  // Bullet convex ray casts are accurate to about the margin
  const auto all = w.ray_test_all(Vec3(0.5, 0, 1), Vec3(0.5, 0, -0.1));
  ASSERT_GE(all.size(), 3u);  // block top, block bottom, table top
  EXPECT_GT(all[0].normal.z(), 0.5);
  w.hold(s.find("block"));
  EXPECT_EQ(w.ray_test(Vec3(0.5, 0, 1), Vec3(0.5, 0, -1))->body, 0);  // held bodies are not in the world
}

// Containment the scene check allows is physically sound: nothing written inside a
// basket, under a turned-over cup or on a shelf board is pushed out while settling.
TEST(Physics, AllowedContainmentSettlesInPlace) {
  const Scene s = load_scene(BCSE_WORLD_TEST_DIR "/scenes/good/containment.yaml");
  World w(s);
  for (std::size_t i = 0; i < s.bodies.size(); ++i)
    EXPECT_LT((w.pose(static_cast<int>(i)).translation() - s.bodies[i].pose.translation()).norm(), 0.01)
        << s.bodies[i].name << " moved while the scene settled";
}

// Bodies at rest sleep (Bullet's deactivation): their poses stay exactly as they are, so the
// renderer does not trace them again for micrometre solver jitter.
TEST(Physics, RestingBodiesSleepAndKeepTheirPosesExactly) {
  const Scene s = scene_of("  - {name: block, type: box, size: [0.05, 0.05, 0.05], position: [0.5, 0.0, 0.03]}\n"
                           "  - {name: can, type: cylinder, radius: 0.03, height: 0.1, position: [0.5, 0.15, 0.055]}\n");
  PhysicsWorld w(s);
  w.settle(3.0);
  w.step(0.05);
  const int block = s.find("block"), can = s.find("can");
  EXPECT_TRUE(w.asleep(block));
  EXPECT_TRUE(w.asleep(can));
  const bcse::Pose a = w.pose(block), b = w.pose(can);
  w.step(1.0);
  EXPECT_EQ(w.pose(block).matrix(), a.matrix());
  EXPECT_EQ(w.pose(can).matrix(), b.matrix());
  EXPECT_NEAR(a.translation().z(), 0.025, 0.003);  // asleep where it came to rest
}

// A sleeping body wakes when what it rests on is taken away, and falls.
TEST(Physics, ASleepingBodyFallsWhenItsSupportIsHeld) {
  const Scene s = scene_of("  - {name: low, type: box, size: [0.06, 0.06, 0.05], position: [0.5, 0.0, 0.025]}\n"
                           "  - {name: top, type: box, size: [0.04, 0.04, 0.04], position: [0.5, 0.0, 0.071]}\n");
  PhysicsWorld w(s);
  w.settle(3.0);
  w.step(0.05);
  const int low = s.find("low"), top = s.find("top");
  ASSERT_TRUE(w.asleep(top));
  EXPECT_NEAR(w.pose(top).translation().z(), 0.07, 0.003);  // on the lower box
  w.hold(low);
  w.settle(3.0);
  EXPECT_FALSE(w.held(top));
  EXPECT_NEAR(w.pose(top).translation().z(), 0.02, 0.003);  // on the table
}

// Released on a sleeping body, an object does not pass through it (Bullet wakes the island).
TEST(Physics, AnObjectPutDownOnASleepingBodyRestsOnIt) {
  const Scene s = scene_of("  - {name: low, type: box, size: [0.08, 0.08, 0.05], position: [0.5, 0.0, 0.025]}\n"
                           "  - {name: top, type: box, size: [0.04, 0.04, 0.04], position: [0.3, 0.0, 0.02]}\n");
  PhysicsWorld w(s);
  w.settle(3.0);
  w.step(0.05);
  const int low = s.find("low"), top = s.find("top");
  ASSERT_TRUE(w.asleep(low));
  w.hold(top);
  bcse::Pose P = w.pose(top);
  P.translation() = Vec3(0.51, 0.0, 0.075);
  w.release(top, P);
  w.settle(3.0);
  EXPECT_NEAR(w.pose(top).translation().z(), 0.07, 0.003);
  EXPECT_NEAR(w.pose(low).translation().z(), 0.025, 0.003);
}
