#include "bcse/robot/collision_checker.hpp"

#include "bullet_shapes.hpp"
#include "robot_model_impl.hpp"

#include <BulletCollision/CollisionDispatch/btManifoldResult.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

namespace bcse::robot {

namespace {

constexpr int kLinkKind = 0, kSceneKind = 1;
constexpr int kRobotGroup = 1 << 6, kSceneGroup = 1 << 7;  // clear of Bullet's predefined groups

/// The closest-point query's result: the least distance reported (negative: penetration).
/// btCollisionWorld::contactPairTest's own result hands each point, with this depth as its
/// distance, to a callback; only the least one matters here.
struct MinDistance : btManifoldResult {
  double min = std::numeric_limits<double>::infinity();
  MinDistance(const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b, btScalar threshold)
      : btManifoldResult(a, b) {
    m_closestPointDistanceThreshold = threshold;
  }
  void addContactPoint(const btVector3&, const btVector3&, btScalar depth) override {
    min = std::min(min, static_cast<double>(depth));
  }
};

std::string mm(double metres) {
  std::ostringstream s;
  s.precision(1);
  s << std::fixed << metres * 1000.0;
  return s.str();
}

double halton(int index, int base) {
  double f = 1, r = 0;
  for (int i = index; i > 0; i /= base) {
    f /= base;
    r += f * (i % base);
  }
  return r;
}

/// The 8 corners of a shape's bounding box, in the frame the object is posed in.
void add_corners(const CollisionObject& o, std::vector<Vec3>& out) {
  const CollisionShape& sh = o.shape;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  switch (sh.type) {
    case CollisionShape::Type::Box: hi = 0.5 * sh.size; lo = -hi; break;
    case CollisionShape::Type::Sphere: hi = Vec3::Constant(sh.radius); lo = -hi; break;
    case CollisionShape::Type::Cylinder: hi = Vec3(sh.radius, sh.radius, 0.5 * sh.length); lo = -hi; break;
    case CollisionShape::Type::Capsule: hi = Vec3(sh.radius, sh.radius, 0.5 * sh.length + sh.radius); lo = -hi; break;
    default:
      if (sh.vertices.empty()) break;
      lo = hi = sh.vertices.front();
      for (const auto& v : sh.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
      if (sh.type == CollisionShape::Type::Voxels) lo.array() -= 0.5 * sh.voxel_size, hi.array() += 0.5 * sh.voxel_size;
  }
  for (int k = 0; k < 8; ++k) {
    out.push_back(o.pose * Vec3(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z()));
  }
}

int joint_steps(const JointVector& from, const JointVector& to, double resolution) {
  if (from.size() != to.size()) throw std::invalid_argument("path ends have different sizes");
  if (!(resolution > 0)) throw std::invalid_argument("path resolution must be positive");
  resolution = std::min(resolution, kMaxJointStep);
  double max_step = 0;
  for (size_t i = 0; i < from.size(); ++i) max_step = std::max(max_step, std::abs(to[i] - from[i]));
  if (!std::isfinite(max_step)) throw std::invalid_argument("path ends are not finite");
  return std::max(1, static_cast<int>(std::ceil(max_step / resolution)));
}

std::vector<JointVector> lerp_samples(const JointVector& from, const JointVector& to, int steps) {
  std::vector<JointVector> out;
  out.reserve(static_cast<size_t>(steps) + 1);
  for (int k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    JointVector q(from.size());
    for (size_t i = 0; i < q.size(); ++i) q[i] = from[i] + t * (to[i] - from[i]);
    out.push_back(std::move(q));
  }
  return out;
}

}  // namespace

struct CollisionChecker::Impl : btOverlapFilterCallback {
  RobotModelPtr model;
  CollisionCheckerOptions options;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};

