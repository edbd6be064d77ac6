// Scene YAML -> Scene, collecting every problem with its file:line:column before throwing.
#include "mesh_loader.hpp"
#include "scene_checks.hpp"
#include "templates.hpp"

#include <bcse/world/scene.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace bcse::world {

namespace {

using detail::ShapeSpec;

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cur = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = cur;
    }
  }
  return row[b.size()];
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// "expected one of a, b, c" or "expected 'b' (nearest ...)" when a near name exists.
std::string expected_one_of(const std::string& got, const std::vector<std::string>& known) {
  std::string best;
  std::size_t bd = 100;
  for (const auto& k : known) {
    const std::size_t d = edit_distance(got, k);
    if (d < bd) bd = d, best = k;
  }
  if (!best.empty() && bd <= std::max<std::size_t>(2, got.size() / 3)) return "expected '" + best + "' (the nearest known name)";
  return "expected one of: " + join(known);
}

// Bounds on what a scene file may ask for (docs/scenes.md).
constexpr std::uintmax_t kMaxSceneBytes = 16u << 20;
constexpr std::uintmax_t kMaxMeshBytes = 64u << 20;
constexpr std::size_t kMaxSceneNodes = 1000000;
constexpr double kMaxFps = 90.0;  // the D435's fastest depth stream
constexpr int kMaxImageSide = 4096;  // pixels per image side
constexpr std::size_t kMaxEvents = 64;  // events of one history

// Nodes with aliases expanded, stopping past the budget (an alias bomb of a few
// hundred bytes stands for billions of nodes).
std::size_t count_nodes(const YAML::Node& n, std::size_t count, int depth) {
  if (++count > kMaxSceneNodes || depth > 100) return kMaxSceneNodes + 1;
  if (n.IsSequence()) {
    for (const auto& c : n)
      if ((count = count_nodes(c, count, depth + 1)) > kMaxSceneNodes) return count;
  } else if (n.IsMap()) {
    for (const auto& kv : n)
      if ((count = count_nodes(kv.second, count + 1, depth + 1)) > kMaxSceneNodes) return count;
  }
  return count;
}
bool within_node_budget(const YAML::Node& root) { return count_nodes(root, 0, 0) <= kMaxSceneNodes; }

class Reader {
 public:
  Reader(std::string file, std::filesystem::path base) : file_(std::move(file)), base_(std::move(base)) {}

  void error(const YAML::Mark& m, const std::string& what, const std::string& expected) {
    std::ostringstream os;
    os << file_ << ':' << (m.line + 1) << ':' << (m.column + 1) << ": error: " << what << ", " << expected;
    problems_.push_back(os.str());
  }
  void error(const SourcePos& p, const std::string& what, const std::string& expected) {
    problems_.push_back(file_ + ':' + std::to_string(p.line) + ':' + std::to_string(p.column) + ": error: " + what +
                        ", " + expected);
  }
  const std::vector<std::string>& problems() const { return problems_; }
  const std::string& file() const { return file_; }
  const std::filesystem::path& base() const { return base_; }

  static SourcePos pos(const YAML::Node& n) { return {n.Mark().line + 1, n.Mark().column + 1}; }

  bool is_map(const YAML::Node& n, const std::string& what) {
    if (n.IsMap()) return true;
    error(n.Mark(), what + " is not a mapping", "expected 'key: value' entries");
    return false;
  }

