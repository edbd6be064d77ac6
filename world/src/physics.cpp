// Bullet rigid bodies of a scene. Fixed 1/240 s steps on one thread, so results are repeatable.
#include <bcse/world/physics.hpp>

#include <BulletCollision/CollisionShapes/btTriangleMesh.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

namespace bcse::world {

namespace {

constexpr double kStep = 1.0 / 240.0;
// At rest: under 4 mm/s and 0.05 rad/s for 12 steps (50 ms) in a row.
constexpr double kRestLinear = 0.004, kRestAngular = 0.05;
constexpr int kRestSteps = 12;

bool resting(const btRigidBody& b) {
  return b.getLinearVelocity().length() <= kRestLinear && b.getAngularVelocity().length() <= kRestAngular;
}

btTransform to_bt(const Pose& T) {
  const Eigen::Quaterniond q(T.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()),
                     btVector3(T.translation().x(), T.translation().y(), T.translation().z()));
}

Pose from_bt(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  Pose T = Pose::Identity();
  T.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  T.translation() = Vec3(t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z());
  return T;
}

}  // namespace

struct PhysicsWorld::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btTriangleMesh>> meshes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<bool> held;
  std::vector<bool> dynamic;
  std::vector<int> calm;  // steps in a row at rest, per body

  // Wakes the dynamic bodies whose bounds come within 2 mm of `lo`-`hi`: what may rest on or lean
  // against a body that is taken away or moved (Bullet wakes a sleeping body when an awake one
  // touches it, not when its support disappears).
  void wake_near(const btVector3& lo, const btVector3& hi, std::size_t except) {
    const btVector3 pad(0.002, 0.002, 0.002);
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      if (i == except || !dynamic[i] || held[i]) continue;
      btVector3 a, b;
      bodies[i]->getAabb(a, b);
      if (TestAabbAgainstAabb2(a, b, lo - pad, hi + pad)) bodies[i]->activate(true);
    }
  }
  void wake_near(std::size_t body) {
    btVector3 lo, hi;
    bodies[body]->getCollisionShape()->getAabb(bodies[body]->getWorldTransform(), lo, hi);
    wake_near(lo, hi, body);
  }

  btCollisionShape* keep(btCollisionShape* s, double margin) {
    s->setMargin(static_cast<btScalar>(margin));
    shapes.emplace_back(s);
    return s;
  }

  // Bullet shapes of a primitive's solids (world::solids: the decomposition the
  // robot's collision scenes use too).
  void add_primitive(btCompoundShape& c, const Primitive& p, bool is_static) {
    for (const Solid& s : solids(p)) {
      const btTransform T = to_bt(s.local);
      switch (s.kind) {
        case Solid::Kind::Box:
          c.addChildShape(T, keep(new btBoxShape(btVector3(0.5 * s.size.x(), 0.5 * s.size.y(), 0.5 * s.size.z())), s.margin));
          break;
        case Solid::Kind::Cylinder:
          c.addChildShape(T, keep(new btCylinderShapeZ(btVector3(s.radius, s.radius, 0.5 * s.length)), s.margin));
          break;
        case Solid::Kind::Sphere: c.addChildShape(T, keep(new btSphereShape(s.radius), s.margin)); break;
        case Solid::Kind::Capsule: c.addChildShape(T, keep(new btCapsuleShapeZ(s.radius, s.length), s.margin)); break;
        case Solid::Kind::Mesh: {
          if (is_static) {
            auto tm = std::make_unique<btTriangleMesh>();
            for (const auto& tri : s.mesh->triangles) {
              const auto& a = s.mesh->vertices[tri[0]];
              const auto& b = s.mesh->vertices[tri[1]];
              const auto& d = s.mesh->vertices[tri[2]];
              tm->addTriangle(btVector3(a.x(), a.y(), a.z()), btVector3(b.x(), b.y(), b.z()), btVector3(d.x(), d.y(), d.z()));
            }
            c.addChildShape(T, keep(new btBvhTriangleMeshShape(tm.get(), true), s.margin));
            meshes.push_back(std::move(tm));
          } else {
            auto* hull = new btConvexHullShape();
            for (const auto& v : s.mesh->vertices) hull->addPoint(btVector3(v.x(), v.y(), v.z()), false);
            hull->recalcLocalAabb();
            hull->optimizeConvexHull();
            c.addChildShape(T, keep(hull, s.margin));
          }
          break;
        }
      }
    }
  }
};

