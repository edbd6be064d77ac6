// Event history of the built-in scene: frames, ground truth and the hand proxy agree.
#include "outcomes.hpp"
#include "test_util.hpp"

#include <bcse/world/ground_truth.hpp>
#include <bcse/world/world.hpp>

#include <gtest/gtest.h>

using namespace bcse::world;

namespace {

struct Played {
  std::shared_ptr<const Scene> scene;
  std::shared_ptr<World> world;
  std::shared_ptr<const History> history;
};

const Played& default_played() {
  static const Played p = [] {
    Played x;
    x.scene = std::make_shared<const Scene>(load_scene(BCSE_SCENES_DIR "/default.yaml"));
    x.world = std::make_shared<World>(*x.scene);
    HistoryOptions o;
    o.render.seed = 5;
    x.history = std::make_shared<const History>(x.world->play_history(o));
    return x;
  }();
  return p;
}

}  // namespace

TEST(History, FramesAtTheSceneRateWithGroundTruthBeside) {
  const auto& p = default_played();
  const History& h = *p.history;
  ASSERT_GT(h.video.frames.size(), 60u);
  EXPECT_EQ(h.video.frames.size(), h.truth.size());
  EXPECT_DOUBLE_EQ(h.video.fps, 15.0);
  for (std::size_t i = 0; i < h.video.frames.size(); ++i) {
    ASSERT_NEAR(h.video.frames[i]->stamp, i / 15.0, 1e-9);
    ASSERT_EQ(h.truth[i].poses.size(), p.scene->bodies.size());
    ASSERT_EQ(h.video.frames[i]->color.width, 640);
    ASSERT_FALSE(h.truth[i].instance.empty());
  }
  ASSERT_EQ(h.events.size(), 5u);
  for (std::size_t e = 0; e < h.events.size(); ++e) {
    EXPECT_EQ(h.events[e].action, p.scene->events[e].action);
    EXPECT_LT(h.events[e].t_start, h.events[e].t_end);
    if (e) {
      EXPECT_GE(h.events[e].t_start, h.events[e - 1].t_end - 1e-9);
    }
  }
  EXPECT_LE(h.events.back().t_end, h.video.frames.back()->stamp + 1e-9);
}

TEST(History, EventsTakeEffectAndTheWorldRests) {
  const auto& p = default_played();
  const auto problems = test::event_outcome_problems(*p.scene, *p.history);
  for (const auto& m : problems) ADD_FAILURE() << m;
  EXPECT_TRUE(p.world->physics().at_rest());
  // The logged final state is the world's state.
  const auto now = p.world->poses();
  for (std::size_t i = 0; i < now.size(); ++i)
    EXPECT_LT((now[i].matrix() - p.history->truth.back().poses[i].matrix()).norm(), 1e-9) << p.scene->bodies[i].name;
}

TEST(History, LastFrameIsTheInitialObservation) {
  const auto& p = default_played();
  RenderOptions o;
  o.seed = 5;
  o.frame_index = p.history->video.frames.size() - 1;
  const RenderResult now = p.world->render(p.scene->T_base_camera, o);
  const auto& last = *p.history->video.frames.back();
  EXPECT_EQ(test::fnv(now.color.data), test::fnv(last.color.data));
  EXPECT_EQ(test::fnv(now.depth.data), test::fnv(last.depth.data));
  EXPECT_EQ(test::fnv(now.instance.data), test::fnv(p.history->truth.back().instance.data));
}

TEST(History, TheHandCarriesObjectsAndOccludes) {
  const auto& p = default_played();
  const auto hand = p.scene->hand_instance_id();
  std::size_t frames_with_hand = 0;
  for (const auto& t : p.history->truth) {
    const std::size_t px = count_pixels(t.instance, hand);
    if (px > 0) {
      EXPECT_TRUE(t.hand_visible);
    }
    frames_with_hand += px > 0;
  }
  EXPECT_GT(frames_with_hand, 20u);
  EXPECT_EQ(count_pixels(p.history->truth.back().instance, hand), 0u);
  // While the mug is carried (first event, mid-way) it is above the table.
  const int mug = p.scene->find("red_mug");
  const auto& ev = p.history->events[0];
  const std::size_t mid = static_cast<std::size_t>(0.5 * (ev.t_start + ev.t_end) * 15.0);
  EXPECT_GT(p.history->truth[mid].poses[mug].translation().z(), p.history->truth[0].poses[mug].translation().z() + 0.03);
}