  void check_keys(const YAML::Node& n, const std::vector<std::string>& allowed, const std::string& ctx) {
    if (!n.IsMap()) return;
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>("");
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end())
        error(kv.first.Mark(), "unknown key '" + k + "' in " + ctx, expected_one_of(k, allowed));
    }
  }

  std::optional<double> number(const YAML::Node& n, const std::string& key, const std::string& ctx) {
    const YAML::Node v = n[key];
    if (!v) return std::nullopt;
    try {
      if (!v.IsScalar()) throw YAML::Exception(v.Mark(), "");
      const double d = v.as<double>();
      if (!std::isfinite(d)) throw YAML::Exception(v.Mark(), "");
      return d;
    } catch (const YAML::Exception&) {
      error(v.Mark(), "'" + key + "' of " + ctx + " is not a number", "expected a finite number");
      return std::nullopt;
    }
  }

  double positive(const YAML::Node& n, const std::string& key, const std::string& ctx, double def, bool required) {
    auto v = number(n, key, ctx);
    if (!v) {
      if (required && !n[key]) error(n.Mark(), ctx + " has no '" + key + "'", "expected a positive number");
      return def;
    }
    if (*v <= 0) {
      error(n[key].Mark(), "'" + key + "' of " + ctx + " is " + fmt(*v), "expected a positive number");
      return def;
    }
    return *v;
  }

  std::optional<std::vector<double>> list(const YAML::Node& n, const std::string& key, const std::string& ctx,
                                          std::size_t min_len, std::size_t max_len) {
    const YAML::Node v = n[key];
    if (!v) return std::nullopt;
    const std::string want = "expected a list of " + std::to_string(min_len) +
                             (max_len != min_len ? " to " + std::to_string(max_len) : std::string()) + " numbers";
    if (!v.IsSequence() || v.size() < min_len || v.size() > max_len) {
      error(v.Mark(), "'" + key + "' of " + ctx + " has the wrong shape", want);
      return std::nullopt;
    }
    std::vector<double> out;
    for (const auto& e : v) {
      try {
        if (!e.IsScalar()) throw YAML::Exception(e.Mark(), "");
        out.push_back(e.as<double>());
      } catch (const YAML::Exception&) {
        error(e.Mark(), "'" + key + "' of " + ctx + " holds a non-number", want);
        return std::nullopt;
      }
      if (!std::isfinite(out.back())) {
        error(e.Mark(), "'" + key + "' of " + ctx + " holds " + e.Scalar(), "expected finite numbers");
        return std::nullopt;
      }
    }
    return out;
  }

  std::optional<std::string> text(const YAML::Node& n, const std::string& key, const std::string& ctx, bool required) {
    const YAML::Node v = n[key];
    if (!v) {
      if (required) error(n.Mark(), ctx + " has no '" + key + "'", "expected a '" + key + ":' entry");
      return std::nullopt;
    }
    if (!v.IsScalar()) {
      error(v.Mark(), "'" + key + "' of " + ctx + " is not a string", "expected a string");
      return std::nullopt;
    }
    return v.as<std::string>();
  }

  static std::string fmt(double d) {
    std::ostringstream os;
    os << d;
    return os.str();
  }

 private:
  std::string file_;
  std::filesystem::path base_;
  std::vector<std::string> problems_;
};

Eigen::Matrix3d rpy_deg(double r, double p, double y) {
  const double k = M_PI / 180.0;
  return (Eigen::AngleAxisd(y * k, Vec3::UnitZ()) * Eigen::AngleAxisd(p * k, Vec3::UnitY()) *
          Eigen::AngleAxisd(r * k, Vec3::UnitX()))
      .toRotationMatrix();
}

Material read_material(Reader& r, const YAML::Node& n, const std::string& ctx, Material m) {
  if (!n) return m;
  if (!r.is_map(n, "material of " + ctx)) return m;
  r.check_keys(n, {"color", "color2", "texture", "scale"}, "material of " + ctx);
  auto rgb = [&](const std::string& key, std::array<std::uint8_t, 3>& out) {
    if (auto c = r.list(n, key, "material of " + ctx, 3, 3)) {
      for (int i = 0; i < 3; ++i) {
        if ((*c)[i] < 0 || (*c)[i] > 255) {
          r.error(n[key].Mark(), "'" + key + "' of " + ctx + " is out of range", "expected 0..255 per channel");
          return;
        }
        out[i] = static_cast<std::uint8_t>((*c)[i]);
      }
    }
  };
  rgb("color", m.color);
  rgb("color2", m.color2);
  if (auto t = r.text(n, "texture", "material of " + ctx, false)) {
    static const std::map<std::string, TextureKind> kinds{{"solid", TextureKind::Solid},   {"checker", TextureKind::Checker},
                                                          {"stripes", TextureKind::Stripes}, {"dots", TextureKind::Dots},
                                                          {"noise", TextureKind::Noise},   {"wood", TextureKind::Wood}};
    auto it = kinds.find(*t);
    if (it == kinds.end()) {
      r.error(n["texture"].Mark(), "unknown texture '" + *t + "' in " + ctx,
              expected_one_of(*t, {"solid", "checker", "stripes", "dots", "noise", "wood"}));
    } else {
      m.texture = it->second;
    }
  }
  m.scale = r.positive(n, "scale", "material of " + ctx, m.scale, false);
  return m;
}

// Pose from position [x, y] or [x, y, z] plus yaw (deg) or rpy (deg). Returns whether z was given.
bool read_pose(Reader& r, const YAML::Node& n, const std::string& ctx, Pose& T, bool required) {
  T = Pose::Identity();
  bool z_given = false;
  if (auto p = r.list(n, "position", ctx, 2, 3)) {
    T.translation() = Vec3((*p)[0], (*p)[1], p->size() == 3 ? (*p)[2] : 0.0);
    z_given = p->size() == 3;
  } else if (required && !n["position"]) {
    r.error(n.Mark(), ctx + " has no 'position'", "expected 'position: [x, y]' or '[x, y, z]'");
  }
  if (n["yaw"] && n["rpy"]) r.error(n["rpy"].Mark(), ctx + " has both 'yaw' and 'rpy'", "expected only one of them");
  if (auto y = r.number(n, "yaw", ctx)) T.linear() = rpy_deg(0, 0, *y);
  if (auto a = r.list(n, "rpy", ctx, 3, 3)) T.linear() = rpy_deg((*a)[0], (*a)[1], (*a)[2]);
  return z_given;
}

