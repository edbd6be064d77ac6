// Procedural scene generator. A candidate scene is written as YAML, loaded back through the
// validating loader, played, and kept only if its queries see (or miss) their targets as the
// kind demands; otherwise the next attempt is drawn.
#include <bcse/framework/data_dir.hpp>
#include <bcse/world/ground_truth.hpp>
#include <bcse/world/outputs.hpp>
#include <bcse/world/world.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace bcse::world {

SceneKind parse_scene_kind(const std::string& kind) {
  if (kind == "visible") return SceneKind::Visible;
  if (kind == "occluded") return SceneKind::Occluded;
  if (kind == "heavy_occlusion") return SceneKind::HeavyOcclusion;
  throw std::invalid_argument("unknown scene kind '" + kind + "', expected visible, occluded or heavy_occlusion");
}

const char* to_string(SceneKind kind) {
  switch (kind) {
    case SceneKind::Visible: return "visible";
    case SceneKind::Occluded: return "occluded";
    case SceneKind::HeavyOcclusion: return "heavy_occlusion";
  }
  return "?";
}

namespace {

struct Rng {
  std::mt19937_64 g;
  explicit Rng(std::uint64_t seed) : g(seed) {}
  // Our own mapping from raw bits: std distributions differ between standard libraries.
  double uniform(double a, double b) { return a + (b - a) * (static_cast<double>(g() >> 11) / 9007199254740992.0); }
  int index(int n) { return static_cast<int>(g() % static_cast<std::uint64_t>(n)); }
};

struct Colour {
  const char* name;
  int r, g, b;
};
const Colour kColours[] = {{"red", 200, 40, 40},   {"blue", 40, 70, 200},  {"green", 40, 160, 60}, {"yellow", 230, 200, 40},
                           {"orange", 240, 130, 30}, {"purple", 140, 60, 170}, {"white", 225, 225, 220}, {"pink", 235, 110, 170}};

const char* kKinds[] = {"mug", "cup", "flower", "ball", "can", "block", "pear"};

// Where the arm works (base at the origin): top-down grasps with pre-grasp and a 15 cm lift
// reach to about x = 0.5 m, so objects stay within x 0.22-0.46 m and |y| <= 0.24 m (targets are
// moved within x 0.24-0.44 m, |y| <= 0.2 m).
constexpr double kX0 = 0.22, kX1 = 0.46, kY = 0.24;
// The observation pose, reachable by the arm's IK (robot::reach_observation_pose, checked by
// `bcse scene check --reach` and the shipped-scene tests) and looking over that workspace.
constexpr double kEye[3] = {0.08, -0.1, 0.4}, kLookAt[3] = {0.36, 0.0, 0.0};

struct Obj {
  std::string name, kind;
  Colour colour;
  double x = 0, y = 0, yaw = 0, radius = 0;  // radius: footprint for spacing
  std::string yaml;                          // type-specific keys
  bool container() const { return kind == "mug" || kind == "cup"; }
  std::vector<std::string> parts() const {
    if (kind == "mug") return {"handle"};
    if (kind == "flower") return {"stem", "blossom"};
    return {};
  }
};

struct Occ {
  std::string name, yaml;
  double x = 0, y = 0, radius = 0;  ///< radius: margin around the footprint rectangle
  double hx = 0, hy = 0;            ///< footprint half extents (axis-aligned; 0: a disc of `radius`)
  /// Distance from (px, py) to the footprint rectangle.
  double distance(double px, double py) const {
    const double dx = std::max(0.0, std::abs(px - x) - hx), dy = std::max(0.0, std::abs(py - y) - hy);
    return std::hypot(dx, dy);
  }
};

struct Ev {
  std::string action, object, other;
  std::optional<Eigen::Vector2d> to;
};

struct Q {
  std::string id, instruction, target;
  bool visible = true;
};

Obj make_object(Rng& r, const std::string& kind, const Colour& c, int serial) {
  Obj o;
  o.kind = kind;
  o.colour = c;
  o.name = std::string(c.name) + "_" + kind + (serial ? "_" + std::to_string(serial) : "");
  o.yaw = std::round(r.uniform(-180, 180));
  std::ostringstream y;
  auto tex = [&](const char* t, double s) {
    y << ", material: {color: [" << c.r << ", " << c.g << ", " << c.b << "], color2: [" << c.r / 2 + 100 << ", "
      << c.g / 2 + 100 << ", " << c.b / 2 + 100 << "], texture: " << t << ", scale: " << s << "}";
  };
  if (kind == "mug" || kind == "cup") {
    const double rad = std::round(r.uniform(0.036, 0.046) * 1000) / 1000, h = std::round(r.uniform(0.08, 0.1) * 1000) / 1000;
    y << "type: " << kind << ", radius: " << rad << ", height: " << h << ", thickness: 0.006, mass: 0.25";
    tex(kind == "mug" ? "dots" : "stripes", 0.015);
    o.radius = rad + (kind == "mug" ? 0.03 : 0.0);
  } else if (kind == "flower") {
    y << "type: flower, length: " << std::round(r.uniform(0.16, 0.2) * 1000) / 1000 << ", radius: 0.024, mass: 0.05";
    tex("dots", 0.008);
    o.radius = 0.12;
  } else if (kind == "ball") {
    y << "type: sphere, radius: " << std::round(r.uniform(0.024, 0.032) * 1000) / 1000 << ", mass: 0.1";
    tex("checker", 0.012);
    o.radius = 0.035;
  } else if (kind == "can") {
    y << "type: cylinder, radius: 0.03, height: " << std::round(r.uniform(0.08, 0.11) * 1000) / 1000 << ", mass: 0.2";
    tex("stripes", 0.02);
    o.radius = 0.035;
  } else if (kind == "block") {
    const double s = std::round(r.uniform(0.045, 0.06) * 1000) / 1000;
    y << "type: box, size: [" << s << ", " << s << ", " << s << "], mass: 0.12";
    tex("checker", 0.015);
    o.radius = 0.045;
  } else {
    y << "type: mesh, file: meshes/pear.obj, mass: 0.18";
    tex("noise", 0.01);
    o.radius = 0.04;
  }
  o.yaml = y.str();
  return o;
}

const char* ordinal(std::size_t i, std::size_t n) {
  static const char* words[] = {"first", "second", "third", "fourth"};
  if (i + 1 == n && n > 1) return "last";
  return words[std::min<std::size_t>(i, 3)];
}

std::string verb(const Ev& e) {
  if (e.action == "put_into") return "put into the " + e.other.substr(0, e.other.find('_'));
  if (e.action == "cover") return "used to cover something";
  return "moved";
}

struct Candidate {
  std::string yaml;
  std::vector<Q> queries;
};

class Builder {
 public:
  Builder(std::uint64_t seed, std::uint64_t attempt, SceneKind kind) : r_(seed * 7919 + attempt), kind_(kind), seed_(seed) {}