PhysicsWorld::PhysicsWorld(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  im.world.setGravity(btVector3(0, 0, -9.81));
  im.world.getSolverInfo().m_numIterations = 20;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const Body& b = scene.bodies[i];
    const bool is_static = b.kind != BodyKind::Object;
    auto* compound = new btCompoundShape();
    im.shapes.emplace_back(compound);
    for (const auto& part : b.parts)
      for (const auto& p : part.primitives) im.add_primitive(*compound, p, is_static);
    const double mass = is_static ? 0.0 : b.mass;
    btVector3 inertia(0, 0, 0);
    if (!is_static) compound->calculateLocalInertia(mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, compound, inertia);
    info.m_startWorldTransform = to_bt(b.pose);
    info.m_friction = b.friction;
    info.m_rollingFriction = 0.002;
    info.m_spinningFriction = 0.002;
    info.m_restitution = 0.0;
    info.m_linearDamping = 0.05;
    info.m_angularDamping = 0.2;
    auto body = std::make_unique<btRigidBody>(info);
    body->setUserIndex(static_cast<int>(i));
    if (!is_static) body->setCcdMotionThreshold(0.005), body->setCcdSweptSphereRadius(0.004);
    body->setSleepingThresholds(kRestLinear, kRestAngular);
    im.world.addRigidBody(body.get());
    im.bodies.push_back(std::move(body));
    im.held.push_back(false);
    im.dynamic.push_back(!is_static);
    im.calm.push_back(0);
  }
}

PhysicsWorld::~PhysicsWorld() {
  for (std::size_t i = 0; i < impl_->bodies.size(); ++i)
    if (!impl_->held[i]) impl_->world.removeRigidBody(impl_->bodies[i].get());
}

// Resting bodies go to sleep: Bullet's own deactivation (ISLAND_SLEEPING: not integrated, the pose
// stays exactly as it is), with the at-rest test above as each body's timer instead of Bullet's
// global one (2 s under the sleeping thresholds, which would keep a body awake through most of the
// next event). A body at rest for 50 ms is marked WANTS_DEACTIVATION, and Bullet puts its island
// (the bodies whose bounds overlap, 2 cm contact margin included) to sleep once none of them is
// still moving; it wakes the island when an awake body touches it. Awake resting bodies jitter by
// micrometres every step (contact-solver noise far under the sensor's 1 mm depth steps), and every
// such change makes the renderer trace the body's tiles again in every frame.
void PhysicsWorld::step(double dt) {
  Impl& im = *impl_;
  const int n = static_cast<int>(std::lround(dt / kStep));
  for (int s = 0; s < n; ++s) {
    im.world.stepSimulation(static_cast<btScalar>(kStep), 0, static_cast<btScalar>(kStep));
    for (std::size_t i = 0; i < im.bodies.size(); ++i) {
      btRigidBody& b = *im.bodies[i];
      if (!im.dynamic[i] || im.held[i] || b.getActivationState() != ACTIVE_TAG) {
        im.calm[i] = 0;
        continue;
      }
      im.calm[i] = resting(b) ? im.calm[i] + 1 : 0;
      if (im.calm[i] >= kRestSteps) b.setActivationState(WANTS_DEACTIVATION);
    }
  }
}

bool PhysicsWorld::at_rest() const {
  for (std::size_t i = 0; i < impl_->bodies.size(); ++i) {
    if (!impl_->dynamic[i] || impl_->held[i]) continue;
    const btRigidBody& b = *impl_->bodies[i];
    if (!b.isActive()) continue;
    if (!resting(b)) return false;
  }
  return true;
}

