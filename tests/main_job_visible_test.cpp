// The main job as a user runs it on the visible set: the oracle reasoner finds each target,
// the pixel is lifted and grasped in the simulated world. The scenes are solvable by the arm
// (robot/reach), so at least 8 of the 10 queries must end with the target lifted.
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

// Label slow, about 1 minute on 2 cores. Measured 9 of 10 since resting bodies
// sleep in Bullet (session 9): visible_1 q2 lifts the mug by its body; visible_3
// q1, which closed on air before, lifts its handle.
TEST(MainJob, VisibleSetGraspsTheTargetInAtLeastEightOfTenQueries) {
  const fs::path out = fs::temp_directory_path() / ("bcse-main-visible-" + std::to_string(getpid()));
  fs::remove_all(out);
  const auto [code, text] = bcse_test::run_bcse("run " + std::string(BCSE_PROJECT_PIPELINES) + "/main.yaml --scene " +
                                                  BCSE_SCENES_DIR + "/visible/ --json --out " + out.string(),
                                              out.string() + ".err");
  ASSERT_GE(code, 0) << "bcse did not exit";
  ASSERT_NE(code, 2) << "usage or input error; see " << out.string() << ".err";
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["summary"]["episodes"], 10);
  EXPECT_EQ(j["summary"]["errors"], 0);
  EXPECT_GE(j["summary"]["succeeded"].get<int>(), 8) << text;
  fs::remove_all(out);
  fs::remove(out.string() + ".err");
}