  Candidate build() {
    switch (kind_) {
      case SceneKind::Visible: visible(); break;
      case SceneKind::Occluded: occluded(); break;
      case SceneKind::HeavyOcclusion: heavy(); break;
    }
    return {emit(), queries_};
  }

 private:
  bool free_at(double x, double y, double rad) const {
    for (const auto& o : objs_)
      if (std::hypot(o.x - x, o.y - y) < o.radius + rad + 0.02) return false;
    for (const auto& o : occs_)
      if (o.distance(x, y) < o.radius + rad + 0.02) return false;
    for (const auto& d : taken_)
      if ((d - Eigen::Vector2d(x, y)).norm() < rad + 0.08) return false;
    return true;
  }

  // A free spot in the camera's view of the table.
  Eigen::Vector2d spot(double rad, double x0 = kX0, double x1 = kX1, double y0 = -kY, double y1 = kY) {
    for (int i = 0; i < 200; ++i) {
      const double x = r_.uniform(x0, x1), y = r_.uniform(y0, y1);
      if (free_at(x, y, rad)) return {x, y};
    }
    std::ostringstream m;
    m << "no free spot of radius " << rad << " in x " << x0 << "-" << x1 << ", y " << y0 << "-" << y1;
    throw std::runtime_error(m.str());
  }

  void place(Obj o, double x0 = kX0, double x1 = kX1) {
    const auto p = spot(o.radius, x0, x1);
    o.x = p.x();
    o.y = p.y();
    objs_.push_back(o);
  }

