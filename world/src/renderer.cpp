// Embree ray caster: 4x4 pixel packets (rtcIntersect16), TBB over 8-row bands.
// Each body is an Embree instance of its own scene, so moving a body only changes a transform.
#include "texture.hpp"

#include <bcse/world/renderer.hpp>

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bcse::world {

namespace {

// Without native 16-wide kernels (a CPU without AVX-512) Embree traces a packet through
// its ray-stream filter, which ignores the valid mask and skips only rays with
// tnear > tfar; an inactive lane must therefore be a well-formed empty ray, never
// uninitialised stack (Embree's assertion on non-finite rays aborts otherwise).
void set_inactive(RTCRay16& r, int k) {
  r.org_x[k] = r.org_y[k] = r.org_z[k] = 0.f;
  r.dir_x[k] = r.dir_y[k] = 0.f;
  r.dir_z[k] = 1.f;
  r.tnear[k] = 1.f;
  r.tfar[k] = 0.f;
  r.time[k] = 0.f;
  r.mask[k] = 0u;
  r.id[k] = static_cast<unsigned>(k);
  r.flags[k] = 0;
}

struct PartGeom {
  std::vector<Eigen::Vector3f> v;
  std::vector<Eigen::Vector3i> t;
  std::vector<Eigen::Vector3f> n;  // unit face normals, local frame
  Material material;
  detail::Albedo albedo{Material{}};  // of `material`
  std::uint16_t part_id = 0;
};

struct RBody {
  RTCScene scene = nullptr;
  RTCGeometry instance = nullptr;
  std::vector<PartGeom> parts;
  std::uint16_t instance_id = 0;
  Eigen::Affine3d T = Eigen::Affine3d::Identity();
  Eigen::Matrix3f R = Eigen::Matrix3f::Identity();  // linear part
  Eigen::Matrix3f N = Eigen::Matrix3f::Identity();  // normal matrix (inverse transpose)
  Eigen::Affine3f Tf = Eigen::Affine3f::Identity();
  Eigen::AlignedBox3d local_bounds;  // of every vertex; empty for a body without triangles
  bool visible = true;
};

// The previous render's ideal pixels (before the sensor model) and what they were rendered from.
struct PixelCache {
  bool valid = false;
  Eigen::Matrix4d camera = Eigen::Matrix4d::Zero();
  CameraIntrinsics K;
  bool color = false, shadows = false, surface = false;
  std::vector<Eigen::Matrix4f> poses;  // per render body
  std::vector<bool> visible;
  ColorImage rgb;
  DepthImage depth;
  MaskImage instance, part;
  IdealSurface surf;
  // With sun shadows: what a pixel's colour needs when only its shadow ray may have changed.
  struct Shade {
    float org[3];     // the shadow ray's origin
    float lit, dark;  // the light sum with the sun seen and with it occluded
    float albedo[3];
  };
  std::vector<Shade> shade;
  std::vector<std::uint8_t> cast;  // 1: the pixel casts a shadow ray
};

bool same_intrinsics(const CameraIntrinsics& a, const CameraIntrinsics& b) {
  return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy && a.cx == b.cx && a.cy == b.cy;
}

}  // namespace

struct Renderer::Impl {
  RTCDevice device = nullptr;
  RTCScene top = nullptr;
  std::vector<RBody> bodies;
  std::vector<Light> lights;
  std::size_t hand_first = 0;  // palm, forearm, upper arm
  bool dirty = true;
  std::size_t triangles = 0;
  PixelCache cache;
  double traced_fraction = 1;

  ~Impl() {
    for (auto& b : bodies) {
      if (b.instance) rtcReleaseGeometry(b.instance);
      if (b.scene) rtcReleaseScene(b.scene);
    }
    if (top) rtcReleaseScene(top);
    if (device) rtcReleaseDevice(device);
  }

  std::size_t add(const std::vector<Part>& parts, std::uint16_t instance_id, const std::vector<std::uint16_t>& part_ids,
                  int segments) {
    RBody b;
    b.instance_id = instance_id;
    b.scene = rtcNewScene(device);
    rtcSetSceneFlags(b.scene, RTC_SCENE_FLAG_ROBUST);  // watertight: no leaks along shared triangle edges
    for (std::size_t i = 0; i < parts.size(); ++i) {
      PartGeom g;
      TriangleMesh m;
      for (const auto& p : parts[i].primitives) m.append(tessellate(p, segments));
      g.v = m.vertices;
      g.t = m.triangles;
      for (const auto& t : g.t) {
        Eigen::Vector3f n = (g.v[t[1]] - g.v[t[0]]).cross(g.v[t[2]] - g.v[t[0]]);
        const float len = n.norm();
        g.n.push_back(len > 0 ? Eigen::Vector3f(n / len) : Eigen::Vector3f::UnitZ());
      }
      g.material = parts[i].material;
      g.albedo = detail::Albedo(g.material);
      g.part_id = part_ids[i];
      RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                             3 * sizeof(float), std::max<std::size_t>(1, g.v.size())));
      auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                3 * sizeof(unsigned), std::max<std::size_t>(1, g.t.size())));
      for (std::size_t k = 0; k < g.v.size(); ++k)
        for (int c = 0; c < 3; ++c) vb[3 * k + c] = g.v[k][c];
      for (std::size_t k = 0; k < g.t.size(); ++k)
        for (int c = 0; c < 3; ++c) ib[3 * k + c] = static_cast<unsigned>(g.t[k][c]);
      if (g.t.empty()) ib[0] = ib[1] = ib[2] = 0, vb[0] = vb[1] = vb[2] = 0;  // degenerate, never hit
      rtcCommitGeometry(geom);
      rtcAttachGeometryByID(b.scene, geom, static_cast<unsigned>(i));
      rtcReleaseGeometry(geom);
      triangles += g.t.size();
      if (!g.t.empty())
        for (const auto& v : g.v) b.local_bounds.extend(v.cast<double>());
      b.parts.push_back(std::move(g));
    }
    rtcCommitScene(b.scene);
    b.instance = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(b.instance, b.scene);
    rtcSetGeometryTimeStepCount(b.instance, 1);
    const unsigned id = static_cast<unsigned>(bodies.size());
    rtcAttachGeometryByID(top, b.instance, id);
    bodies.push_back(std::move(b));
    set_transform(id, Eigen::Affine3d::Identity(), true);
    return id;
  }

  void set_transform(std::size_t i, const Eigen::Affine3d& T, bool force = false) {
    RBody& b = bodies.at(i);
    if (!force && T.matrix() == b.T.matrix()) return;  // unchanged: no rebuild of the top-level BVH
    b.T = T;
    b.Tf = T.cast<float>();
    b.R = b.Tf.linear();
    b.N = b.R.inverse().transpose();
    float xfm[12];
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 3; ++r) xfm[3 * c + r] = b.Tf.matrix()(r, c);
    rtcSetGeometryTransform(b.instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
    rtcCommitGeometry(b.instance);
    dirty = true;
  }

  void set_visible(std::size_t i, bool v) {
    RBody& b = bodies.at(i);
    if (b.visible == v) return;
    b.visible = v;
    if (v) rtcEnableGeometry(b.instance);
    else rtcDisableGeometry(b.instance);
    rtcCommitGeometry(b.instance);
    dirty = true;
  }
};