  struct LinkBody {
    std::string name;
    int model_index = 0;  ///< index into model links (fk_all order)
    bool is_static = false;
    bool attached = false;              ///< carried object, not part of the model
    Pose offset = Pose::Identity();     ///< pose in the model link's frame
    std::vector<Vec3> corners;          ///< bounding-box corners in the model link's frame
    std::unique_ptr<detail::ShapeStore> own_shapes;  ///< attached objects only
    std::unique_ptr<btCollisionObject> object;
  };
  struct SceneBody {
    std::string name;
    std::unique_ptr<detail::ShapeStore> shapes;
    std::unique_ptr<btCollisionObject> object;
    std::vector<char> allowed_links;  ///< per LinkBody
  };
  detail::ShapeStore robot_shapes;
  std::vector<LinkBody> links;
  std::vector<std::unique_ptr<SceneBody>> scene;
  std::vector<std::vector<char>> self_disabled;
  std::set<std::pair<std::string, std::string>> allowed;  ///< (link or "*", object)
  std::vector<std::pair<std::string, std::string>> zero_pose_pairs;
  double gripper = 0;

  // ---- pair filtering (also used by the broadphase)
  bool pair_enabled(const btCollisionObject* a, const btCollisionObject* b) const {
    const int ka = a->getUserIndex2(), kb = b->getUserIndex2();
    if (ka == kSceneKind && kb == kSceneKind) return false;
    if (ka == kLinkKind && kb == kLinkKind) return !self_disabled[a->getUserIndex()][b->getUserIndex()];
    const btCollisionObject* l = ka == kLinkKind ? a : b;
    const btCollisionObject* s = ka == kLinkKind ? b : a;
    const LinkBody& link = links[l->getUserIndex()];
    if (link.is_static && options.ignore_static_links_vs_scene) return false;
    return !scene[s->getUserIndex()]->allowed_links[l->getUserIndex()];
  }
  bool needBroadphaseCollision(btBroadphaseProxy* p0, btBroadphaseProxy* p1) const override {
    return pair_enabled(static_cast<const btCollisionObject*>(p0->m_clientObject),
                        static_cast<const btCollisionObject*>(p1->m_clientObject));
  }

  void set_pose(const JointVector& q) {
    const std::vector<Pose> poses = model->fk_all(q, gripper);
    for (auto& l : links) {
      l.object->setWorldTransform(detail::to_bt(poses[static_cast<size_t>(l.model_index)] * l.offset));
    }
    world.updateAabbs();
    world.computeOverlappingPairs();
  }

  std::string name_of(const btCollisionObject* o) const {
    return o->getUserIndex2() == kLinkKind ? links[o->getUserIndex()].name : scene[o->getUserIndex()]->name;
  }

  /// The query btCollisionWorld::contactPairTest makes, with the pair's closest-point algorithm
  /// kept in its broadphase pair instead of built and freed on every call: building one (a
  /// compound-compound algorithm allocates its own pair cache) cost more than the query.
  /// Closest-point algorithms keep nothing between calls (they make their child algorithms
  /// per query), so the distance is the same; Bullet frees the algorithm with the pair.
  double closest_distance(btBroadphasePair& pair, const btCollisionObject* a, const btCollisionObject* b,
                          double threshold) {
    const btCollisionObjectWrapper wa(nullptr, a->getCollisionShape(), a, a->getWorldTransform(), -1, -1);
    const btCollisionObjectWrapper wb(nullptr, b->getCollisionShape(), b, b->getWorldTransform(), -1, -1);
    if (!pair.m_algorithm) pair.m_algorithm = dispatcher.findAlgorithm(&wa, &wb, nullptr, BT_CLOSEST_POINT_ALGORITHMS);
    MinDistance result(&wa, &wb, btScalar(threshold));
    if (pair.m_algorithm) pair.m_algorithm->processCollision(&wa, &wb, world.getDispatchInfo(), &result);
    return result.min;
  }

  /// Colliding pairs at the current pose; stops at the first when `all` is false.
  std::vector<Contact> collide(bool all) {
    std::vector<Contact> out;
    btBroadphasePairArray& pairs = world.getPairCache()->getOverlappingPairArray();
    for (int i = 0; i < pairs.size(); ++i) {
      auto* a = static_cast<btCollisionObject*>(pairs[i].m_pProxy0->m_clientObject);
      auto* b = static_cast<btCollisionObject*>(pairs[i].m_pProxy1->m_clientObject);
      if (!pair_enabled(a, b)) continue;  // the filter may have changed since the pair was cached
      const bool self = a->getUserIndex2() == kLinkKind && b->getUserIndex2() == kLinkKind;
      const double limit = self ? options.self_padding : options.padding;
      const double d = closest_distance(pairs[i], a, b, limit);
      if (!(d < limit)) continue;
      if (b->getUserIndex2() == kLinkKind && a->getUserIndex2() == kSceneKind) std::swap(a, b);
      Contact c{name_of(a), name_of(b), b->getUserIndex2() == kLinkKind, d};
      if (c.self && c.other < c.link) std::swap(c.link, c.other);
      out.push_back(std::move(c));
      if (!all) break;
    }
    // Deterministic report whatever the pair cache order: deepest first, then by name.
    std::sort(out.begin(), out.end(), [](const Contact& x, const Contact& y) {
      if (x.distance != y.distance) return x.distance < y.distance;
      return std::tie(x.link, x.other) < std::tie(y.link, y.other);
    });
    return out;
  }