ShapeSpec read_shape(Reader& r, const YAML::Node& n, const std::string& ctx, const std::string& type) {
  ShapeSpec s;
  const auto req = detail::required_params(type);
  auto needs = [&](const std::string& k) { return std::find(req.begin(), req.end(), k) != req.end(); };
  if (auto v = r.list(n, "size", ctx, 3, 3)) {
    s.size = Vec3((*v)[0], (*v)[1], (*v)[2]);
    if ((s.size.array() <= 0).any()) r.error(n["size"].Mark(), "'size' of " + ctx + " is not positive", "expected three positive lengths");
  } else if (needs("size") && !n["size"]) {
    r.error(n.Mark(), ctx + " has no 'size'", "expected 'size: [x, y, z]' in metres");
  }
  s.radius = r.positive(n, "radius", ctx, 0.03, needs("radius"));
  s.height = r.positive(n, "height", ctx, 0.08, needs("height"));
  s.thickness = r.positive(n, "thickness", ctx, 0.005, needs("thickness"));
  s.length = r.positive(n, "length", ctx, 0.2, needs("length"));
  if (auto l = r.number(n, "levels", ctx)) {
    if (*l < 1 || *l > 6 || *l != std::floor(*l)) r.error(n["levels"].Mark(), "'levels' of " + ctx + " is " + Reader::fmt(*l), "expected an integer 1..6");
    else s.levels = static_cast<int>(*l);
  }
  if (n["back"]) {
    try {
      s.back = n["back"].as<bool>();
    } catch (const YAML::Exception&) {
      r.error(n["back"].Mark(), "'back' of " + ctx + " is not a boolean", "expected true or false");
    }
  }
  if ((type == "cup" || type == "mug") && s.thickness >= s.radius)
    r.error(n["thickness"] ? n["thickness"].Mark() : n.Mark(), "wall of " + ctx + " is thicker than its radius", "expected thickness < radius");
  if (type == "mesh" || n["file"]) {
    if (auto f = r.text(n, "file", ctx, type == "mesh")) {
      const std::filesystem::path path = r.base() / *f;
      const std::string ext = [&] {
        std::string e = std::filesystem::path(*f).extension().string();
        for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        return e;
      }();
      const std::filesystem::path rel = std::filesystem::path(*f).lexically_normal();
      const bool escapes = std::filesystem::path(*f).is_absolute() || rel.empty() || *rel.begin() == "..";
      Vec3 scale = Vec3::Ones();
      if (n["scale"] && n["scale"].IsScalar()) {
        scale = Vec3::Constant(r.positive(n, "scale", ctx, 1.0, false));
      } else if (auto sc = r.list(n, "scale", ctx, 3, 3)) {
        scale = Vec3((*sc)[0], (*sc)[1], (*sc)[2]);
      }
      std::error_code ec;
      if (escapes) {
        r.error(n["file"].Mark(), "mesh file '" + *f + "' of " + ctx + " is outside the scene's folder",
                "expected a path relative to the scene file, inside its folder");
      } else if (ext != ".obj" && ext != ".stl" && ext != ".ply") {
        r.error(n["file"].Mark(), "mesh file '" + *f + "' of " + ctx + " has an unsupported format",
                "expected an OBJ, STL or PLY file (.obj, .stl, .ply)");
      } else if (!std::filesystem::exists(path)) {
        r.error(n["file"].Mark(), "mesh file '" + *f + "' of " + ctx + " does not exist",
                "expected an OBJ, STL or PLY file (relative to the scene file)");
      } else if (!std::filesystem::is_regular_file(path)) {
        r.error(n["file"].Mark(), "mesh file '" + *f + "' of " + ctx + " is not a regular file",
                "expected an OBJ, STL or PLY file, not a folder, FIFO or device");
      } else if (std::filesystem::file_size(path, ec) > kMaxMeshBytes) {
        r.error(n["file"].Mark(), "mesh file '" + *f + "' of " + ctx + " is larger than " +
                                      std::to_string(kMaxMeshBytes >> 20) + " MiB",
                "expected a smaller mesh");
      } else {
        try {
          s.mesh = detail::load_mesh_file(path, scale);
        } catch (const std::exception& e) {
          r.error(n["file"].Mark(), "mesh file '" + *f + "' of " + ctx + " cannot be read (" + e.what() + ")",
                  "expected an OBJ, STL or PLY file with triangles");
        }
      }
    }
  }
  return s;
}

