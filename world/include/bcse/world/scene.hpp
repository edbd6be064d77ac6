// The scene model of the simulated tabletop and its YAML loader.
//
// Frames: the robot base frame has z up; the table top is the plane z = 0.
// Every body has a frame; its primitives are placed in that frame.
#pragma once

#include <bcse/types.hpp>
#include <bcse/world/geometry.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace bcse::world {

/// Every problem of a scene file, one per line: `file:line:column: error: what, expected what`.
class SceneError : public std::runtime_error {
 public:
  SceneError(const std::string& message, std::vector<std::string> problems)
      : std::runtime_error(message), problems_(std::move(problems)) {}
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

/// Procedural solid textures, evaluated on the body-frame hit point so they move with the body.
enum class TextureKind { Solid, Checker, Stripes, Dots, Noise, Wood };

struct Material {
  std::array<std::uint8_t, 3> color{180, 180, 180};
  std::array<std::uint8_t, 3> color2{90, 90, 90};
  TextureKind texture = TextureKind::Noise;
  double scale = 0.02;  ///< feature size of the texture, metres
};

/// A named part of a body: what a query may target ("mug.handle").
struct Part {
  std::string name;
  Material material;
  std::vector<Primitive> primitives;
};

enum class BodyKind { Table, Occluder, Object };

/// Where something was written in the scene file (1-based; 0 when generated).
struct SourcePos {
  int line = 0;
  int column = 0;
};

struct Body {
  std::string name;
  std::string type;  ///< as written: box, mug, wall, basket, ...
  BodyKind kind = BodyKind::Object;
  Pose pose = Pose::Identity();  ///< body frame in the base frame (initial, before settling)
  bool rest_on_support = false;  ///< z was not given: drop onto whatever is below
  double mass = 0.2;             ///< kg; static bodies (table, occluders) ignore it
  double friction = 0.7;
  bool container = false;  ///< open on top: put_into may target it, cover may invert it
  /// Occluders only: fixed furniture whose model the robot's planning scene holds,
  /// as it holds its table (a shelf's CAD model in shelf picking); never an object.
  bool known = false;
  std::vector<Part> parts;
  SourcePos where;

  int part_index(const std::string& part) const;
  /// Bounds of all primitives in the body frame.
  Eigen::AlignedBox3d local_bounds() const;
  /// The body's render triangles in its own frame.
  TriangleMesh mesh(int segments = 0) const;
};

struct Light {
  enum class Type { Ambient, Directional, Point };
  Type type = Type::Directional;
  Vec3 direction = Vec3(0, 0, -1);  ///< Directional: direction light travels
  Vec3 position = Vec3(0, 0, 1);    ///< Point
  double intensity = 1.0;
};

/// One scripted event. Actions: pick_and_place, move, put_into, cover, take_out.
struct EventSpec {
  std::string action;
  std::string object;
  std::string other;                  ///< container for put_into/take_out, covered object for cover
  std::optional<Eigen::Vector2d> to;  ///< destination (x, y) on the table for pick_and_place, move, take_out
  double yaw_deg = 0;                 ///< added yaw at the destination
  SourcePos where;
};

struct Query {
  std::string id;
  std::string instruction;
  std::string target_object;
  std::string target_part;             ///< empty: the whole object
  std::optional<bool> expect_visible;  ///< in the initial observation (the last video frame)
  SourcePos where;
};

struct Scene {
  std::string name;
  std::filesystem::path source;  ///< file it was read from (empty when built in code)
  std::uint64_t seed = 0;
  std::vector<Body> bodies;  ///< table, occluders, objects, in file order within each kind
  Pose T_base_camera = Pose::Identity();
  CameraIntrinsics intrinsics;
  std::vector<Light> lights;
  std::vector<EventSpec> events;
  std::vector<Query> queries;
  double fps = 15.0;

  /// Index into `bodies`, or -1.
  int find(const std::string& name) const;
  /// Instance id used in masks: body index + 1. The hand proxy takes hand_instance_id().
  static std::uint16_t instance_id(int body_index) { return static_cast<std::uint16_t>(body_index + 1); }
  std::uint16_t hand_instance_id() const { return static_cast<std::uint16_t>(bodies.size() + 1); }
  /// Part id used in part masks: parts numbered from 1 over all bodies in order; the hand comes last.
  std::uint16_t part_id(int body_index, int part_index) const;
};

/// Reads and validates a scene file; throws SceneError listing every problem.
Scene load_scene(const std::filesystem::path& path);
/// Same, from text; `name` is used as the file name in messages and mesh paths are
/// resolved against `base_dir`.
Scene parse_scene(const std::string& text, const std::string& name, const std::filesystem::path& base_dir);

/// Camera pose (optical frame: x right, y down, z forward) looking from `eye` at `target`, base z up.
Pose look_at(const Vec3& eye, const Vec3& target, const Vec3& up = Vec3::UnitZ());

/// D435i colour stream at 640x480 with depth aligned to it: fx = fy = 615, cx = 320, cy = 240,
/// 0.1 m .. 3.0 m usable range.
CameraIntrinsics d435i_intrinsics();

}  // namespace bcse::world
