// Scene files: the good ones load with their geometry, every bad one is rejected with its line.
#include <bcse/world/scene.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

using namespace bcse::world;
namespace fs = std::filesystem;

namespace {

std::string rejection(const fs::path& p) {
  try {
    load_scene(p);
  } catch (const SceneError& e) {
    return e.what();
  }
  return {};
}

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) out.push_back(l);
  return out;
}

}  // namespace

TEST(SceneLoader, DefaultSceneLoads) {
  const Scene s = load_scene(BCSE_SCENES_DIR "/default.yaml");
  EXPECT_EQ(s.name, "default");
  ASSERT_GE(s.find("red_mug"), 0);
  const Body& mug = s.bodies[s.find("red_mug")];
  EXPECT_EQ(mug.kind, BodyKind::Object);
  EXPECT_TRUE(mug.container);
  EXPECT_GE(mug.part_index("handle"), 0);
  EXPECT_NEAR(mug.mass, 0.3, 1e-12);
  EXPECT_EQ(s.bodies[0].kind, BodyKind::Table);
  EXPECT_EQ(s.events.size(), 5u);
  EXPECT_EQ(s.events[1].action, "put_into");
  EXPECT_EQ(s.queries.size(), 4u);  // handle, cup, blossom, the hidden block
  EXPECT_FALSE(s.queries[3].expect_visible.value_or(true));
  EXPECT_EQ(s.queries[0].target_part, "handle");
  // The pear mesh came in through assimp.
  const Body& pear = s.bodies[s.find("pear")];
  ASSERT_EQ(pear.parts[0].primitives[0].kind, PrimitiveKind::Mesh);
  EXPECT_GT(pear.parts[0].primitives[0].mesh->size(), 100u);
  EXPECT_NEAR(pear.local_bounds().sizes().z(), 0.09, 1e-3);
  EXPECT_NEAR(s.intrinsics.fx, 615.0, 1e-9);
  EXPECT_EQ(s.intrinsics.width, 640);
}

TEST(SceneLoader, EveryBadSceneIsRejectedWithItsLines) {
  const fs::path dir = fs::path(BCSE_WORLD_TEST_DIR) / "scenes" / "bad";
  int checked = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().filename().string());
    const std::string msg = rejection(e.path());
    ASSERT_FALSE(msg.empty()) << "accepted";
    const auto expected = lines(fs::path(e.path()).replace_extension(".expected"));
    ASSERT_FALSE(expected.empty()) << "no .expected file";
    for (const auto& want : expected) EXPECT_NE(msg.find(want), std::string::npos) << "missing: " << want << "\nin:\n" << msg;
    // Every problem line has the file:line:column: error: ..., expected ... shape.
    std::istringstream ms(msg);
    std::string line;
    std::getline(ms, line);  // the summary
    std::size_t n = 0;
    const std::regex shape(R"(.+\.yaml:\d+:\d+: error: .+, expected .+)");
    while (std::getline(ms, line)) {
      EXPECT_TRUE(std::regex_match(line, shape)) << line;
      ++n;
    }
    EXPECT_EQ(n, expected.size()) << msg;
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

TEST(SceneLoader, UnknownKeySuggestsTheNearestOne) {
  const std::string msg = rejection(fs::path(BCSE_WORLD_TEST_DIR) / "scenes" / "bad" / "unknown_key.yaml");
  EXPECT_NE(msg.find("expected 'friction'"), std::string::npos) << msg;
}

TEST(SceneLoader, ParsesCompositePartsAndPoses) {
  const Scene s = parse_scene(R"(
objects:
  - name: hammer
    type: composite
    position: [0.5, 0.1, 0.2]
    yaw: 90
    parts:
      - {name: handle, shape: cylinder, radius: 0.01, height: 0.2}
      - {name: head, shape: box, size: [0.1, 0.03, 0.03], position: [0, 0, 0.1]}
)", "inline.yaml", ".");
  const Body& b = s.bodies[s.find("hammer")];
  ASSERT_EQ(b.parts.size(), 2u);
  EXPECT_EQ(b.parts[1].name, "head");
  EXPECT_FALSE(b.rest_on_support);
  EXPECT_NEAR(b.pose.translation().z(), 0.2, 1e-12);
  EXPECT_NEAR((b.pose.linear() * bcse::Vec3::UnitX() - bcse::Vec3::UnitY()).norm(), 0, 1e-9);
  const auto box = b.local_bounds();
  EXPECT_NEAR(box.max().z(), 0.115, 1e-9);
  EXPECT_NEAR(box.min().z(), -0.1, 1e-9);
  // Part ids run over bodies in order: table (1 part) first.
  EXPECT_EQ(s.part_id(s.find("hammer"), 1), 3);
}

TEST(SceneLoader, OccludersMayBeDeclaredKnownFurniture) {
  const Scene s = parse_scene(R"(
occluders:
  - {name: shelf, type: shelf, size: [0.2, 0.3, 0.3], thickness: 0.01, position: [0.5, 0.2], known: true}
  - {name: wall, type: wall, size: [0.02, 0.2, 0.15], position: [0.4, -0.2]}
objects:
  - {name: ball, type: sphere, radius: 0.03, position: [0.5, 0.0]}
)", "inline.yaml", ".");
  EXPECT_TRUE(s.bodies[s.find("shelf")].known);
  EXPECT_FALSE(s.bodies[s.find("wall")].known) << "an occluder is unknown unless declared";
  EXPECT_FALSE(s.bodies[s.find("table")].known) << "the table is known by its kind, not by the flag";
}

TEST(SceneLoader, MissingFileIsASceneError) {
  EXPECT_THROW(load_scene("/nonexistent/scene.yaml"), SceneError);
}

// Written poses inside a basket, under a cup turned over and on a shelf board
// are containment, not bodies inside each other: they load and stay put.
TEST(SceneLoader, ContainmentInBasketsCoversAndShelvesIsAllowed) {
  const Scene s = load_scene(fs::path(BCSE_WORLD_TEST_DIR) / "scenes" / "good" / "containment.yaml");
  ASSERT_GE(s.find("ball"), 0);
  ASSERT_GE(s.find("book"), 0);
  EXPECT_FALSE(s.bodies[s.find("ball")].rest_on_support);
  EXPECT_NEAR(s.bodies[s.find("book")].pose.translation().z(), 0.17, 1e-12);
}

// The same check that rejects bodies inside each other reads the written pose:
// the ball moved 5 cm toward -x sits 1.5 cm into the basket's wall: refused with its line.
TEST(SceneLoader, BodyPushedIntoABasketWallIsRefusedWithItsLine) {
  std::ifstream in(fs::path(BCSE_WORLD_TEST_DIR) / "scenes" / "good" / "containment.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string from = "position: [0.45, -0.25, 0.035]", to = "position: [0.40, -0.25, 0.035]";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), to);
  try {
    parse_scene(text, "containment.yaml", fs::path(BCSE_WORLD_TEST_DIR) / "scenes" / "good");
    FAIL() << "accepted";
  } catch (const SceneError& e) {
    ASSERT_EQ(e.problems().size(), 1u) << e.what();
    EXPECT_EQ(e.problems()[0], "containment.yaml:8:5: error: 'ball' is inside 'bin' by 1.5 cm, expected bodies apart or "
                               "touching (containment in a basket, cup or shelf is fine)");
  }
}
