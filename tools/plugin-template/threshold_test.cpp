#include "threshold.hpp"

#include <bcse/testing.hpp>
#include <gtest/gtest.h>

using bcse::Value;

TEST(Threshold, ComparesWithTheConfiguredThreshold) {
  auto h = bcse::testing::StageHarness::of<my_plugin::Threshold>({{"threshold", "2"}});
  EXPECT_TRUE(h.run("check", {{"x", Value::make(std::int64_t{3})}}).at("above").as<bool>());
  EXPECT_FALSE(h.run("check", {{"x", Value::make(std::int64_t{2})}}).at("above").as<bool>());
}
