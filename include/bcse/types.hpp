// Core data types shared by every stage. Light on purpose: std + Eigen only.
#pragma once

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace bcse {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
/// Rigid transform. Naming: T_a_b maps points from frame b into frame a.
using Pose = Eigen::Isometry3d;

/// Pinhole camera with a valid depth range (metres).
struct CameraIntrinsics {
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double min_depth = 0.1;
  double max_depth = 10.0;

  /// Pixel (u, v) at metric depth z -> point in the camera frame (z forward).
  Vec3 unproject(double u, double v, double z) const {
    return {(u - cx) * z / fx, (v - cy) * z / fy, z};
  }
  /// Camera-frame point -> pixel; nullopt behind the camera.
  std::optional<Eigen::Vector2d> project(const Vec3& p) const {
    if (p.z() <= 0) return std::nullopt;
    return Eigen::Vector2d(fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy);
  }
  bool contains(double u, double v) const { return u >= 0 && v >= 0 && u < width && v < height; }
};

/// Row-major image of `channels` interleaved values of T.
template <typename T>
struct Image {
  int width = 0;
  int height = 0;
  int channels = 1;
  std::vector<T> data;

  Image() = default;
  Image(int w, int h, int c = 1, T fill = T{})
      : width(w), height(h), channels(c), data(static_cast<size_t>(w) * h * c, fill) {}
  bool empty() const { return data.empty(); }
  T& at(int x, int y, int c = 0) { return data[(static_cast<size_t>(y) * width + x) * channels + c]; }
  const T& at(int x, int y, int c = 0) const {
    return data[(static_cast<size_t>(y) * width + x) * channels + c];
  }
};

using ColorImage = Image<std::uint8_t>;  ///< RGB8, channels == 3
using DepthImage = Image<float>;         ///< metres; 0 where depth is invalid
using MaskImage = Image<std::uint16_t>;  ///< instance or part id; 0 is background

/// One RGB-D observation with the camera pose at capture time.
struct RgbdFrame {
  double stamp = 0;  ///< seconds since the start of the recording
  ColorImage color;
  DepthImage depth;
  CameraIntrinsics intrinsics;
  Pose T_base_camera = Pose::Identity();  ///< camera (optical, z forward) in the robot base frame
};

/// A recorded RGB-D video. Frames are shared, never copied, between stages.
struct Video {
  std::vector<std::shared_ptr<const RgbdFrame>> frames;
  double fps = 15.0;
};

struct Pixel {
  double u = 0, v = 0;
};

/// Axis-aligned image box, pixels, [x0, x1) x [y0, y1).
struct Box2D {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

/// Oriented 3D box: centre and rotation in some frame, full side lengths.
struct OrientedBox3 {
  Vec3 center = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();
  Vec3 extents = Vec3::Zero();
  bool contains(const Vec3& p) const {
    const Vec3 l = rotation.transpose() * (p - center);
    return (l.array().abs() <= 0.5 * extents.array()).all();
  }
};

/// Time-stamped 3D points, e.g. the event track P = (q_1..q_m) in the base frame.
struct Track3D {
  std::vector<Vec3> points;
  std::vector<double> stamps;
  bool empty() const { return points.empty(); }
};

/// One recorded event e_i = (a_i, o_i, r_i): action, its object, another object.
struct Event {
  std::string action;
  std::string object;
  std::string other;  ///< empty when no other object is involved
  double t_start = 0, t_end = 0;
};
using EventRecord = std::vector<Event>;

/// A 6-DoF parallel-jaw grasp: gripper frame in the base frame, opening width.
struct Grasp {
  Pose T_base_grasp = Pose::Identity();
  double width = 0.08;
  double score = 0;
};
using GraspList = std::vector<Grasp>;

/// A candidate camera pose, with the joint configuration that reaches it when known.
struct ViewCandidate {
  Pose T_base_camera = Pose::Identity();
  std::vector<double> joints;
  double score = 0;
};
using ViewList = std::vector<ViewCandidate>;

using JointVector = std::vector<double>;

}  // namespace bcse