  void rebuild_allowed(SceneBody& s) {
    s.allowed_links.assign(links.size(), 0);
    for (size_t i = 0; i < links.size(); ++i) {
      s.allowed_links[i] = allowed.count({links[i].name, s.name}) || allowed.count({"*", s.name});
    }
  }
  void refilter() {
    // Drop cached pairs that are now disabled; enabled ones are re-added by the
    // broadphase on the next computeOverlappingPairs.
    for (auto& l : links) world.refreshBroadphaseProxy(l.object.get());
  }
};

static std::string describe(const Contact& c) {
  std::string r = c.link + " collides with " + c.other + (c.self ? " (self-collision" : " (");
  r += (c.self ? ", " : "");
  r += c.distance < 0 ? "penetration " + mm(-c.distance) + " mm)" : "closer than the safety distance: " + mm(c.distance) + " mm)";
  return r;
}

CollisionChecker::CollisionChecker(RobotModelPtr model, CollisionCheckerOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (options.padding < 0 || options.padding > 0.02 || options.self_padding < 0 || options.self_padding > 0.02) {
    throw std::invalid_argument("collision padding must be within [0, 0.02] m");
  }
  m.model = std::move(model);
  m.options = options;
  m.world.setForceUpdateAllAabbs(false);  // static scene objects keep their AABBs
  m.world.getPairCache()->setOverlapFilterCallback(&m);
  m.gripper = m.model->gripper_open_value();

  const auto names = m.model->link_names();
  const auto statics = m.model->static_links();
  for (const auto& geo : m.model->collision_geometry()) {
    Impl::LinkBody l;
    l.name = geo.link;
    l.model_index = static_cast<int>(std::find(names.begin(), names.end(), geo.link) - names.begin());
    l.is_static = std::find(statics.begin(), statics.end(), geo.link) != statics.end();
    l.object = std::make_unique<btCollisionObject>();
    l.object->setCollisionShape(m.robot_shapes.make_compound(geo.shapes, true));
    for (const auto& o : geo.shapes) add_corners(o, l.corners);
    l.object->setUserIndex(static_cast<int>(m.links.size()));
    l.object->setUserIndex2(kLinkKind);
    m.links.push_back(std::move(l));
  }
  const size_t n = m.links.size();
  m.self_disabled.assign(n, std::vector<char>(n, 0));
  for (size_t i = 0; i < n; ++i) m.self_disabled[i][i] = 1;
  auto index = [&](const std::string& name) -> int {
    for (size_t i = 0; i < n; ++i)
      if (m.links[i].name == name) return static_cast<int>(i);
    return -1;
  };
  for (const auto& [a, b] : m.model->adjacent_link_pairs()) {
    const int i = index(a), j = index(b);
    if (i >= 0 && j >= 0) m.self_disabled[i][j] = m.self_disabled[j][i] = 1;
  }
  for (auto& l : m.links) m.world.addCollisionObject(l.object.get(), kRobotGroup, kRobotGroup | kSceneGroup);

  // Pairs colliding in every sampled configuration can never be separated.
  const size_t dof = m.model->dof();
  if (options.always_colliding_samples > 0) {
    std::vector<std::vector<int>> count(n, std::vector<int>(n, 0));
    constexpr int primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37};
    for (int s = 1; s <= options.always_colliding_samples; ++s) {
      JointVector q(dof);
      for (size_t i = 0; i < dof; ++i) {
        const auto& lim = m.model->limits()[i];
        const double lo = std::max(lim.lower, -std::numbers::pi), hi = std::min(lim.upper, std::numbers::pi);
        q[i] = lo + (hi - lo) * halton(s, primes[i % 12]);
      }
      m.set_pose(q);
      for (const auto& c : m.collide(true)) {
        if (!c.self) continue;
        const int i = index(c.link), j = index(c.other);
        ++count[i][j];
        ++count[j][i];
      }
    }
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j)
        if (count[i][j] == options.always_colliding_samples) m.self_disabled[i][j] = 1;
    m.refilter();
  }
  m.set_pose(JointVector(dof, 0.0));
  for (const auto& c : m.collide(true)) {
    if (c.self) m.zero_pose_pairs.emplace_back(c.link, c.other);
  }
}