  // Two of one kind (the distractor) and singles of others.
  void add_objects(const std::vector<std::string>& pairs, int singles) {
    int c = r_.index(8);
    for (const auto& k : pairs)
      for (int i = 0; i < 2; ++i) place(make_object(r_, k, kColours[c++ % 8], 0));
    for (int i = 0; i < singles; ++i) {
      std::string k = kKinds[r_.index(7)];
      bool used = false;
      for (const auto& o : objs_) used |= o.kind == k;
      if (used) continue;
      place(make_object(r_, k, kColours[c++ % 8], 0));
    }
  }

  Obj& obj(const std::string& kind, int which = 0) {
    int n = 0;
    for (auto& o : objs_)
      if (o.kind == kind && n++ == which) return o;
    throw std::logic_error("no " + kind);
  }

  void move_event(const Obj& o, const Eigen::Vector2d& to) {
    events_.push_back({"pick_and_place", o.name, "", to});
    taken_.push_back(to);
  }

  void query_about(std::size_t ev, bool visible, bool part) {
    const Ev& e = events_[ev];
    const Obj* o = nullptr;
    for (const auto& x : objs_)
      if (x.name == e.object) o = &x;
    std::size_t order = 0, n = 0;
    for (std::size_t i = 0; i < events_.size(); ++i)
      if (events_[i].action == e.action) (i < ev ? ++order : 0), ++n;
    std::string what = o->kind, target = o->name;
    const auto parts = o->parts();
    if (part && !parts.empty()) {
      what = "the " + parts[0] + " of the " + o->kind;
      target += "." + parts[0];
    } else {
      what = "the " + o->kind;
    }
    const std::string when = e.action == "pick_and_place" ? std::string("that was moved ") + ordinal(order, n)
                                                           : "that was " + verb(e);
    Q q;
    q.id = "q" + std::to_string(queries_.size() + 1);
    q.instruction = "pick up " + what + " " + when;
    q.target = target;
    q.visible = visible;
    queries_.push_back(q);
  }

  void visible() {
    const char* others[] = {"cup", "ball", "can", "block"};
    add_objects({r_.index(2) ? "mug" : "flower", others[r_.index(4)]}, 1);
    const std::size_t want = 2 + seed_ % 2;
    const int n_events = static_cast<int>(want);
    std::vector<int> order;
    for (std::size_t i = 0; i < objs_.size(); ++i) order.push_back(static_cast<int>(i));
    for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[r_.index(static_cast<int>(i))]);
    for (int i = 0; i < n_events && i < static_cast<int>(order.size()); ++i) {
      const Obj& o = objs_[order[i]];
      move_event(o, spot(o.radius, kX0 + 0.02, kX1 - 0.02, -0.2, 0.2));
    }
    // One query names a part (a handle or a stem) of a moved object that has parts.
    bool part_done = false;
    for (std::size_t i = 0; i < events_.size() && queries_.size() < want; ++i) {
      bool has_parts = false;
      for (const auto& o : objs_) has_parts |= o.name == events_[i].object && !o.parts().empty();
      query_about(i, true, has_parts && !part_done);
      part_done |= has_parts;
    }
  }

  void occluder(const std::string& name, const std::string& yaml, double x, double y, double hx, double hy) {
    Occ o;
    o.name = name;
    o.x = x;
    o.y = y;
    o.hx = hx;
    o.hy = hy;
    o.radius = 0.005;
    o.yaml = yaml;
    occs_.push_back(o);
  }

  // Occluder materials stand out from the wooden table (no wood, no brown).
  static std::string occluder_material(int k) {
    static const char* m[] = {
        "{color: [90, 120, 150], color2: [60, 85, 110], texture: stripes, scale: 0.025}",
        "{color: [205, 205, 195], color2: [150, 150, 140], texture: noise, scale: 0.03}",
        "{color: [70, 140, 130], color2: [40, 95, 90], texture: checker, scale: 0.02}",
        "{color: [150, 150, 170], color2: [100, 100, 125], texture: dots, scale: 0.02}"};
    return m[k % 4];
  }

  void wall(const std::string& name, double x, double y, double len, double h, int material) {
    std::ostringstream s;
    s << "type: wall, size: [0.02, " << len << ", " << h << "], position: [" << x << ", " << y << "]"
      << ", material: " << occluder_material(material);
    occluder(name, s.str(), x, y, 0.01, 0.5 * len);
  }