Renderer::Renderer(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  // Embree's kernels differ in their last bits from ISA to ISA (measured: SSE4.2, AVX, AVX2
  // and AVX-512 give four different digests of the same frames), so the ISA is capped at
  // AVX2, which every x86-64 machine of the last decade has: the same seed then renders the
  // same bytes on every such machine (recorded runs and cached method answers depend on it).
  impl_->device = rtcNewDevice("max_isa=avx2");
  if (!impl_->device) throw std::runtime_error("Embree: cannot create a device");
  impl_->top = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->top, RTC_SCENE_FLAG_ROBUST);
  impl_->lights = scene.lights;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const Body& b = scene.bodies[i];
    std::vector<std::uint16_t> ids;
    for (std::size_t p = 0; p < b.parts.size(); ++p) ids.push_back(scene.part_id(static_cast<int>(i), static_cast<int>(p)));
    impl_->add(b.parts, Scene::instance_id(static_cast<int>(i)), ids, 0);
    impl_->set_transform(i, Eigen::Affine3d(b.pose.matrix()));
  }
  // Hand-and-arm proxy: skin-coloured palm with two fingers, and two unit-length limb cylinders
  // stretched by their transforms.
  Material skin{{225, 180, 150}, {200, 150, 120}, TextureKind::Noise, 0.01};
  Material sleeve{{60, 70, 110}, {40, 45, 80}, TextureKind::Stripes, 0.02};
  auto boxp = [](Vec3 e, Vec3 at) {
    Primitive p;
    p.kind = PrimitiveKind::Box;
    p.extents = e;
    p.local.translation() = at;
    return p;
  };
  Part palm{"hand", skin, {boxp({0.09, 0.08, 0.03}, {0, 0, 0.015}), boxp({0.02, 0.015, 0.07}, {0, 0.045, -0.035}),
                           boxp({0.02, 0.015, 0.07}, {0, -0.045, -0.035})}};
  Primitive limb;
  limb.kind = PrimitiveKind::Cylinder;
  limb.radius = 1.0;
  limb.height = 1.0;
  limb.local.translation() = Vec3(0, 0, 0.5);  // from z = 0 to z = 1
  const std::uint16_t hid = scene.hand_instance_id();
  const std::uint16_t hpid = static_cast<std::uint16_t>(scene.part_id(static_cast<int>(scene.bodies.size()), 0));
  impl_->hand_first = impl_->add({palm}, hid, {hpid}, 16);
  impl_->add({{"arm", sleeve, {limb}}}, hid, {hpid}, 16);
  impl_->add({{"arm", sleeve, {limb}}}, hid, {hpid}, 16);
  show_hand(false);
}

