// The generator writes scenes that load and whose queries behave as their kind says.
#include <bcse/world/ground_truth.hpp>
#include <bcse/world/outputs.hpp>
#include <bcse/world/world.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

using namespace bcse::world;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void check(std::uint64_t seed, SceneKind kind) {
  // Per process: other builds' tests may run at the same time on this machine.
  const auto dir = std::filesystem::temp_directory_path() /
                   ("bcse_gen_" + std::to_string(seed) + to_string(kind) + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const auto path = generate_scene(seed, kind, dir);
  auto scene = std::make_shared<const Scene>(load_scene(path));
  ASSERT_FALSE(scene->queries.empty());
  ASSERT_FALSE(scene->events.empty());
  World w(*scene);
  auto h = std::make_shared<const History>(w.play_history());
  GroundTruth gt(scene, h);
  for (const auto& q : scene->queries) {
    const bool want = kind == SceneKind::Visible;
    EXPECT_EQ(q.expect_visible.value_or(true), want);
    EXPECT_EQ(gt.target_visible(q.id, gt.frame_count() - 1, 1), want) << q.id;
  }
  // Same seed, same file.
  const std::string first = slurp(path);
  std::filesystem::remove(path);
  EXPECT_EQ(slurp(generate_scene(seed, kind, dir)), first);
  std::filesystem::remove_all(dir);
}

}  // namespace

TEST(Generator, VisibleScenes) { check(101, SceneKind::Visible); }
TEST(Generator, OccludedScenes) { check(102, SceneKind::Occluded); }
TEST(Generator, HeavyOcclusionScenes) { check(103, SceneKind::HeavyOcclusion); }
TEST(Generator, KindNames) {
  EXPECT_EQ(parse_scene_kind("heavy_occlusion"), SceneKind::HeavyOcclusion);
  EXPECT_THROW(parse_scene_kind("hidden"), std::invalid_argument);
}
