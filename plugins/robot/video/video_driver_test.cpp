// robot_driver.video: a video file written by OpenCV and a folder of frames
// read back in order; motions refused; missing input named.
#include "video_driver.hpp"

#include <bcse/testing.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <unistd.h>

using namespace bcse;
namespace fs = std::filesystem;

namespace {
fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("bcse_video_driver_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
cv::Mat frame_image(int i) { return cv::Mat(48, 64, CV_8UC3, cv::Scalar(10 * i, 0, 255 - 10 * i)); }  // BGR
}  // namespace

TEST(RobotVideoDriver, ReadsAFolderOfFramesInNameOrder) {
  const fs::path d = temp_dir("folder");
  for (int i : {2, 0, 1}) cv::imwrite((d / ("f" + std::to_string(i) + ".png")).string(), frame_image(i));
  auto h = bcse::testing::StageHarness::of<robot_video::VideoRobotDriver>({{"video", d.string()}, {"instruction", "pick it"}});
  auto& drv = dynamic_cast<RobotDriver&>(h.stage());
  const auto eps = drv.episodes("", h.context());
  ASSERT_EQ(eps.size(), 1u);
  EXPECT_EQ(eps[0].instruction, "pick it");
  h.reset(eps[0]);
  const auto out = h.run("history");
  const Video& v = out.at("video").as<Video>();
  ASSERT_EQ(v.frames.size(), 3u);
  EXPECT_EQ(v.frames[2]->color.at(0, 0, 0), 255 - 20);  // red channel of f2 (RGB order)
  EXPECT_EQ(v.frames[2]->color.at(0, 0, 2), 20);
  EXPECT_DOUBLE_EQ(v.frames[1]->stamp, 1.0 / 15.0);
  EXPECT_FALSE(drv.move_camera(Pose::Identity(), nullptr, h.context()).ok);
  EXPECT_NE(drv.grasp(Grasp{}, nullptr, h.context()).reason.find("a plain video cannot move a robot"), std::string::npos);
}

TEST(RobotVideoDriver, ReadsAVideoFileThroughOpenCv) {
  const fs::path d = temp_dir("file");
  const fs::path file = d / "clip.avi";
  {
    cv::VideoWriter w(file.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, cv::Size(64, 48));
    if (!w.isOpened()) GTEST_SKIP() << "OpenCV has no MJPG writer here";
    for (int i = 0; i < 5; ++i) w.write(frame_image(i));
  }
  const Video v = robot_video::read_video(file.string(), 15.0, 32);
  ASSERT_EQ(v.frames.size(), 5u);
  EXPECT_DOUBLE_EQ(v.fps, 10.0);
  EXPECT_EQ(v.frames[0]->color.width, 32);  // scaled to max_side
  EXPECT_DOUBLE_EQ(v.frames[4]->stamp, 0.4);
}

TEST(RobotVideoDriver, NamesAMissingVideo) {
  try {
    robot_video::read_video("/nonexistent/clip.mp4", 15.0, 0);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no video file or frame folder /nonexistent/clip.mp4"), std::string::npos);
  }
}