double PhysicsWorld::settle(double max_time) {
  double t = 0;
  int calm = 0;
  while (t < max_time && calm < kRestSteps) {
    step(kStep);
    t += kStep;
    calm = at_rest() ? calm + 1 : 0;
  }
  return t;
}

bool PhysicsWorld::asleep(int body) const {
  return impl_->bodies.at(body)->getActivationState() == ISLAND_SLEEPING;
}

Pose PhysicsWorld::pose(int body) const { return from_bt(impl_->bodies.at(body)->getWorldTransform()); }

void PhysicsWorld::set_pose(int body, const Pose& T) {
  btRigidBody& b = *impl_->bodies.at(body);
  if (!impl_->held[body]) impl_->wake_near(static_cast<std::size_t>(body));  // what it leaves
  b.setWorldTransform(to_bt(T));
  b.setInterpolationWorldTransform(b.getWorldTransform());
  b.setLinearVelocity(btVector3(0, 0, 0));
  b.setAngularVelocity(btVector3(0, 0, 0));
  b.clearForces();
  if (impl_->dynamic[body]) b.activate(true);
  if (!impl_->held[body]) impl_->world.updateSingleAabb(&b);  // Bullet wakes what it lands on
}

void PhysicsWorld::hold(int body) {
  if (impl_->held.at(body)) return;
  impl_->wake_near(static_cast<std::size_t>(body));  // what rested on or against it
  impl_->world.removeRigidBody(impl_->bodies[body].get());
  impl_->held[body] = true;
}

void PhysicsWorld::release(int body, const Pose& T) {
  if (impl_->held.at(body)) {
    impl_->held[body] = false;
    impl_->world.addRigidBody(impl_->bodies[body].get());
  }
  set_pose(body, T);  // awake: Bullet wakes what it lands on
}

bool PhysicsWorld::held(int body) const { return impl_->held.at(body); }

std::optional<RayHit> PhysicsWorld::ray_test(const Vec3& from, const Vec3& to) const {
  const btVector3 a(from.x(), from.y(), from.z()), b(to.x(), to.y(), to.z());
  btCollisionWorld::ClosestRayResultCallback cb(a, b);
  impl_->world.rayTest(a, b, cb);
  if (!cb.hasHit()) return std::nullopt;
  RayHit h;
  h.point = Vec3(cb.m_hitPointWorld.x(), cb.m_hitPointWorld.y(), cb.m_hitPointWorld.z());
  h.normal = Vec3(cb.m_hitNormalWorld.x(), cb.m_hitNormalWorld.y(), cb.m_hitNormalWorld.z());
  h.body = cb.m_collisionObject ? cb.m_collisionObject->getUserIndex() : -1;
  return h;
}

std::vector<RayHit> PhysicsWorld::ray_test_all(const Vec3& from, const Vec3& to) const {
  std::vector<RayHit> out;
  // One pass each way: a ray reports where it enters each solid, so the return pass gives the exits.
  for (int pass = 0; pass < 2; ++pass) {
    const Vec3 f = pass == 0 ? from : to, t = pass == 0 ? to : from;
    const btVector3 a(f.x(), f.y(), f.z()), b(t.x(), t.y(), t.z());
    btCollisionWorld::AllHitsRayResultCallback cb(a, b);
    impl_->world.rayTest(a, b, cb);
    for (int i = 0; i < cb.m_hitPointWorld.size(); ++i) {
      RayHit h;
      h.point = Vec3(cb.m_hitPointWorld[i].x(), cb.m_hitPointWorld[i].y(), cb.m_hitPointWorld[i].z());
      h.normal = Vec3(cb.m_hitNormalWorld[i].x(), cb.m_hitNormalWorld[i].y(), cb.m_hitNormalWorld[i].z());
      h.body = cb.m_collisionObjects[i]->getUserIndex();
      out.push_back(h);
    }
  }
  std::sort(out.begin(), out.end(), [&](const RayHit& x, const RayHit& y) {
    return (x.point - from).squaredNorm() < (y.point - from).squaredNorm();
  });
  return out;
}

void* PhysicsWorld::bullet_world() { return &impl_->world; }

}  // namespace bcse::world
