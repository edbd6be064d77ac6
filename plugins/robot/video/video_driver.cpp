#include "video_driver.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace bcse::robot_video {
namespace fs = std::filesystem;

namespace {

std::shared_ptr<RgbdFrame> to_frame(const cv::Mat& bgr, double stamp, int max_side) {
  cv::Mat img = bgr;
  const int side = std::max(bgr.cols, bgr.rows);
  if (max_side > 0 && side > max_side) {
    const double s = double(max_side) / side;
    cv::resize(bgr, img, cv::Size(int(bgr.cols * s), int(bgr.rows * s)), 0, 0, cv::INTER_AREA);
  }
  cv::Mat rgb;
  cv::cvtColor(img, rgb, cv::COLOR_BGR2RGB);
  auto f = std::make_shared<RgbdFrame>();
  f->stamp = stamp;
  f->color = ColorImage(rgb.cols, rgb.rows, 3);
  for (int y = 0; y < rgb.rows; ++y)
    std::copy_n(rgb.ptr<std::uint8_t>(y), rgb.cols * 3, f->color.data.data() + std::size_t(y) * rgb.cols * 3);
  f->intrinsics.width = rgb.cols;
  f->intrinsics.height = rgb.rows;
  return f;  // no depth: lifting refuses, reasoning needs none
}

}  // namespace

Video read_video(const std::string& path, double folder_fps, int max_side) {
  Video v;
  if (fs::is_directory(path)) {
    static const std::set<std::string> exts = {".png", ".jpg", ".jpeg", ".bmp", ".ppm", ".tif", ".tiff", ".webp"};
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(path)) {
      std::string ext = e.path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
      if (e.is_regular_file() && exts.count(ext)) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    v.fps = folder_fps;
    for (std::size_t i = 0; i < files.size(); ++i) {
      const cv::Mat img = cv::imread(files[i].string(), cv::IMREAD_COLOR);
      if (img.empty()) throw std::runtime_error("robot_driver.video: cannot read the image " + files[i].string());
      v.frames.push_back(to_frame(img, double(i) / folder_fps, max_side));
    }
    if (v.frames.empty()) throw std::runtime_error("robot_driver.video: the folder " + path + " holds no image frames");
    return v;
  }
  if (!fs::exists(path)) throw std::runtime_error("robot_driver.video: no video file or frame folder " + path);
  cv::VideoCapture cap(path);
  if (!cap.isOpened()) throw std::runtime_error("robot_driver.video: OpenCV cannot open the video " + path);
  const double fps = cap.get(cv::CAP_PROP_FPS);
  v.fps = fps > 0 ? fps : folder_fps;
  cv::Mat img;
  for (int i = 0; cap.read(img); ++i) v.frames.push_back(to_frame(img, double(i) / v.fps, max_side));
  if (v.frames.empty()) throw std::runtime_error("robot_driver.video: the video " + path + " has no frames");
  return v;
}

StageSpec VideoRobotDriver::spec() {
  return {.type = "robot_driver.video",
          .description = "a plain RGB video file (through OpenCV) or a folder of frames as the robot's history, for "
                         "reasoning over egocentric clips; no depth or poses; refuses every motion and grasp",
          .params = {param_path("video", "", "video file or folder of frames; the episode's scene overrides it"),
                     param_string("instruction", "", {}, "instruction of the single episode"),
                     param_double("fps", 15.0, 0.1, 1000.0, "frame rate of a folder of frames"),
                     param_int("max_side", 0, 0, 8192, "longer side the frames are scaled down to (0: as recorded)")}};
}

void VideoRobotDriver::configure(const Params& p, Context&) {
  path_ = p.get_string("video");
  instruction_ = p.get_string("instruction");
  fps_ = p.get_double("fps");
  max_side_ = int(p.get_int("max_side"));
}

std::vector<EpisodeSpec> VideoRobotDriver::episodes(const std::string& scene, Context&) {
  EpisodeSpec e;
  e.scene = scene.empty() ? path_ : scene;
  if (e.scene.empty()) throw std::runtime_error("robot_driver.video: no video (set the 'video' param or a scene)");
  e.instruction = instruction_;
  return {e};
}

void VideoRobotDriver::reset(const EpisodeSpec& episode, Context&) {
  const std::string path = episode.scene.empty() ? path_ : episode.scene;
  if (path.empty()) return;  // no video yet: history() says so
  if (!video_ || loaded_ != path) {
    video_ = std::make_shared<const Video>(read_video(path, fps_, max_side_));
    loaded_ = path;
  }
}

Video VideoRobotDriver::history(Context&) {
  if (!video_) throw std::runtime_error("robot_driver.video: no video (set the 'video' param or a scene)");
  return *video_;
}

RgbdFrame VideoRobotDriver::observe(Context&) {
  if (!video_) throw std::logic_error("robot_driver.video: observe() before reset()");
  return *video_->frames.back();
}

}  // namespace bcse::robot_video