CollisionChecker::~CollisionChecker() {
  for (auto& s : impl_->scene) impl_->world.removeCollisionObject(s->object.get());
  for (auto& l : impl_->links) impl_->world.removeCollisionObject(l.object.get());
}

const RobotModel& CollisionChecker::model() const { return *impl_->model; }

void CollisionChecker::add_object(const CollisionObject& object) {
  Impl& m = *impl_;
  auto s = std::make_unique<Impl::SceneBody>();
  s->name = object.name;
  s->shapes = std::make_unique<detail::ShapeStore>();
  s->object = std::make_unique<btCollisionObject>();
  s->object->setCollisionShape(s->shapes->make(object.shape, false));
  s->object->setWorldTransform(detail::to_bt(object.pose));
  s->object->setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT);
  // Never moved once added: set_pose's AABB update passes over sleeping objects.
  s->object->setActivationState(ISLAND_SLEEPING);
  s->object->setUserIndex(static_cast<int>(m.scene.size()));
  s->object->setUserIndex2(kSceneKind);
  m.rebuild_allowed(*s);
  // In the list before Bullet sees it: adding runs the pair filter, which looks it up.
  btCollisionObject* obj = s->object.get();
  m.scene.push_back(std::move(s));
  m.world.addCollisionObject(obj, kSceneGroup, kRobotGroup);
}

void CollisionChecker::set_scene(const CollisionScene& scene) {
  Impl& m = *impl_;
  for (auto& s : m.scene) m.world.removeCollisionObject(s->object.get());
  m.scene.clear();
  for (const auto& o : scene) add_object(o);
}

bool CollisionChecker::remove_object(const std::string& name) {
  Impl& m = *impl_;
  const auto it = std::find_if(m.scene.begin(), m.scene.end(), [&](const auto& s) { return s->name == name; });
  if (it == m.scene.end()) return false;
  m.world.removeCollisionObject((*it)->object.get());
  m.scene.erase(it);
  for (size_t i = 0; i < m.scene.size(); ++i) m.scene[i]->object->setUserIndex(static_cast<int>(i));
  return true;
}

std::vector<std::string> CollisionChecker::scene_object_names() const {
  std::vector<std::string> out;
  for (const auto& s : impl_->scene) out.push_back(s->name);
  return out;
}

void CollisionChecker::set_gripper_value(double value) { impl_->gripper = value; }
double CollisionChecker::gripper_value() const { return impl_->gripper; }

void CollisionChecker::allow_contact(const std::string& link, const std::string& object) {
  impl_->allowed.insert({link, object});
  for (auto& s : impl_->scene) impl_->rebuild_allowed(*s);
}

void CollisionChecker::clear_allowed_contacts() {
  impl_->allowed.clear();
  for (auto& s : impl_->scene) impl_->rebuild_allowed(*s);
  impl_->refilter();
}