const std::vector<std::string> kShapeKeys{"size", "radius", "height", "thickness", "length", "levels", "back", "file", "scale"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<Part> read_composite(Reader& r, const YAML::Node& n, const std::string& ctx, const Material& m) {
  std::vector<Part> parts;
  const YAML::Node ps = n["parts"];
  if (!ps || !ps.IsSequence() || ps.size() == 0) {
    r.error(ps ? ps.Mark() : n.Mark(), ctx + " has no list of parts", "expected 'parts:' with at least one entry");
    return parts;
  }
  static const std::vector<std::string> shapes{"box", "cylinder", "sphere", "capsule", "tube", "mesh"};
  std::set<std::string> names;
  for (const auto& p : ps) {
    if (!r.is_map(p, "part of " + ctx)) continue;
    r.check_keys(p, with({"name", "shape", "position", "rpy", "yaw", "material"}, kShapeKeys), "part of " + ctx);
    const std::string name = r.text(p, "name", "part of " + ctx, true).value_or("");
    const std::string pctx = "part '" + name + "' of " + ctx;
    if (!name.empty() && !names.insert(name).second) r.error(p["name"].Mark(), "duplicate " + pctx, "expected unique part names");
    const std::string shape = r.text(p, "shape", pctx, true).value_or("");
    if (!shape.empty() && std::find(shapes.begin(), shapes.end(), shape) == shapes.end()) {
      r.error(p["shape"].Mark(), "unknown shape '" + shape + "' of " + pctx, expected_one_of(shape, shapes));
      continue;
    }
    const std::string as_type = shape == "tube" ? "cup" : shape;
    ShapeSpec s = read_shape(r, p, pctx, as_type);
    Primitive prim = detail::make_primitive(shape, s);
    Pose T;
    read_pose(r, p, pctx, T, false);
    prim.local = T;
    parts.push_back({name, read_material(r, p["material"], pctx, m), {prim}});
  }
  return parts;
}

Material default_material(const std::string& name, BodyKind kind) {
  Material m;
  std::size_t h = std::hash<std::string>{}(name);
  if (kind == BodyKind::Table) {
    m.color = {170, 130, 90};
    m.color2 = {120, 85, 55};
    m.texture = TextureKind::Wood;
    m.scale = 0.05;
  } else if (kind == BodyKind::Occluder) {
    m.color = {200, 200, 195};
    m.color2 = {150, 150, 150};
    m.texture = TextureKind::Noise;
    m.scale = 0.03;
  } else {
    m.color = {static_cast<std::uint8_t>(60 + h % 180), static_cast<std::uint8_t>(60 + (h >> 8) % 180),
               static_cast<std::uint8_t>(60 + (h >> 16) % 180)};
    m.color2 = {static_cast<std::uint8_t>(m.color[0] / 2), static_cast<std::uint8_t>(m.color[1] / 2),
                static_cast<std::uint8_t>(m.color[2] / 2)};
    m.texture = TextureKind::Dots;
    m.scale = 0.015;
  }
  return m;
}

void read_body(Reader& r, const YAML::Node& n, BodyKind kind, Scene& scene, std::set<std::string>& names) {
  const char* what = kind == BodyKind::Object ? "object" : "occluder";
  if (!r.is_map(n, what)) return;
  Body b;
  b.kind = kind;
  b.where = Reader::pos(n);
  b.name = r.text(n, "name", what, true).value_or("");
  const std::string ctx = std::string(what) + " '" + b.name + "'";
  r.check_keys(n, with({"name", "type", "position", "yaw", "rpy", "mass", "friction", "material", "parts", "known"}, kShapeKeys), ctx);
  if (!b.name.empty() && (b.name.find('.') != std::string::npos))
    r.error(n["name"].Mark(), ctx + " has a '.' in its name", "expected a name without '.' (it separates parts)");
  if (!b.name.empty() && !names.insert(b.name).second) r.error(n["name"].Mark(), "duplicate name '" + b.name + "'", "expected unique names");
  b.type = r.text(n, "type", ctx, true).value_or("");
  const auto& types = kind == BodyKind::Object ? detail::object_types() : detail::occluder_types();
  if (!b.type.empty() && std::find(types.begin(), types.end(), b.type) == types.end()) {
    r.error(n["type"].Mark(), "unknown " + std::string(what) + " type '" + b.type + "'", expected_one_of(b.type, types));
    return;
  }
  if (b.type.empty()) return;
  b.rest_on_support = !read_pose(r, n, ctx, b.pose, true);
  if (auto m = r.number(n, "mass", ctx)) {
    if (*m <= 0) r.error(n["mass"].Mark(), (*m < 0 ? "negative mass " : "zero mass ") + Reader::fmt(*m) + " of " + ctx, "expected a positive mass in kg");
    else b.mass = *m;
  }
  if (auto f = r.number(n, "friction", ctx)) {
    if (*f < 0 || *f > 5) r.error(n["friction"].Mark(), "friction " + Reader::fmt(*f) + " of " + ctx, "expected a coefficient in 0..5");
    else b.friction = *f;
  }
  if (n["known"]) {
    if (kind == BodyKind::Object) {
      r.error(n["known"].Mark(), ctx + " is marked 'known'", "expected 'known' only on occluders (fixed furniture the robot has a model of); objects are found by the method");
    } else {
      try {
        b.known = n["known"].as<bool>();
      } catch (const YAML::Exception&) {
        r.error(n["known"].Mark(), "'known' of " + ctx + " is not a boolean", "expected true or false");
      }
    }
  }
  const Material m = read_material(r, n["material"], ctx, default_material(b.name, kind));
  if (b.type == "composite") {
    b.parts = read_composite(r, n, ctx, m);
  } else {
    if (n["parts"]) r.error(n["parts"].Mark(), ctx + " of type '" + b.type + "' lists parts", "expected parts only for type 'composite'");
    const ShapeSpec s = read_shape(r, n, ctx, b.type);
    b.parts = detail::build_parts(b.type, s, m, b.container);
  }
  scene.bodies.push_back(std::move(b));
}

void read_table(Reader& r, const YAML::Node& n, Scene& scene) {
  Body t;
  t.name = "table";
  t.type = "table";
  t.kind = BodyKind::Table;
  Vec3 size(0.8, 1.2, 0.04);
  Eigen::Vector2d at(0.55, 0.0);
  Material m = default_material("table", BodyKind::Table);
  if (n) {
    t.where = Reader::pos(n);
    if (r.is_map(n, "table")) {
      r.check_keys(n, {"size", "position", "material", "friction"}, "table");
      if (auto s = r.list(n, "size", "table", 3, 3)) {
        size = Vec3((*s)[0], (*s)[1], (*s)[2]);
        if ((size.array() <= 0).any()) r.error(n["size"].Mark(), "'size' of table is not positive", "expected three positive lengths");
      }
      if (auto p = r.list(n, "position", "table", 2, 2)) at = Eigen::Vector2d((*p)[0], (*p)[1]);
      if (auto f = r.number(n, "friction", "table")) t.friction = *f;
      m = read_material(r, n["material"], "table", m);
    }
  }
  Primitive top;
  top.kind = PrimitiveKind::Box;
  top.extents = size;
  t.parts.push_back({"top", m, {top}});
  t.pose.translation() = Vec3(at.x(), at.y(), -0.5 * size.z());  // top surface at z = 0
  scene.bodies.insert(scene.bodies.begin(), std::move(t));
}

void read_camera(Reader& r, const YAML::Node& n, Scene& scene) {
  scene.intrinsics = d435i_intrinsics();
  scene.T_base_camera = look_at(Vec3(0.0, 0.0, 0.6), Vec3(0.55, 0.0, 0.0));
  if (!n) return;
  if (!r.is_map(n, "camera")) return;
  r.check_keys(n, {"position", "look_at", "rpy", "intrinsics"}, "camera");
  auto p = r.list(n, "position", "camera", 3, 3);
  if (!p && !n["position"]) r.error(n.Mark(), "camera has no 'position'", "expected 'position: [x, y, z]' in the base frame");
  const Vec3 eye = p ? Vec3((*p)[0], (*p)[1], (*p)[2]) : Vec3(0, 0, 0.6);
  if (n["look_at"] && n["rpy"]) r.error(n["rpy"].Mark(), "camera has both 'look_at' and 'rpy'", "expected only one of them");
  if (auto t = r.list(n, "look_at", "camera", 3, 3)) {
    const Vec3 target((*t)[0], (*t)[1], (*t)[2]);
    if ((target - eye).norm() < 1e-6) r.error(n["look_at"].Mark(), "camera looks at its own position", "expected a distinct point");
    else scene.T_base_camera = look_at(eye, target);
  } else if (auto a = r.list(n, "rpy", "camera", 3, 3)) {
    scene.T_base_camera.linear() = rpy_deg((*a)[0], (*a)[1], (*a)[2]);
    scene.T_base_camera.translation() = eye;
  } else {
    r.error(n.Mark(), "camera has no orientation", "expected 'look_at: [x, y, z]' or 'rpy: [r, p, y]' (optical frame, deg)");
  }
  if (const YAML::Node k = n["intrinsics"]) {
    if (!r.is_map(k, "camera intrinsics")) return;
    r.check_keys(k, {"width", "height", "fx", "fy", "cx", "cy", "min_depth", "max_depth"}, "camera intrinsics");
    auto& K = scene.intrinsics;
    // An image size beyond the limit would end in a bare allocation failure later.
    for (const char* key : {"width", "height"}) {
      const double v = r.positive(k, key, "camera intrinsics", std::string(key) == "width" ? K.width : K.height, false);
      if (v > kMaxImageSide || v != std::floor(v)) {
        r.error(k[key].Mark(), std::string("camera ") + key + " is " + Reader::fmt(v),
                "expected a whole number of pixels, at most " + std::to_string(kMaxImageSide));
        continue;
      }
      (std::string(key) == "width" ? K.width : K.height) = static_cast<int>(v);
    }
    K.fx = r.positive(k, "fx", "camera intrinsics", K.fx, false);
    K.fy = r.positive(k, "fy", "camera intrinsics", K.fy, false);
    K.cx = r.positive(k, "cx", "camera intrinsics", K.cx, false);
    K.cy = r.positive(k, "cy", "camera intrinsics", K.cy, false);
    K.min_depth = r.positive(k, "min_depth", "camera intrinsics", K.min_depth, false);
    K.max_depth = r.positive(k, "max_depth", "camera intrinsics", K.max_depth, false);
    if (K.min_depth >= K.max_depth) r.error(k.Mark(), "camera min_depth is not below max_depth", "expected min_depth < max_depth");
  }
}

void read_lights(Reader& r, const YAML::Node& n, Scene& scene) {
  if (!n) {
    scene.lights = {{Light::Type::Ambient, {}, {}, 0.35},
                    {Light::Type::Directional, Vec3(0.3, 0.4, -1.0).normalized(), {}, 0.55},
                    {Light::Type::Point, {}, Vec3(0.3, -0.4, 1.2), 0.25}};
    return;
  }
  if (!n.IsSequence()) {
    r.error(n.Mark(), "lights is not a list", "expected a list of lights");
    return;
  }
  for (const auto& l : n) {
    if (!r.is_map(l, "light")) continue;
    r.check_keys(l, {"type", "direction", "position", "intensity"}, "light");
    Light light;
    const std::string type = r.text(l, "type", "light", true).value_or("");
    if (type == "ambient") light.type = Light::Type::Ambient;
    else if (type == "directional") light.type = Light::Type::Directional;
    else if (type == "point") light.type = Light::Type::Point;
    else if (!type.empty()) r.error(l["type"].Mark(), "unknown light type '" + type + "'", expected_one_of(type, {"ambient", "directional", "point"}));
    if (auto d = r.list(l, "direction", "light", 3, 3)) {
      light.direction = Vec3((*d)[0], (*d)[1], (*d)[2]);
      if (light.direction.norm() < 1e-9) r.error(l["direction"].Mark(), "light direction is zero", "expected a non-zero vector");
      else light.direction.normalize();
    }
    if (auto p = r.list(l, "position", "light", 3, 3)) light.position = Vec3((*p)[0], (*p)[1], (*p)[2]);
    light.intensity = r.positive(l, "intensity", "light", 1.0, false);
    scene.lights.push_back(light);
  }
}

const std::vector<std::string> kActions{"pick_and_place", "move", "put_into", "cover", "take_out"};

void read_events(Reader& r, const YAML::Node& n, Scene& scene) {
  if (!n) return;
  if (!n.IsSequence()) {
    r.error(n.Mark(), "events is not a list", "expected a list of events");
    return;
  }
  if (n.size() > kMaxEvents) {
    // Each event is seconds of rendered RGB-D video held in memory.
    r.error(n.Mark(), "the history has " + std::to_string(n.size()) + " events",
            "expected at most " + std::to_string(kMaxEvents));
    return;
  }
  for (const auto& e : n) {
    if (!r.is_map(e, "event")) continue;
    r.check_keys(e, {"action", "object", "other", "to", "yaw"}, "event");
    EventSpec ev;
    ev.where = Reader::pos(e);
    ev.action = r.text(e, "action", "event", true).value_or("");
    ev.object = r.text(e, "object", "event", true).value_or("");
    ev.other = r.text(e, "other", "event", false).value_or("");
    if (auto t = r.list(e, "to", "event", 2, 2)) ev.to = Eigen::Vector2d((*t)[0], (*t)[1]);
    if (auto y = r.number(e, "yaw", "event")) ev.yaw_deg = *y;
    const std::string ctx = "event '" + ev.action + "'";
    if (!ev.action.empty() && std::find(kActions.begin(), kActions.end(), ev.action) == kActions.end()) {
      r.error(e["action"].Mark(), "unknown action '" + ev.action + "'", expected_one_of(ev.action, kActions));
      continue;
    }
    if (!ev.object.empty()) {
      const int i = scene.find(ev.object);
      if (i < 0) r.error(e["object"].Mark(), ctx + " on unknown object '" + ev.object + "'", "expected the name of an object of this scene");
      else if (scene.bodies[i].kind != BodyKind::Object)
        r.error(e["object"].Mark(), ctx + " moves '" + ev.object + "', which is fixed", "expected a movable object, not a table or occluder");
      else if (ev.action == "cover" && !scene.bodies[i].container)
        r.error(e["object"].Mark(), "'" + ev.object + "' cannot cover anything", "expected an open-top object (cup or mug) that is turned over");
    }
    const bool needs_other = ev.action == "put_into" || ev.action == "cover" || ev.action == "take_out";
    if (needs_other && ev.other.empty()) r.error(e.Mark(), ctx + " has no 'other'", "expected the other object of the event");
    if (!ev.other.empty()) {
      const int j = scene.find(ev.other);
      if (j < 0) r.error(e["other"].Mark(), ctx + " refers to unknown '" + ev.other + "'", "expected the name of an object or occluder of this scene");
      else if ((ev.action == "put_into" || ev.action == "take_out") && !scene.bodies[j].container)
        r.error(e["other"].Mark(), "'" + ev.other + "' is not a container", "expected a basket, cup or mug");
      else if (ev.other == ev.object) r.error(e["other"].Mark(), ctx + " relates '" + ev.object + "' to itself", "expected another object");
    }
    const bool needs_to = ev.action == "pick_and_place" || ev.action == "move" || ev.action == "take_out";
    if (needs_to && !ev.to) r.error(e.Mark(), ctx + " has no destination", "expected 'to: [x, y]' on the table");
    scene.events.push_back(ev);
  }
}

void read_queries(Reader& r, const YAML::Node& n, Scene& scene) {
  if (!n) return;
  if (!n.IsSequence()) {
    r.error(n.Mark(), "queries is not a list", "expected a list of queries");
    return;
  }
  std::set<std::string> ids;
  for (const auto& q : n) {
    if (!r.is_map(q, "query")) continue;
    r.check_keys(q, {"id", "instruction", "target", "expect"}, "query");
    Query query;
    query.where = Reader::pos(q);
    query.id = r.text(q, "id", "query", true).value_or("");
    if (!query.id.empty() && !ids.insert(query.id).second) r.error(q["id"].Mark(), "duplicate query id '" + query.id + "'", "expected unique ids");
    query.instruction = r.text(q, "instruction", "query '" + query.id + "'", true).value_or("");
    const std::string target = r.text(q, "target", "query '" + query.id + "'", true).value_or("");
    if (auto ex = r.text(q, "expect", "query '" + query.id + "'", false)) {
      if (*ex == "visible") query.expect_visible = true;
      else if (*ex == "hidden") query.expect_visible = false;
      else r.error(q["expect"].Mark(), "unknown expectation '" + *ex + "'", "expected 'visible' or 'hidden'");
    }
    if (!target.empty()) {
      const auto dot = target.find('.');
      query.target_object = target.substr(0, dot);
      if (dot != std::string::npos) query.target_part = target.substr(dot + 1);
      const int i = scene.find(query.target_object);
      if (i < 0 || scene.bodies[i].kind != BodyKind::Object) {
        std::vector<std::string> objs;
        for (const auto& b : scene.bodies)
          if (b.kind == BodyKind::Object) objs.push_back(b.name);
        r.error(q["target"].Mark(), "query target '" + query.target_object + "' does not exist", expected_one_of(query.target_object, objs));
      } else if (!query.target_part.empty() && scene.bodies[i].part_index(query.target_part) < 0) {
        std::vector<std::string> parts;
        for (const auto& p : scene.bodies[i].parts) parts.push_back(p.name);
        r.error(q["target"].Mark(), "'" + query.target_object + "' has no part '" + query.target_part + "'",
                "expected a part of it: " + join(parts));
      }
    }
    scene.queries.push_back(query);
  }
}

// yaml-cpp keeps both entries of a repeated key and answers with the first: the
// second would be silently ignored. Aliased nodes are visited once.
void report_duplicate_keys(Reader& r, const YAML::Node& n, std::set<int>& seen) {
  if (!n.IsMap() && !n.IsSequence()) return;
  if (!seen.insert(n.Mark().pos).second) return;  // an alias of a collection already checked
  if (n.IsSequence()) {
    for (const auto& c : n) report_duplicate_keys(r, c, seen);
    return;
  }
  std::set<std::string> keys;
  for (const auto& kv : n) {
    if (kv.first.IsScalar() && !keys.insert(kv.first.Scalar()).second)
      r.error(kv.first.Mark(), "duplicate key '" + kv.first.Scalar() + "'", "expected each key once per mapping");
    report_duplicate_keys(r, kv.second, seen);
  }
}
void report_duplicate_keys(Reader& r, const YAML::Node& root) {
  std::set<int> seen;
  report_duplicate_keys(r, root, seen);
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& name, const std::filesystem::path& base_dir) {
  Reader r(name, base_dir);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    r.error(e.mark, "YAML syntax error: " + e.msg, "expected well-formed YAML");
    throw SceneError("invalid scene " + name + ":\n" + r.problems().front(), r.problems());
  }
  Scene scene;
  if (!within_node_budget(root)) {
    r.error(root.Mark(), "the scene has more than " + std::to_string(kMaxSceneNodes) +
                             " YAML nodes with aliases expanded, or nests deeper than 100",
            "expected a smaller scene (an alias bomb?)");
    throw SceneError("invalid scene " + name + ":\n" + r.problems().front(), r.problems());
  }
  report_duplicate_keys(r, root);
  if (!root.IsMap()) {
    r.error(root.Mark(), "the scene is not a mapping", "expected top-level keys such as 'objects:'");
  } else {
    r.check_keys(root, {"name", "description", "seed", "fps", "table", "camera", "lights", "occluders", "objects", "events", "queries"}, "scene");
    scene.name = r.text(root, "name", "scene", false).value_or(std::filesystem::path(name).stem().string());
    if (auto s = r.number(root, "seed", "scene")) {
      if (*s < 0) r.error(root["seed"].Mark(), "negative seed", "expected a non-negative integer");
      else scene.seed = static_cast<std::uint64_t>(*s);
    }
    scene.fps = r.positive(root, "fps", "scene", 15.0, false);
    if (scene.fps > kMaxFps) {
      r.error(root["fps"].Mark(), "'fps' of scene is " + Reader::fmt(scene.fps), "expected at most " + Reader::fmt(kMaxFps));
      scene.fps = 15.0;
    }
    read_camera(r, root["camera"], scene);
    read_lights(r, root["lights"], scene);
    std::set<std::string> names{"table"};
    for (const char* key : {"occluders", "objects"}) {
      const YAML::Node list = root[key];
      if (!list) continue;
      if (!list.IsSequence()) {
        r.error(list.Mark(), std::string(key) + " is not a list", "expected a list of bodies");
        continue;
      }
      for (const auto& b : list) read_body(r, b, std::string(key) == "objects" ? BodyKind::Object : BodyKind::Occluder, scene, names);
    }
    read_table(r, root["table"], scene);
    if (!root["objects"]) r.error(root.Mark(), "the scene has no objects", "expected an 'objects:' list");
    read_events(r, root["events"], scene);
    read_queries(r, root["queries"], scene);
    // Where the bodies are and whether the events fit: only once every entry read well.
    if (r.problems().empty()) {
      for (const auto& p : detail::placement_problems(scene)) r.error(p.where, p.what, p.expected);
      for (const auto& p : detail::event_fit_problems(scene)) r.error(p.where, p.what, p.expected);
    }
  }
  if (!r.problems().empty()) {
    std::string msg = "invalid scene " + name + " (" + std::to_string(r.problems().size()) + " problems):";
    for (const auto& p : r.problems()) msg += "\n" + p;
    throw SceneError(msg, r.problems());
  }
  return scene;
}

Scene load_scene(const std::filesystem::path& path) {
  // Only regular files of bounded size: a FIFO would block, a device never end.
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  const auto fail = [&](const std::string& what, const std::string& expected) {
    const std::string m = path.string() + ":1:1: error: " + what + ", " + expected;
    return SceneError(m, {m});
  };
  if (std::filesystem::is_directory(st)) throw fail("the scene path is a folder", "expected a YAML file");
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
    throw fail("the scene path is not a regular file (a FIFO, socket or device)", "expected a YAML file");
  if (std::filesystem::exists(st) && std::filesystem::file_size(path, ec) > kMaxSceneBytes)
    throw fail("the scene file is larger than " + std::to_string(kMaxSceneBytes >> 20) + " MiB", "expected a smaller file");
  std::ifstream in(path);
  if (!in) throw SceneError(path.string() + ":1:1: error: cannot open the scene file, expected a readable YAML file",
                            {path.string() + ":1:1: error: cannot open the scene file, expected a readable YAML file"});
  std::stringstream ss;
  ss << in.rdbuf();
  Scene s = parse_scene(ss.str(), path.string(), path.parent_path());
  s.source = path;
  return s;
}

}  // namespace bcse::world
