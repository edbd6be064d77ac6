// Incremental rendering (RenderOptions::incremental) must give the very bytes of a full render:
// a carried object, its shadow, the person's hand appearing, moving and vanishing, and a body
// leaving the view, through a chain of incremental renders, each compared with a full one.
#include "test_util.hpp"

#include <bcse/world/renderer.hpp>
#include <bcse/world/scene.hpp>

#include <gtest/gtest.h>

using namespace bcse::world;
using bcse::Pose;
using bcse::Vec3;

namespace {

std::size_t differing(const std::vector<std::uint16_t>& a, const std::vector<std::uint16_t>& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return n;
}

}  // namespace

TEST(RenderIncremental, EveryFrameEqualsAFullRenderByteForByte) {
  const Scene s = load_scene(BCSE_SCENES_DIR "/default.yaml");
  Renderer inc(s), full(s);
  RenderOptions oi;
  oi.seed = 11;
  RenderOptions of = oi;
  of.incremental = false;
  const int mug = s.find("red_mug"), block = s.find("green_block");
  ASSERT_GE(mug, 0);
  ASSERT_GE(block, 0);
  const Pose P0 = s.bodies[static_cast<std::size_t>(mug)].pose;
  const Vec3 shoulder(0.95, 0.1, 0.45);

  RenderResult prev;
  std::vector<double> traced;
  for (int k = 0; k < 14; ++k) {
    // Lift the mug and carry it 12 cm across the table with the hand on top (frames 2-11); the hand
    // shows from frame 2 and is gone from frame 12; at frame 8 the block leaves the view.
    for (Renderer* r : {&inc, &full}) {
      if (k >= 2 && k < 12) {
        Pose P = P0;
        P.translation() += Vec3(0.012 * (k - 2), -0.01 * (k - 2), k < 4 ? 0.02 * (k - 1) : 0.06);
        r->set_pose(static_cast<std::size_t>(mug), P);
        Pose hand = Pose::Identity();
        hand.translation() = P.translation() + Vec3(0, 0, 0.1);
        r->set_hand(hand, shoulder);
      } else if (k == 12) {
        r->show_hand(false);
      }
      if (k == 8) {
        Pose B = s.bodies[static_cast<std::size_t>(block)].pose;
        B.translation() += Vec3(0, 0, 5.0);
        r->set_pose(static_cast<std::size_t>(block), B);
      }
    }
    oi.frame_index = of.frame_index = static_cast<std::uint64_t>(k);
    const RenderResult a = inc.render(s.T_base_camera, s.intrinsics, oi);
    traced.push_back(inc.last_traced_fraction());
    const RenderResult b = full.render(s.T_base_camera, s.intrinsics, of);
    EXPECT_DOUBLE_EQ(full.last_traced_fraction(), 1.0);
    ASSERT_EQ(test::fnv(a.color.data), test::fnv(b.color.data)) << "frame " << k;
    ASSERT_EQ(test::fnv(a.depth.data), test::fnv(b.depth.data)) << "frame " << k;
    ASSERT_EQ(test::fnv(a.instance.data), test::fnv(b.instance.data)) << "frame " << k;
    ASSERT_EQ(test::fnv(a.part.data), test::fnv(b.part.data)) << "frame " << k;
    if (k >= 2 && k <= 12) {
      EXPECT_GT(differing(a.instance.data, prev.instance.data), 100u) << "frame " << k << " moved nothing";
    }
    prev = a;
  }
  // The frames above really took the incremental path: the first traces all, a still frame
  // nothing, a carry frame the mug, hand and arm (their shadows cast only shadow rays again).
  EXPECT_DOUBLE_EQ(traced[0], 1.0);
  EXPECT_DOUBLE_EQ(traced[1], 0.0);
  for (int k = 5; k < 8; ++k) {
    EXPECT_LT(traced[static_cast<std::size_t>(k)], 0.25) << "frame " << k;
  }

  // A new camera pose renders every pixel again.
  Pose T = s.T_base_camera;
  T.translation().z() += 0.01;
  inc.render(T, s.intrinsics, oi);
  EXPECT_DOUBLE_EQ(inc.last_traced_fraction(), 1.0);
}
