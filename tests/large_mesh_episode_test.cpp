// A 1M-triangle mesh in a scene runs an episode through the CLI on the simulated
// robot: the driver's collision scene and the world's physics take the clustered
// copy, the history video renders the full mesh, the oracle sees the ball in it.
// Time: world/bench/bench_inputs.cpp.
#include "../world/tests/large_mesh.hpp"

#include "bcse_command.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

TEST(LargeMeshEpisode, MillionTriangleSceneRunsAnEpisode) {
  const fs::path dir = fs::temp_directory_path() / ("bcse-large-mesh-episode-" + std::to_string(getpid()));
  fs::remove_all(dir);
  const fs::path scene = bcse::world::test::write_large_mesh_scene(dir / "scene", 1000000);
  const auto [code, text] = bcse_test::run_bcse("run " + std::string(BCSE_PROJECT_PIPELINES) +
                                                  "/examples/past_sighting.yaml --scene " + scene.string() +
                                                  " --json --out " + (dir / "out").string(),
                                              (dir / "err.txt").string());
  if (code != 0) fs::remove_all(dir);
  ASSERT_EQ(code, 0) << text;
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["summary"]["episodes"], 1);
  EXPECT_EQ(j["summary"]["errors"], 0);
  EXPECT_EQ(j["summary"]["succeeded"], 1) << text;  // the ball is seen in the history video
  fs::remove_all(dir);
}