  void occluded() {
    // Two walls across the view inside the arm's reach; the targets end up right behind them,
    // near enough to a wall's end for a side grasp, and the distractors stay in front.
    const double h = std::round(r_.uniform(0.19, 0.22) * 100) / 100;
    const double xw = std::round(r_.uniform(0.30, 0.32) * 100) / 100;
    const int m = r_.index(4);
    wall("wall_left", xw, 0.12, 0.16, h, m);
    wall("wall_right", xw + 0.01, -0.12, 0.16, h, m + 1);
    const std::vector<std::string> kinds{"mug", "flower", "ball", "can", "block", "pear", "cup"};
    const std::string a = kinds[r_.index(2)], b = kinds[2 + r_.index(5)];  // a has parts (handle, stem)
    int c = r_.index(8);
    for (const auto& k : {a, a, b, b}) {
      Obj o = make_object(r_, k, kColours[c++ % 8], 0);
      const auto p = spot(o.radius, 0.15, 0.27, -0.32, 0.32);
      o.x = p.x();
      o.y = p.y();
      objs_.push_back(o);
    }
    // Targets: one of each pair, carried behind a wall; the other of the pair is moved in front.
    const Obj ta = obj(a, r_.index(2)), tb = obj(b, r_.index(2));
    const double gap = 0.105;  // room for open fingers between the wall and the target
    const double side = r_.index(2) ? 1.0 : -1.0;
    move_event(ta, {xw + (side > 0 ? 0 : 0.01) + gap, side * 0.12 + r_.uniform(-0.02, 0.02)});
    for (const auto& o : objs_)
      if (o.kind == a && o.name != ta.name) {
        move_event(o, spot(o.radius, 0.15, 0.27, -0.32, 0.32));
        break;
      }
    move_event(tb, {xw + (side > 0 ? 0.01 : 0) + gap, -side * 0.12 + r_.uniform(-0.02, 0.02)});
    query_about(0, false, true);
    query_about(2, false, false);
  }

  // A cabinet board placed with its centre height, so that it stands on the table and never rests
  // on a neighbour it touches (bodies without z rest on whatever lies under their footprint).
  // Known furniture: the robot's planning scene holds the cabinet's model (its roof stands above
  // every view the camera takes before the arm moves, so no map could show it in time).
  void board(const std::string& name, const char* type, double x, double y, double z, double sx, double sy, double sz,
             int material) {
    std::ostringstream s;
    s << "type: " << type << ", size: [" << sx << ", " << sy << ", " << sz << "], position: [" << x << ", " << y << ", "
      << z << "], known: true, material: " << occluder_material(material);
    occluder(name, s.str(), x, y, 0.5 * sx, 0.5 * sy);
  }