Renderer::~Renderer() = default;

std::size_t Renderer::body_count() const { return impl_->bodies.size(); }
void Renderer::set_pose(std::size_t body, const Pose& T) { impl_->set_transform(body, Eigen::Affine3d(T.matrix())); }
void Renderer::set_visible(std::size_t body, bool visible) { impl_->set_visible(body, visible); }
std::size_t Renderer::triangle_count() const { return impl_->triangles; }

std::size_t Renderer::add_body(const std::vector<Part>& parts, std::uint16_t instance_id, std::uint16_t part_id,
                               const Pose& T) {
  const std::size_t i = impl_->add(parts, instance_id, std::vector<std::uint16_t>(parts.size(), part_id), 0);
  set_pose(i, T);
  return i;
}

void Renderer::show_hand(bool visible) {
  for (std::size_t k = 0; k < 3; ++k) impl_->set_visible(impl_->hand_first + k, visible);
}

void Renderer::set_hand(const Pose& T_base_hand, const Vec3& shoulder, double /*opening*/) {
  impl_->set_transform(impl_->hand_first, Eigen::Affine3d(T_base_hand.matrix()));
  const Vec3 wrist = T_base_hand * Vec3(0, 0, 0.03);
  // Elbow above the middle of shoulder..wrist, as a relaxed arm reaching down onto a table.
  const double reach = (wrist - shoulder).norm();
  const Vec3 elbow = 0.5 * (shoulder + wrist) + Vec3(0, 0, 0.5 * std::sqrt(std::max(0.0, 0.36 * 0.36 - 0.25 * reach * reach)));
  auto limb = [](const Vec3& a, const Vec3& b, double r) {
    Eigen::Affine3d T = Eigen::Affine3d::Identity();
    const Vec3 d = b - a;
    const double len = std::max(1e-4, d.norm());
    T.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), d / len).toRotationMatrix() *
                 Eigen::Scaling(r, r, len);
    T.translation() = a;
    return T;
  };
  impl_->set_transform(impl_->hand_first + 1, limb(wrist, elbow, 0.03));
  impl_->set_transform(impl_->hand_first + 2, limb(elbow, shoulder, 0.04));
  show_hand(true);
}

double Renderer::last_traced_fraction() const { return impl_->traced_fraction; }