void CollisionChecker::attach(const std::string& link, const CollisionObject& object,
                              const std::vector<std::string>& touching) {
  Impl& m = *impl_;
  const auto names = m.model->link_names();
  const auto it = std::find(names.begin(), names.end(), link);
  if (it == names.end()) throw std::invalid_argument("attach: the robot has no link '" + link + "'");
  if (!object.pose.matrix().allFinite()) throw std::invalid_argument("attach: the object's pose is not finite");
  for (size_t i = 0; i < m.links.size(); ++i) {
    if (m.links[i].attached && m.links[i].name == object.name) {
      throw std::invalid_argument("attach: '" + object.name + "' is already attached (detach_all first)");
    }
  }
  Impl::LinkBody l;
  l.name = object.name;
  l.model_index = static_cast<int>(it - names.begin());
  l.attached = true;
  l.offset = object.pose;
  CollisionObject centred = object;
  centred.pose = Pose::Identity();
  add_corners(centred, l.corners);
  for (auto& c : l.corners) c = object.pose * c;
  l.own_shapes = std::make_unique<detail::ShapeStore>();
  l.object = std::make_unique<btCollisionObject>();
  l.object->setCollisionShape(l.own_shapes->make(object.shape, true));
  const size_t index = m.links.size();
  l.object->setUserIndex(static_cast<int>(index));
  l.object->setUserIndex2(kLinkKind);
  m.links.push_back(std::move(l));
  for (auto& row : m.self_disabled) row.push_back(0);
  m.self_disabled.emplace_back(index + 1, 0);
  m.self_disabled[index][index] = 1;
  // Never against the link carrying it, links rigidly attached to that one, or those holding it.
  std::vector<std::string> near = touching;
  near.push_back(link);
  for (const auto& [a, b] : m.model->adjacent_link_pairs()) {
    if (a == link) near.push_back(b);
    if (b == link) near.push_back(a);
  }
  for (size_t j = 0; j < index; ++j) {
    const bool held_by = std::find(near.begin(), near.end(), m.links[j].name) != near.end();
    if (held_by) m.self_disabled[index][j] = m.self_disabled[j][index] = 1;
  }
  for (auto& s : m.scene) m.rebuild_allowed(*s);
  m.world.addCollisionObject(m.links.back().object.get(), kRobotGroup, kRobotGroup | kSceneGroup);
  m.refilter();
}

size_t CollisionChecker::detach_all() {
  Impl& m = *impl_;
  size_t n = 0;
  while (!m.links.empty() && m.links.back().attached) {
    m.world.removeCollisionObject(m.links.back().object.get());
    m.links.pop_back();
    ++n;
  }
  if (n == 0) return 0;
  m.self_disabled.resize(m.links.size());
  for (auto& row : m.self_disabled) row.resize(m.links.size());
  for (auto& s : m.scene) m.rebuild_allowed(*s);
  m.refilter();
  return n;
}

std::vector<std::string> CollisionChecker::attached_names() const {
  std::vector<std::string> out;
  for (const auto& l : impl_->links)
    if (l.attached) out.push_back(l.name);
  return out;
}

std::vector<Contact> CollisionChecker::contacts(const JointVector& q) {
  if (q.size() != impl_->model->dof()) throw std::invalid_argument("wrong number of joint values");
  impl_->set_pose(q);
  return impl_->collide(true);
}

CheckResult CollisionChecker::check_configuration(const JointVector& q) {
  if (auto v = impl_->model->limit_violation(q)) return {false, *v};
  impl_->set_pose(q);
  if (impl_->collide(false).empty()) return {};
  // Rare path: gather every contact so that the reason does not depend on the cache order.
  const auto all = impl_->collide(true);
  std::string reason = describe(all.front());
  if (all.size() > 1) {
    // The other pairs by name (a few), so a refusal says everything that blocked it.
    std::vector<std::string> pairs;
    for (size_t i = 1; i < all.size(); ++i) {
      const std::string p = all[i].link + "/" + all[i].other;
      if (std::find(pairs.begin(), pairs.end(), p) == pairs.end()) pairs.push_back(p);
    }
    reason += " and " + std::to_string(all.size() - 1) + " more contact(s): ";
    for (size_t i = 0; i < pairs.size() && i < 4; ++i) reason += (i ? ", " : "") + pairs[i];
    if (pairs.size() > 4) reason += ", ...";
  }
  return {false, reason};
}

std::vector<JointVector> CollisionChecker::interpolate(const JointVector& from, const JointVector& to, double resolution) {
  return lerp_samples(from, to, joint_steps(from, to, resolution));
}