  void heavy() {
    // A tall cabinet around the target: a roof 0.6 m up hides it from above yet clears the arm
    // over a top-down grasp and its lift (the grasp the method uses); tall sides and back; a low
    // front board hides it from the observation pose. The arm reaches in over the front board,
    // its forearm passing about 0.11 m to the +y side of the target (the wrist's offsets), so the
    // +y side starts behind that, and the wrist's link6 swings 0.1 m to -y in the grasp closing
    // along x, so the -y side stands wider. Only views from the front, steeply over the board,
    // look in. Figures: world/README.md.
    const double xt = std::round(r_.uniform(0.39, 0.41) * 1000) / 1000, yt = std::round(r_.uniform(-0.11, -0.09) * 1000) / 1000;
    const double H = 0.65, hs = H - 0.01, hb = 0.35, hf = 0.2, df = 0.075, dl = 0.09, dr = 0.125, db = 0.1, l0 = -0.05;
    const int m = static_cast<int>(seed_);
    // Sides from the front board's outer face to the back's inner one, the boards between them.
    const double yc = yt + 0.5 * (dl - dr), x0 = xt - df - 0.01, x1 = xt + db - 0.01, xl = xt + l0;
    board("cabinet_back", "wall", xt + db, yc, 0.5 * hb, 0.02, dl + dr + 0.02, hb, m);
    board("cabinet_left", "box", 0.5 * (xl + x1), yt + dl, 0.5 * hs, x1 - xl, 0.02, hs, m + 1);
    board("cabinet_left_low", "box", 0.5 * (x0 + xl), yt + dl, 0.5 * hf, xl - x0, 0.02, hf, m + 1);
    board("cabinet_right", "box", 0.5 * (x0 + x1), yt - dr, 0.5 * hs, x1 - x0, 0.02, hs, m + 1);
    board("cabinet_front", "wall", xt - df, yc, 0.5 * hf, 0.02, dl + dr - 0.02, hf, m + 2);
    board("cabinet_roof", "box", xt + 0.5 * (db - df), yc, H, df + db + 0.04, dl + dr + 0.04, 0.02, m);
    {  // clutter beside the cabinet: a crate on its +y side, behind the arm's way in
      std::ostringstream b;
      const double bx = xt + 0.06, by = yt + dl + 0.1;
      b << "type: box, size: [0.08, 0.12, 0.16], yaw: " << std::round(r_.uniform(-10, 10)) << ", position: [" << bx << ", "
        << by << "], material: " << occluder_material(m + 3);
      occluder("crate", b.str(), bx, by, 0.05, 0.07);
    }
    // Low targets only: a can (8-11 cm) shows over the front board from a third of the views. A
    // pear lifted in none of 7 candidates (no top-down grasp clears the front board and the
    // sides): an attempt that draws one is skipped (the draw stays, so seeds keep their scenes).
    const std::vector<std::string> small{"ball", "block", "pear"};
    const std::string k = small[r_.index(3)];
    if (k == "pear") throw std::runtime_error("a pear in the cabinet has no feasible grasp");
    int c = r_.index(8);
    for (int i = 0; i < 2; ++i) {  // in the observation camera's view, so the history shows the target
      Obj o = make_object(r_, k, kColours[c++ % 8], 0);
      const auto p = spot(o.radius, 0.21, 0.28, -0.08, 0.14);
      o.x = p.x();
      o.y = p.y();
      objs_.push_back(o);
    }
    {
      Obj o = make_object(r_, r_.index(2) ? "mug" : "flower", kColours[c++ % 8], 0);
      const auto p = spot(o.radius, 0.15, 0.27, -0.32, 0.32);
      o.x = p.x();
      o.y = p.y();
      objs_.push_back(o);
    }
    const Obj target = obj(k, r_.index(2));
    move_event(target, {xt, yt});
    const Obj& other = objs_.back();
    move_event(other, spot(other.radius, 0.15, 0.27, -0.32, 0.32));
    query_about(0, false, false);
  }

  std::string emit() const {
    std::ostringstream y;
    y << "# generated by bcse::world::generate_scene(seed " << seed_ << ", " << to_string(kind_) << ")\n";
    y << "name: " << to_string(kind_) << "_" << seed_ << "\nseed: " << seed_ << "\nfps: 15\n";
    y << "table: {size: [0.7, 1.0, 0.04], position: [0.4, 0.0]}\n";
    y << "camera: {position: [" << kEye[0] << ", " << kEye[1] << ", " << kEye[2] << "], look_at: [" << kLookAt[0] << ", "
      << kLookAt[1] << ", " << kLookAt[2] << "]}\n";
    if (!occs_.empty()) {
      y << "occluders:\n";
      for (const auto& o : occs_) y << "  - {name: " << o.name << ", " << o.yaml << "}\n";
    }
    y << "objects:\n";
    for (const auto& o : objs_)
      y << "  - {name: " << o.name << ", " << o.yaml << ", position: [" << o.x << ", " << o.y << "], yaw: " << o.yaw << "}\n";
    y << "events:\n";
    for (const auto& e : events_) {
      y << "  - {action: " << e.action << ", object: " << e.object;
      if (!e.other.empty()) y << ", other: " << e.other;
      if (e.to) y << ", to: [" << std::round(e.to->x() * 1000) / 1000 << ", " << std::round(e.to->y() * 1000) / 1000 << "]";
      y << "}\n";
    }
    y << "queries:\n";
    for (const auto& q : queries_)
      y << "  - {id: " << q.id << ", instruction: \"" << q.instruction << "\", target: " << q.target
        << ", expect: " << (q.visible ? "visible" : "hidden") << "}\n";
    return y.str();
  }

  Rng r_;
  SceneKind kind_;
  std::uint64_t seed_;
  std::vector<Obj> objs_;
  std::vector<Occ> occs_;
  std::vector<Ev> events_;
  std::vector<Q> queries_;
  std::vector<Eigen::Vector2d> taken_;
};

