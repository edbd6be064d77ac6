#include <bcse/world/image_io.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <unistd.h>

using namespace bcse::world;

TEST(ImageIo, DepthRoundTripsInMillimetres) {
  bcse::DepthImage d(17, 9, 1, 0.f);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 17; ++x) d.at(x, y) = (x + y) % 5 == 0 ? 0.f : 0.1f + 0.0137f * (x + 17 * y);
  const auto p = std::filesystem::temp_directory_path() / ("bcse_world_depth_test_" + std::to_string(::getpid()) + ".png");
  write_depth_png(p, d);
  const auto back = read_depth_png(p);
  ASSERT_EQ(back.width, 17);
  for (std::size_t i = 0; i < d.data.size(); ++i) ASSERT_NEAR(back.data[i], d.data[i], 5.1e-4);
  std::filesystem::remove(p);
}

TEST(ImageIo, ColourRoundTripsExactly) {
  bcse::ColorImage c(5, 4, 3);
  for (std::size_t i = 0; i < c.data.size(); ++i) c.data[i] = static_cast<std::uint8_t>(i * 37);
  const auto p = std::filesystem::temp_directory_path() / ("bcse_world_color_test_" + std::to_string(::getpid()) + ".png");
  write_png(p, c);
  EXPECT_EQ(read_png_rgb(p).data, c.data);
  std::filesystem::remove(p);
}
