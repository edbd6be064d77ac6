#include "scene_conversion.hpp"

#include <gtest/gtest.h>

using namespace bcse;
using namespace bcse::robot_sim;

TEST(RobotSimSceneConversion, TubeBecomesFloorAndWallWithRoomInside) {
  world::Primitive tube;
  tube.kind = world::PrimitiveKind::Tube;
  tube.radius = 0.04;
  tube.height = 0.09;
  tube.thickness = 0.006;
  const auto shapes = to_shapes(tube, "cup", true);
  ASSERT_EQ(shapes.size(), 17u);
  // Floor at the bottom, slabs on the ring: nothing occupies the centre above the floor.
  EXPECT_NEAR(shapes[0].pose.translation().z(), -0.045 + 0.003, 1e-12);
  for (size_t i = 1; i < shapes.size(); ++i) {
    EXPECT_NEAR(shapes[i].pose.translation().head<2>().norm(), 0.037, 1e-9);
    EXPECT_EQ(shapes[i].shape.type, robot::CollisionShape::Type::Box);
  }
}

TEST(RobotSimSceneConversion, CapsuleLengthExcludesTheCaps) {
  world::Primitive c;
  c.kind = world::PrimitiveKind::Capsule;
  c.radius = 0.01;
  c.height = 0.1;
  const auto s = to_shapes(c, "c", true);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].shape.length, 0.08, 1e-12);
}