// Can some camera on a ring around the target see it? (So a search can succeed.) `steep` adds
// rings at 65 and 75 deg: a target in a cabinet shows only over its front board.
bool seen_from_some_view(World& w, const TargetTruth& t, bool steep) {
  RenderOptions o;
  o.depth_noise = false;
  o.color = false;
  const std::vector<double> rings = steep ? std::vector<double>{15.0, 30.0, 50.0, 65.0, 75.0} : std::vector<double>{15.0, 30.0, 50.0};
  for (double el : rings)
    for (int a = 0; a < 12; ++a) {
      const double az = 2 * M_PI * a / 12, e = el * M_PI / 180;
      const Vec3 eye = t.box.center + 0.45 * Vec3(std::cos(e) * std::cos(az), std::cos(e) * std::sin(az), std::sin(e));
      if (eye.x() < 0.05) continue;  // behind the robot base
      const RenderResult r = w.render(look_at(eye, t.box.center), o);
      const std::size_t px = t.part_id ? count_pixels(r.part, t.part_id) : count_pixels(r.instance, t.instance_id);
      if (px >= 20) return true;
    }
  return false;
}

}  // namespace

std::filesystem::path generate_scene(std::uint64_t seed, SceneKind kind, const std::filesystem::path& out_dir,
                                     const SceneAcceptor& accept, int attempts) {
  std::filesystem::create_directories(out_dir / "meshes");
  const std::filesystem::path mesh = out_dir / "meshes" / "pear.obj";
  if (!std::filesystem::exists(mesh))
    std::filesystem::copy_file(data_file("scenes/meshes/pear.obj"), mesh);  // share/bcse of the install or build tree
  const std::filesystem::path path = out_dir / (std::string(to_string(kind)) + "_" + std::to_string(seed) + ".yaml");
  std::string last_problem;
  for (std::uint64_t attempt = 0; attempt < static_cast<std::uint64_t>(std::max(1, attempts)); ++attempt) {
    Candidate c;
    try {
      c = Builder(seed, attempt, kind).build();
    } catch (const std::runtime_error& e) {
      last_problem = e.what();
      continue;
    }
    if (std::getenv("BCSE_GENERATOR_DEBUG")) std::ofstream(out_dir / ("attempt_" + std::to_string(attempt) + ".yaml")) << c.yaml;
    std::shared_ptr<const Scene> scene;
    try {
      scene = std::make_shared<const Scene>(parse_scene(c.yaml, path.string(), out_dir));
    } catch (const SceneError& e) {  // e.g. bodies placed inside each other: another attempt
      last_problem = e.problems().empty() ? e.what() : e.problems().front();
      continue;
    }
    World world(*scene);
    HistoryOptions ho;
    ho.render.seed = seed;
    ho.render_video = false;  // only the last frame decides
    auto history = std::make_shared<const History>(world.play_history(ho));
    GroundTruth gt(scene, history);
    bool ok = true;
    for (const auto& q : scene->queries) {
      const std::size_t px = gt.target_pixels(q.id, gt.frame_count() - 1);
      const bool want = q.expect_visible.value_or(true);
      if (want ? px < 60 : px > 0) ok = false, last_problem = q.id + " has " + std::to_string(px) + " pixels";
      if (!ok) break;
      const TargetTruth t = gt.target(q.id);
      if (!want && !seen_from_some_view(world, t, kind == SceneKind::HeavyOcclusion)) ok = false, last_problem = q.id + " is seen from no view";
      // heavy_occlusion: the top view, the hemisphere share and the grasp are the arm's check
      // (`bcse scene generate` passes `scene check --reach --heavy` as the acceptor).
      if (!ok) break;
    }
    if (!ok) continue;
    {
      std::ofstream out(path);
      out << c.yaml;
      if (!out) throw std::runtime_error("cannot write " + path.string());
    }
    if (accept) {
      const std::string problem = accept(path);
      if (!problem.empty()) {
        last_problem = problem;
        std::filesystem::remove(path);
        continue;
      }
    }
    return path;
  }
  throw NoValidScene("generate_scene(" + std::to_string(seed) + ", " + to_string(kind) + "): no valid scene in " +
                           std::to_string(attempts) + " attempts (last: " + last_problem + ")");
}

}  // namespace bcse::world
