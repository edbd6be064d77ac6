#include <bcse/world/image_io.hpp>
#include <bcse/world/replay.hpp>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <stdexcept>

namespace bcse::world {

namespace {

// Only regular files of bounded size: a FIFO would block, a device never end.
void check_file(const std::filesystem::path& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(st)) throw std::runtime_error("replay: " + path.string() + " does not exist");
  if (!std::filesystem::is_regular_file(st))
    throw std::runtime_error("replay: " + path.string() + " is not a regular file (a folder, FIFO or device)");
  if (std::filesystem::file_size(path, ec) > max_bytes)
    throw std::runtime_error("replay: " + path.string() + " is larger than " + std::to_string(max_bytes >> 10) +
                             " KiB, the limit for this file");
}

std::vector<double> read_numbers(const std::filesystem::path& path, std::size_t count) {
  check_file(path, kMaxReplayTextBytes);
  std::ifstream in(path);
  if (!in) throw std::runtime_error("replay: cannot open " + path.string());
  std::vector<double> v;
  double x;
  while (v.size() < count && in >> x) v.push_back(x);
  if (v.size() != count)
    throw std::runtime_error("replay: " + path.string() + " holds " + std::to_string(v.size()) + " numbers, expected " +
                             std::to_string(count));
  return v;
}

}  // namespace

Pose read_pose_txt(const std::filesystem::path& path) {
  const auto v = read_numbers(path, 16);
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) M(r, c) = v[4 * r + c];
  if ((M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-6)
    throw std::runtime_error("replay: " + path.string() + " is not a rigid transform (last row)");
  const Mat3 R = M.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Mat3::Identity()).norm() > 1e-3)
    throw std::runtime_error("replay: " + path.string() + " has a non-orthonormal rotation");
  Pose T = Pose::Identity();
  // Re-orthonormalise: the files hold 7-8 significant digits.
  T.linear() = Eigen::Quaterniond(R).normalized().toRotationMatrix();
  T.translation() = M.topRightCorner<3, 1>();
  return T;
}

ReplayRecording load_replay_folder(const std::filesystem::path& dir, double fps) {
  if (!std::filesystem::is_directory(dir)) throw std::runtime_error("replay: " + dir.string() + " is not a folder");
  ReplayRecording rec;
  rec.video.fps = fps;
  const auto K = read_numbers(dir / "camera-intrinsics.txt", 9);
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    const std::string suffix = ".color.png";
    if (f.size() > suffix.size() && f.compare(f.size() - suffix.size(), suffix.size(), suffix) == 0)
      names.push_back(f.substr(0, f.size() - suffix.size()));
  }
  std::sort(names.begin(), names.end());
  if (names.empty()) throw std::runtime_error("replay: no *.color.png frames in " + dir.string());
  if (names.size() > kMaxReplayFrames)
    throw std::runtime_error("replay: " + dir.string() + " holds " + std::to_string(names.size()) +
                             " frames, more than the limit of " + std::to_string(kMaxReplayFrames) +
                             " (every frame is held in memory)");
  for (std::size_t i = 0; i < names.size(); ++i) {
    auto f = std::make_shared<RgbdFrame>();
    for (const char* ext : {".color.png", ".depth.png"}) check_file(dir / (names[i] + ext), kMaxReplayImageBytes);
    f->color = read_png_rgb(dir / (names[i] + ".color.png"));
    f->depth = read_depth_png(dir / (names[i] + ".depth.png"));
    f->T_base_camera = read_pose_txt(dir / (names[i] + ".pose.txt"));
    if (f->color.width != f->depth.width || f->color.height != f->depth.height)
      throw std::runtime_error("replay: colour and depth sizes differ for " + names[i]);
    if (i == 0) {
      rec.intrinsics.width = f->color.width;
      rec.intrinsics.height = f->color.height;
      rec.intrinsics.fx = K[0];
      rec.intrinsics.fy = K[4];
      rec.intrinsics.cx = K[2];
      rec.intrinsics.cy = K[5];
      rec.intrinsics.min_depth = 0.1;
      rec.intrinsics.max_depth = 65.534;
    }
    f->intrinsics = rec.intrinsics;
    f->stamp = static_cast<double>(i) / fps;
    rec.video.frames.push_back(std::move(f));
  }
  rec.frame_names = std::move(names);
  return rec;
}

}  // namespace bcse::world