std::vector<JointVector> CollisionChecker::samples(const JointVector& from, const JointVector& to,
                                                   double resolution) const {
  const Impl& m = *impl_;
  int steps = joint_steps(from, to, resolution);
  // Refine until no box corner moves more than the Cartesian step between two
  // samples (measured at the samples: between two close ones the motion is
  // nearly straight). Two rounds: the second corrects the first's estimate.
  for (int round = 0; round < 2; ++round) {
    auto out = lerp_samples(from, to, steps);
    if (from.size() != m.model->dof()) return out;
    double worst = 0;
    std::vector<Vec3> prev;
    for (size_t k = 0; k < out.size(); ++k) {
      const auto poses = m.model->fk_all(out[k], m.gripper);
      std::vector<Vec3> now;
      for (const auto& l : m.links) {
        if (l.is_static) continue;
        const Pose& T = poses[static_cast<size_t>(l.model_index)];
        for (const auto& c : l.corners) now.push_back(T * c);
      }
      for (size_t i = 0; k > 0 && i < now.size(); ++i) worst = std::max(worst, (now[i] - prev[i]).norm());
      prev = std::move(now);
    }
    if (worst <= kMaxCartesianStep) return out;
    steps = static_cast<int>(std::ceil(steps * worst / kMaxCartesianStep * 1.05));
  }
  return lerp_samples(from, to, steps);
}

std::vector<JointVector> CollisionChecker::samples(const std::vector<JointVector>& waypoints, double resolution) const {
  std::vector<JointVector> out;
  for (size_t w = 0; w + 1 < waypoints.size(); ++w) {
    auto seg = samples(waypoints[w], waypoints[w + 1], resolution);
    out.insert(out.end(), seg.begin() + (w == 0 ? 0 : 1), seg.end());
  }
  if (waypoints.size() == 1) out.push_back(waypoints.front());
  return out;
}

std::vector<JointVector> CollisionChecker::densify(const std::vector<JointVector>& waypoints, double resolution) {
  std::vector<JointVector> out;
  for (size_t w = 0; w + 1 < waypoints.size(); ++w) {
    auto seg = interpolate(waypoints[w], waypoints[w + 1], resolution);
    out.insert(out.end(), seg.begin() + (w == 0 ? 0 : 1), seg.end());
  }
  if (waypoints.size() == 1) out.push_back(waypoints.front());
  return out;
}

PathCheckResult CollisionChecker::check_waypoints(const std::vector<JointVector>& waypoints, double resolution) {
  PathCheckResult r;
  if (waypoints.empty()) return {false, "empty path", -1, 0};
  for (size_t w = 0; w < waypoints.size(); ++w) {
    if (auto v = impl_->model->limit_violation(waypoints[w])) {
      return {false, "waypoint " + std::to_string(w) + ": " + *v, -1, 0};
    }
  }
  const auto samples = this->samples(waypoints, resolution);
  // Ends first: a bad goal is the most common refusal and the cheapest to find.
  std::vector<size_t> order;
  order.push_back(samples.size() - 1);
  for (size_t k = 0; k + 1 < samples.size(); ++k) order.push_back(k);
  size_t first_bad = samples.size();
  for (size_t k : order) {
    if (k >= first_bad) continue;
    ++r.samples;
    impl_->set_pose(samples[k]);
    if (!impl_->collide(false).empty()) {
      first_bad = k;
      if (k != samples.size() - 1) break;  // in order from 0 now: the first bad sample is found
    }
  }
  if (first_bad == samples.size()) return r;
  const auto c = check_configuration(samples[first_bad]);
  r.ok = false;
  r.first_bad_index = static_cast<int>(first_bad);
  std::ostringstream s;
  s << "path sample " << first_bad << " of " << samples.size() << " (t = " << std::fixed;
  s.precision(2);
  s << static_cast<double>(first_bad) / static_cast<double>(std::max<size_t>(1, samples.size() - 1)) << "): " << c.reason;
  r.reason = s.str();
  return r;
}

PathCheckResult CollisionChecker::check_path(const JointVector& from, const JointVector& to, double resolution) {
  return check_waypoints({from, to}, resolution);
}

std::vector<std::pair<std::string, std::string>> CollisionChecker::disabled_self_pairs() const {
  std::vector<std::pair<std::string, std::string>> out;
  const auto& l = impl_->links;
  for (size_t i = 0; i < l.size(); ++i)
    for (size_t j = i + 1; j < l.size(); ++j)
      if (impl_->self_disabled[i][j]) out.emplace_back(l[i].name, l[j].name);
  return out;
}

std::vector<std::pair<std::string, std::string>> CollisionChecker::zero_pose_self_collisions() const {
  return impl_->zero_pose_pairs;
}

}  // namespace bcse::robot