namespace {

// Marks the 4x4 tiles whose pixel rays may meet the convex hull of `pts` (world frame): the hull's
// image is the 2-D hull of the projected points; each tile row takes that polygon's x-extent in its
// band, with two pixels to spare for the rays' float rounding. A hull reaching behind the camera
// marks every tile.
void mark_hull(const std::vector<Vec3>& pts, const Eigen::Matrix3d& Rct, const Vec3& org, const CameraIntrinsics& K,
               std::uint8_t mark, std::vector<std::uint8_t>& tiles) {
  const int W = K.width, H = K.height, TX = (W + 3) / 4;
  std::vector<Eigen::Vector2d> q;
  q.reserve(pts.size());
  for (const Vec3& p : pts) {
    const Vec3 c = Rct * (p - org);
    if (c.z() < 1e-3) {
      for (auto& t : tiles) t = std::max(t, mark);
      return;
    }
    q.emplace_back(K.fx * c.x() / c.z() + K.cx, K.fy * c.y() / c.z() + K.cy);
  }
  // Andrew's monotone chain.
  std::sort(q.begin(), q.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> hull(2 * q.size() + 1);
  std::size_t k = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], q[i]) <= 0) --k;
    hull[k++] = q[i];
  }
  for (std::size_t i = q.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], q[i]) <= 0) --k;
    hull[k++] = q[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
  double v0 = 1e300, v1 = -1e300;
  for (const auto& p : hull) v0 = std::min(v0, p.y()), v1 = std::max(v1, p.y());
  const int ty0 = std::max(0, static_cast<int>(std::floor((v0 - 2) / 4))), ty1 = std::min((H - 1) / 4, static_cast<int>(std::floor((v1 + 2) / 4)));
  for (int ty = ty0; ty <= ty1; ++ty) {
    const double y0 = 4.0 * ty - 2, y1 = 4.0 * ty + 5;  // the tile's pixel rows, widened
    double u0 = 1e300, u1 = -1e300;
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const Eigen::Vector2d& a = hull[i];
      const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
      if (a.y() >= y0 && a.y() <= y1) u0 = std::min(u0, a.x()), u1 = std::max(u1, a.x());
      for (double y : {y0, y1})
        if ((a.y() - y) * (b.y() - y) < 0) {
          const double x = a.x() + (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y());
          u0 = std::min(u0, x), u1 = std::max(u1, x);
        }
    }
    if (u0 > u1) continue;
    const int x0 = static_cast<int>(std::max(0.0, std::floor(u0) - 2)), x1 = static_cast<int>(std::min(W - 1.0, std::ceil(u1) + 2));
    for (int tx = x0 / 4; tx <= x1 / 4 && x0 <= x1; ++tx) {
      std::uint8_t& t = tiles[static_cast<std::size_t>(ty) * TX + tx];
      t = std::max(t, mark);
    }
  }
}

// Corners of a body's oriented bounding box at pose T, a millimetre larger along its own axes
// (Embree's robust test accepts hits a hair outside a triangle); none for a body without triangles.
void box_corners(const RBody& b, const Eigen::Matrix4f& T, std::vector<Vec3>& out) {
  if (b.local_bounds.isEmpty()) return;
  const Eigen::Matrix4d Td = T.cast<double>();
  const Eigen::Matrix3d R = Td.topLeftCorner<3, 3>();
  Vec3 axis[3];
  for (int a = 0; a < 3; ++a) axis[a] = 1e-3 * R.col(a).normalized();
  for (int i = 0; i < 8; ++i) {
    Vec3 p = R * b.local_bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)) + Td.topRightCorner<3, 1>();
    for (int a = 0; a < 3; ++a) p += (i >> a & 1) ? axis[a] : Vec3(-axis[a]);
    out.push_back(p);
  }
}

}  // namespace