TEST(History, DeterministicFramesForTheSameSeed) {
  const Scene s = load_scene(BCSE_SCENES_DIR "/default.yaml");
  auto run = [&](std::uint64_t seed) {
    World w(s);
    HistoryOptions o;
    o.speed = 3.0;  // fewer frames; the same code path
    o.keep_masks = false;
    o.render.seed = seed;
    const History h = w.play_history(o);
    std::uint64_t c = 0, d = 0;
    for (const auto& f : h.video.frames) c = test::fnv(f->color.data, c ^ 1), d = test::fnv(f->depth.data, d ^ 1);
    return std::pair(c, d);
  };
  const auto a = run(11), b = run(11), c = run(12);
  EXPECT_EQ(a, b);
  EXPECT_NE(a.first, c.first);    // colour noise follows the seed
  EXPECT_NE(a.second, c.second);  // and so does depth noise
}

TEST(History, MoveTakeOutAndPutIntoReachTheirOutcomes) {
  const Scene s = parse_scene(R"(
occluders:
  - {name: basket, type: basket, size: [0.16, 0.16, 0.08], thickness: 0.008, position: [0.62, 0.15]}
objects:
  - {name: ball, type: sphere, radius: 0.028, position: [0.45, 0.1]}
  - {name: block, type: box, size: [0.05, 0.05, 0.05], position: [0.45, -0.1]}
  - {name: cup, type: cup, radius: 0.045, height: 0.09, thickness: 0.005, position: [0.62, -0.15]}
events:
  - {action: put_into, object: ball, other: basket}
  - {action: move, object: block, to: [0.5, -0.02], yaw: 30}
  - {action: take_out, object: ball, other: basket, to: [0.4, 0.02]}
  - {action: cover, object: cup, other: block}
)", "inline.yaml", ".");
  World w(s);
  HistoryOptions o;
  o.speed = 3.0;
  o.render_video = false;
  const History h = w.play_history(o);
  for (const auto& m : test::event_outcome_problems(s, h)) ADD_FAILURE() << m;
  // Mid-way the ball was inside the basket: between the first and the third event.
  const auto& after_put = h.truth[static_cast<std::size_t>(h.events[0].t_end * 15.0)];
  EXPECT_LT((after_put.poses[s.find("ball")].translation().head<2>() - Eigen::Vector2d(0.62, 0.15)).norm(), 0.06);
  EXPECT_GT(after_put.poses[s.find("ball")].translation().z(), 0.008 + 0.02);
  // The moved block kept its height (slid, not lifted) and turned by the requested yaw.
  const bcse::Pose block = h.truth[static_cast<std::size_t>(h.events[1].t_end * 15.0)].poses[s.find("block")];
  EXPECT_NEAR(block.translation().z(), 0.025, 0.004);
  EXPECT_NEAR(std::atan2(block.linear()(1, 0), block.linear()(0, 0)) * 180 / M_PI, 30.0, 3.0);
}

TEST(History, AnObjectGoesIntoACabinetOverItsFrontBoardAndUnderItsRoof) {
  // The heavy_occlusion cabinet: roof 0.65 m up, walled on every side up to 0.2 m. Carried over
  // everything, the block would pass down through the roof; it goes in over the front board.
  const Scene s = parse_scene(R"(
occluders:
  - {name: back, type: wall, size: [0.02, 0.235, 0.35], position: [0.5, -0.1175, 0.175]}
  - {name: left, type: box, size: [0.175, 0.02, 0.64], position: [0.4025, -0.01, 0.32]}
  - {name: right, type: box, size: [0.175, 0.02, 0.64], position: [0.4025, -0.225, 0.32]}
  - {name: front, type: wall, size: [0.02, 0.195, 0.2], position: [0.325, -0.1175, 0.1]}
  - {name: roof, type: box, size: [0.215, 0.255, 0.02], position: [0.4125, -0.1175, 0.65]}
objects:
  - {name: block, type: box, size: [0.05, 0.05, 0.05], position: [0.2, 0.2]}
events:
  - {action: pick_and_place, object: block, to: [0.4, -0.1]}
)", "inline.yaml", ".");
  World w(s);
  HistoryOptions o;
  o.speed = 3.0;
  o.render_video = false;
  const History h = w.play_history(o);
  for (const auto& m : test::event_outcome_problems(s, h)) ADD_FAILURE() << m;
  const int block = s.find("block");
  double highest = 0;
  for (const auto& f : h.truth) {
    const bcse::Vec3 p = f.poses[block].translation();
    highest = std::max(highest, p.z() + 0.025);
    // Over the front board (x 0.315-0.335 plus the block's half size) only above its top.
    if (p.x() > 0.29 && p.x() < 0.36 && p.y() > -0.24 && p.y() < 0.0) {
      EXPECT_GT(p.z() - 0.025, 0.2) << p.transpose();
    }
  }
  EXPECT_LT(highest, 0.64);  // never over the roof's underside
  EXPECT_NEAR(h.truth.back().poses[block].translation().x(), 0.4, 0.01);
  EXPECT_NEAR(h.truth.back().poses[block].translation().z(), 0.025, 0.004);
}