RenderResult Renderer::render(const Pose& T_base_camera, const CameraIntrinsics& K, const RenderOptions& o) {
  Impl& im = *impl_;
  if (im.dirty) {
    rtcCommitScene(im.top);
    im.dirty = false;
  }
  const int W = K.width, H = K.height;
  const int TX = (W + 3) / 4, TY = (H + 3) / 4;
  const Eigen::Matrix3f Rc = T_base_camera.linear().cast<float>();
  const Eigen::Vector3f org = T_base_camera.translation().cast<float>();
  const Light* sun = nullptr;
  for (const auto& l : im.lights)
    if (l.type == Light::Type::Directional) {
      sun = &l;
      break;
    }
  RTCScene top = im.top;
  const bool sensor = !o.ideal && (o.depth_noise || o.depth_holes || o.sensor.depth_unit > 0);
  const bool need_surface = sensor && o.depth_holes;

  // Which tiles to trace: all of them, or (same camera and shading as the cached render) those a
  // changed body can reach with a primary ray, at its old or new pose, or with a shadow ray (its
  // bounds swept along the sun's direction down to the lowest receiver).
  PixelCache& pc = im.cache;
  const bool reuse = o.incremental && pc.valid && pc.camera == T_base_camera.matrix() && same_intrinsics(pc.K, K) &&
                     pc.color == o.color && pc.shadows == o.shadows && pc.surface == need_surface &&
                     pc.poses.size() == im.bodies.size();
  // Per tile: 0 keep, 1 cast the shadow rays again (the primary rays cannot meet a changed body),
  // 2 trace.
  const bool shade_shadows = o.color && o.shadows && sun;
  std::vector<std::uint8_t> tiles(static_cast<std::size_t>(TX) * TY, reuse ? 0 : 2);
  if (reuse) {
    const Eigen::Matrix3d Rct = T_base_camera.linear().transpose();
    const Vec3 corg = T_base_camera.translation();
    std::vector<Vec3> pts;
    double floor_z = 1e300;  // lowest point any shadow can fall on
    for (const RBody& b : im.bodies)
      if (b.visible) {
        pts.clear();
        box_corners(b, b.Tf.matrix(), pts);
        for (const Vec3& p : pts) floor_z = std::min(floor_z, p.z());
      }
    auto mark = [&](const RBody& b, const Eigen::Matrix4f& T) {
      pts.clear();
      box_corners(b, T, pts);
      if (pts.empty()) return;
      mark_hull(pts, Rct, corg, K, 2, tiles);
      if (!shade_shadows) return;
      const Vec3 d = sun->direction;  // unit, the way the light travels
      double top = -1e300;
      for (const Vec3& p : pts) top = std::max(top, p.z());
      double t = 10.0;  // the shadow rays' reach
      if (d.z() < -1e-6) t = std::min(t, std::max(0.0, (top - floor_z) / -d.z()) + 1e-3);
      for (int i = 0; i < 8; ++i) pts.push_back(pts[static_cast<std::size_t>(i)] + t * d);
      mark_hull(pts, Rct, corg, K, 1, tiles);
    };
    for (std::size_t i = 0; i < im.bodies.size(); ++i) {
      const RBody& b = im.bodies[i];
      const bool was = pc.visible[i], is = b.visible;
      if (was == is && (!is || pc.poses[i] == b.Tf.matrix())) continue;
      if (was) mark(b, pc.poses[i]);
      if (is) mark(b, b.Tf.matrix());
    }
  } else {
    pc.valid = true;
    pc.camera = T_base_camera.matrix();
    pc.K = K;
    pc.color = o.color;
    pc.shadows = o.shadows;
    pc.surface = need_surface;
    pc.rgb = ColorImage(W, H, 3);
    pc.depth = DepthImage(W, H, 1, 0.f);
    pc.instance = MaskImage(W, H, 1, 0);
    pc.part = MaskImage(W, H, 1, 0);
    pc.surf = IdealSurface{};
    if (need_surface) {
      pc.surf.cos_view.assign(static_cast<std::size_t>(W) * H, 0.f);
      pc.surf.albedo.assign(static_cast<std::size_t>(W) * H, 1.f);
    }
    pc.shade.assign(shade_shadows ? static_cast<std::size_t>(W) * H : 0, PixelCache::Shade{});
    pc.cast.assign(shade_shadows ? static_cast<std::size_t>(W) * H : 0, 0);
  }
  pc.poses.resize(im.bodies.size());
  pc.visible.resize(im.bodies.size());
  for (std::size_t i = 0; i < im.bodies.size(); ++i) pc.poses[i] = im.bodies[i].Tf.matrix(), pc.visible[i] = im.bodies[i].visible;
  std::size_t traced = 0;
  for (auto t : tiles) traced += t == 2;
  im.traced_fraction = tiles.empty() ? 1.0 : static_cast<double>(traced) / static_cast<double>(tiles.size());
  // The tiles are traced into the cache's own buffers, kept from render to render (no fresh
  // allocation, no copy back); the result gets one copy of each, the depth written by the sensor
  // model straight from the cached ideal depth.
  IdealSurface& surf = pc.surf;
  // The rays' camera-frame x and y per column and per row (the same divisions, once per render).
  std::vector<float> ray_x(static_cast<std::size_t>(4 * TX)), ray_y(static_cast<std::size_t>(4 * TY));
  for (int x = 0; x < 4 * TX; ++x) ray_x[static_cast<std::size_t>(x)] = static_cast<float>((x - K.cx) / K.fx);
  for (int y = 0; y < 4 * TY; ++y) ray_y[static_cast<std::size_t>(y)] = static_cast<float>((y - K.cy) / K.fy);

  tbb::parallel_for(tbb::blocked_range<int>(0, TY), [&](const tbb::blocked_range<int>& rows) {
    for (int ty = rows.begin(); ty != rows.end(); ++ty) {
      for (int tx = 0; tx < TX; ++tx) {
        const std::uint8_t todo = tiles[static_cast<std::size_t>(ty) * TX + tx];
        if (!todo) continue;
        if (todo == 1) {
          // Only the shadow rays: the same packet as when the tile was traced, the colour from
          // the kept albedo and light sums.
          alignas(64) RTCRay16 sh;
          alignas(64) int sv[16];
          int any = 0;
          for (int k = 0; k < 16; ++k) {
            const int x = tx * 4 + (k & 3), y = ty * 4 + (k >> 2);
            sv[k] = 0;
            set_inactive(sh, k);
            if (x >= W || y >= H) continue;
            const std::size_t i = static_cast<std::size_t>(y) * W + x;
            if (!pc.cast[i]) continue;
            const PixelCache::Shade& sd = pc.shade[i];
            sh.org_x[k] = sd.org[0];
            sh.org_y[k] = sd.org[1];
            sh.org_z[k] = sd.org[2];
            sh.dir_x[k] = static_cast<float>(-sun->direction.x());
            sh.dir_y[k] = static_cast<float>(-sun->direction.y());
            sh.dir_z[k] = static_cast<float>(-sun->direction.z());
            sh.tnear[k] = 1e-4f;
            sh.tfar[k] = 10.f;
            sh.time[k] = 0.f;
            sh.mask[k] = 0xFFFFFFFFu;
            sh.id[k] = static_cast<unsigned>(k);
            sh.flags[k] = 0;
            sv[k] = -1;
            any = 1;
          }
          if (!any) continue;
          RTCIntersectContext sctx;
          rtcInitIntersectContext(&sctx);
          rtcOccluded16(sv, top, &sctx, &sh);
          for (int k = 0; k < 16; ++k) {
            if (!sv[k]) continue;
            const int x = tx * 4 + (k & 3), y = ty * 4 + (k >> 2);
            const PixelCache::Shade& sd = pc.shade[static_cast<std::size_t>(y) * W + x];
            const float light = sh.tfar[k] < 0 ? sd.dark : sd.lit;
            std::uint8_t* px = &pc.rgb.at(x, y, 0);
            for (int c = 0; c < 3; ++c) px[c] = static_cast<std::uint8_t>(std::clamp(255.f * sd.albedo[c] * light, 0.f, 255.f));
          }
          continue;
        }
        alignas(64) RTCRayHit16 rh;
        alignas(64) int valid[16];
        for (int k = 0; k < 16; ++k) {
          const int x = tx * 4 + (k & 3), y = ty * 4 + (k >> 2);
          valid[k] = (x < W && y < H) ? -1 : 0;
          // Camera-frame direction with z = 1, so the hit distance t is the depth along the optical axis.
          const Eigen::Vector3f d = Rc * Eigen::Vector3f(ray_x[static_cast<std::size_t>(x)], ray_y[static_cast<std::size_t>(y)], 1.f);
          rh.ray.org_x[k] = org.x();
          rh.ray.org_y[k] = org.y();
          rh.ray.org_z[k] = org.z();
          // Exact zero components make Embree's coherent packet traversal leak through
          // axis-aligned faces (measured); a 1e-7 nudge moves a hit by well under a micrometre.
          auto nz = [](float c) { return std::abs(c) < 1e-7f ? (c < 0 ? -1e-7f : 1e-7f) : c; };
          rh.ray.dir_x[k] = nz(d.x());
          rh.ray.dir_y[k] = nz(d.y());
          rh.ray.dir_z[k] = nz(d.z());
          rh.ray.tnear[k] = 0.f;
          rh.ray.tfar[k] = valid[k] ? 100.f : -1.f;  // outside the image: empty (see set_inactive)
          rh.ray.time[k] = 0.f;
          rh.ray.mask[k] = 0xFFFFFFFFu;  // Debian's Embree has ray masks enabled
          rh.ray.id[k] = static_cast<unsigned>(k);
          rh.ray.flags[k] = 0;
          rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
          rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
        }
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        rtcIntersect16(valid, top, &ctx, &rh);

        // Shadow rays towards the main light from every hit.
        alignas(64) RTCRay16 sh;
        alignas(64) int svalid[16];
        Eigen::Vector3f nrm[16];
        int any_shadow = 0;
        for (int k = 0; k < 16; ++k) {
          svalid[k] = 0;
          set_inactive(sh, k);
          if (!valid[k] || rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
          const RBody& b = im.bodies[rh.hit.instID[0][k]];
          const PartGeom& g = b.parts[rh.hit.geomID[k]];
          Eigen::Vector3f n = (b.N * g.n[rh.hit.primID[k]]).normalized();
          const Eigen::Vector3f d(rh.ray.dir_x[k], rh.ray.dir_y[k], rh.ray.dir_z[k]);
          if (n.dot(d) > 0) n = -n;  // two-sided: face the camera
          nrm[k] = n;
          if (o.color && o.shadows && sun && n.dot(-sun->direction.cast<float>()) > 0) {
            const Eigen::Vector3f p = org + rh.ray.tfar[k] * d + 1e-4f * n;
            sh.org_x[k] = p.x();
            sh.org_y[k] = p.y();
            sh.org_z[k] = p.z();
            sh.dir_x[k] = static_cast<float>(-sun->direction.x());
            sh.dir_y[k] = static_cast<float>(-sun->direction.y());
            sh.dir_z[k] = static_cast<float>(-sun->direction.z());
            sh.tnear[k] = 1e-4f;
            sh.tfar[k] = 10.f;
            sh.time[k] = 0.f;
            sh.mask[k] = 0xFFFFFFFFu;
            sh.id[k] = static_cast<unsigned>(k);
            sh.flags[k] = 0;
            svalid[k] = -1;
            any_shadow = 1;
          }
        }
        if (any_shadow) {
          RTCIntersectContext sctx;
          rtcInitIntersectContext(&sctx);
          rtcOccluded16(svalid, top, &sctx, &sh);
        }

        for (int k = 0; k < 16; ++k) {
          if (!valid[k]) continue;
          const int x = tx * 4 + (k & 3), y = ty * 4 + (k >> 2);
          std::uint8_t* px = &pc.rgb.at(x, y, 0);
          if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) {
            // Nothing hit: the cached pixel may have held a body.
            pc.instance.at(x, y) = 0;
            pc.part.at(x, y) = 0;
            pc.depth.at(x, y) = 0.f;
            if (!pc.cast.empty()) pc.cast[static_cast<std::size_t>(y) * W + x] = 0;
            if (!surf.albedo.empty()) {
              const std::size_t i = static_cast<std::size_t>(y) * W + x;
              surf.cos_view[i] = 0.f;
              surf.albedo[i] = 1.f;
            }
            if (!o.color) continue;
            const float s = static_cast<float>(y) / H;  // dim backdrop, darker towards the floor
            px[0] = static_cast<std::uint8_t>(70 - 30 * s);
            px[1] = static_cast<std::uint8_t>(75 - 30 * s);
            px[2] = static_cast<std::uint8_t>(85 - 30 * s);
            continue;
          }
          const RBody& b = im.bodies[rh.hit.instID[0][k]];
          const PartGeom& g = b.parts[rh.hit.geomID[k]];
          const Eigen::Vector3i& tri = g.t[rh.hit.primID[k]];
          const float u = rh.hit.u[k], v = rh.hit.v[k];
          const Eigen::Vector3f pl = (1 - u - v) * g.v[tri[0]] + u * g.v[tri[1]] + v * g.v[tri[2]];
          const Eigen::Vector3f d(rh.ray.dir_x[k], rh.ray.dir_y[k], rh.ray.dir_z[k]);
          const Eigen::Vector3f pw = org + rh.ray.tfar[k] * d;
          const Eigen::Vector3f& n = nrm[k];
          // The light sum with the sun seen and with it occluded, in the same order of terms.
          float lit = 0, dark = 0;
          if (o.color)
          for (const auto& l : im.lights) {
            if (l.type == Light::Type::Ambient) {
              lit += static_cast<float>(l.intensity);
              dark += static_cast<float>(l.intensity);
            } else if (l.type == Light::Type::Directional) {
              const float c = std::max(0.f, n.dot(-l.direction.cast<float>()));
              lit += static_cast<float>(l.intensity) * c;
              dark += static_cast<float>(l.intensity) * (&l == sun && svalid[k] ? 0.f : c);
            } else {
              const Eigen::Vector3f to = l.position.cast<float>() - pw;
              const float dist = to.norm();
              const float e = static_cast<float>(l.intensity) * std::max(0.f, n.dot(to / dist)) / std::max(0.25f, dist * dist);
              lit += e;
              dark += e;
            }
          }
          const float light = svalid[k] && sh.tfar[k] < 0 ? dark : lit;  // occluded: tfar set to -inf
          const bool need_albedo = o.color || !surf.albedo.empty();
          const Eigen::Vector3f a = need_albedo ? g.albedo.at(pl) : Eigen::Vector3f::Zero();
          if (o.color)
            for (int c = 0; c < 3; ++c) px[c] = static_cast<std::uint8_t>(std::clamp(255.f * a[c] * light, 0.f, 255.f));
          if (!pc.cast.empty()) {
            const std::size_t i = static_cast<std::size_t>(y) * W + x;
            pc.cast[i] = svalid[k] ? 1 : 0;
            if (svalid[k]) {
              PixelCache::Shade& sd = pc.shade[i];
              sd.org[0] = sh.org_x[k], sd.org[1] = sh.org_y[k], sd.org[2] = sh.org_z[k];
              sd.lit = lit, sd.dark = dark;
              for (int c = 0; c < 3; ++c) sd.albedo[c] = a[c];
            }
          }
          pc.instance.at(x, y) = b.instance_id;
          pc.part.at(x, y) = g.part_id;
          // Every hit keeps its depth here; range limits and sensor effects come after the pass.
          pc.depth.at(x, y) = rh.ray.tfar[k];
          if (!surf.albedo.empty()) {
            const std::size_t i = static_cast<std::size_t>(y) * W + x;
            surf.cos_view[i] = std::abs(n.dot(d) / d.norm());
            surf.albedo[i] = 0.2126f * a[0] + 0.7152f * a[1] + 0.0722f * a[2];
          }
        }
      }
    }
  });
  RenderResult out;
  out.color = pc.rgb;
  out.instance = pc.instance;
  out.part = pc.part;
  if (sensor) {
    apply_sensor_model(o.sensor, {o.depth_noise, o.depth_holes, o.seed, o.frame_index}, K, surf, pc.depth, out.depth,
                       o.color ? &out.color : nullptr);
  } else {
    out.depth = pc.depth;
    for (float& z : out.depth.data)
      if (z < K.min_depth || z > K.max_depth) z = 0.f;
  }
  return out;
}

}  // namespace bcse::world
