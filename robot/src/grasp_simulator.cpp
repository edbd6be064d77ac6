#include "bcse/robot/grasp_simulator.hpp"

#include "bullet_shapes.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <array>
#include <numbers>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>

namespace bcse::robot {

using detail::from_bt;
using detail::to_bt;

GripperSpec GripperSpec::from_model(const RobotModel& model) {
  auto box_of = [&](const std::string& link) -> const CollisionObject& {
    for (const auto& g : model.collision_geometry()) {
      if (g.link == link && g.shapes.size() == 1 && g.shapes[0].shape.type == CollisionShape::Type::Box) return g.shapes[0];
    }
    throw std::runtime_error("gripper link '" + link + "' with a single box collision shape not found");
  };
  GripperSpec s;
  const JointVector zero(model.dof(), 0.0);
  const Pose T_grasp = model.fk_grasp(zero);
  const CollisionObject& palm = box_of("gripper_base");
  s.palm_size = palm.shape.size;
  s.T_grasp_palm = T_grasp.inverse() * model.fk(zero, "gripper_base") * palm.pose;
  const CollisionObject& finger = box_of("gripper_finger_r");
  s.finger_size = finger.shape.size;
  s.finger_centre_z = (T_grasp.inverse() * model.fk(zero, "gripper_finger_r", 0) * finger.pose).translation().z();
  box_of("gripper_finger_l");
  if (const auto g = model.gripper_limits()) {
    s.max_opening = 2 * g->upper;
    s.max_force = g->effort;
  }
  return s;
}

namespace {

std::string fmt(double v, int precision = 3) {
  std::ostringstream s;
  s.precision(precision);
  s << std::fixed << v;
  return s.str();
}

/// One Bullet world per call: nothing carries over, so equal inputs give equal runs.
struct Sim {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  detail::ShapeStore shapes;
  std::vector<std::unique_ptr<btDefaultMotionState>> states;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<std::unique_ptr<btTypedConstraint>> constraints;

  ~Sim() {
    for (auto& c : constraints) world.removeConstraint(c.get());
    for (auto& b : bodies) world.removeRigidBody(b.get());
  }

  btRigidBody* add(btCollisionShape* shape, const btTransform& T, double mass, const btVector3& inertia) {
    states.push_back(std::make_unique<btDefaultMotionState>(T));
    btRigidBody::btRigidBodyConstructionInfo info(btScalar(mass), states.back().get(), shape, inertia);
    bodies.push_back(std::make_unique<btRigidBody>(info));
    world.addRigidBody(bodies.back().get());
    return bodies.back().get();
  }
};

struct SceneBody {
  std::string name;
  std::vector<std::string> part_names;  ///< per compound child
  btRigidBody* body = nullptr;
  bool dynamic = false;
  btTransform T_body_com;  ///< principal frame (centre of mass) in the body frame
  double start_z = 0;
};

SceneBody add_scene_body(Sim& sim, const PhysicsBody& b) {
  if (b.parts.empty()) throw std::invalid_argument("physics body '" + b.name + "' has no shapes");
  SceneBody out;
  out.name = b.name;
  for (const auto& p : b.parts) out.part_names.push_back(p.name);
  out.dynamic = b.mass > 0;
  out.T_body_com.setIdentity();
  btCollisionShape* shape = nullptr;
  btVector3 inertia(0, 0, 0);
  if (!out.dynamic) {
    shape = sim.shapes.make_compound(b.parts, false);
  } else {
    // Bullet takes the body origin as the centre of mass, so shift the parts
    // into their principal frame (masses by volume) and remember the shift.
    btCompoundShape* raw = sim.shapes.make_compound(b.parts, true);
    std::vector<btScalar> masses;
    double total_volume = 0;
    for (const auto& p : b.parts) total_volume += std::max(1e-9, p.shape.volume());
    for (const auto& p : b.parts) masses.push_back(btScalar(b.mass * std::max(1e-9, p.shape.volume()) / total_volume));
    btTransform principal;
    raw->calculatePrincipalAxisTransform(masses.data(), principal, inertia);
    std::vector<CollisionObject> shifted = b.parts;
    const Pose P = from_bt(principal);
    for (auto& p : shifted) p.pose = P.inverse() * p.pose;
    shape = sim.shapes.make_compound(shifted, true);
    out.T_body_com = principal;
  }
  out.body = sim.add(shape, to_bt(b.pose) * out.T_body_com, out.dynamic ? b.mass : 0.0, inertia);
  out.body->setFriction(btScalar(b.friction));
  out.body->setRollingFriction(btScalar(b.rolling_friction));
  out.body->setSpinningFriction(btScalar(b.spinning_friction));
  out.body->setRestitution(btScalar(b.restitution));
  if (!out.dynamic) out.body->setCollisionFlags(out.body->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
  return out;
}

bool touching(btDispatcher& d, const btCollisionObject* a, const btCollisionObject* b) {
  for (int i = 0; i < d.getNumManifolds(); ++i) {
    const btPersistentManifold* m = d.getManifoldByIndexInternal(i);
    const bool match = (m->getBody0() == a && m->getBody1() == b) || (m->getBody0() == b && m->getBody1() == a);
    if (!match) continue;
    for (int k = 0; k < m->getNumContacts(); ++k)
      if (m->getContactPoint(k).getDistance() < btScalar(0.002)) return true;
  }
  return false;
}

/// Contact points of `finger` on `body` per child shape (part) of the body.
void count_part_contacts(btDispatcher& d, const btCollisionObject* finger, const btCollisionObject* body,
                         std::vector<int>& per_part) {
  for (int i = 0; i < d.getNumManifolds(); ++i) {
    const btPersistentManifold* m = d.getManifoldByIndexInternal(i);
    const bool body_first = m->getBody0() == body && m->getBody1() == finger;
    if (!body_first && !(m->getBody0() == finger && m->getBody1() == body)) continue;
    for (int k = 0; k < m->getNumContacts(); ++k) {
      const btManifoldPoint& pt = m->getContactPoint(k);
      if (pt.getDistance() >= btScalar(0.002)) continue;
      const int child = body_first ? pt.m_index0 : pt.m_index1;
      if (child >= 0 && child < static_cast<int>(per_part.size())) ++per_part[static_cast<size_t>(child)];
    }
  }
}

Pose noisy(const Pose& T, const GraspSimOptions& o) {
  if (o.position_noise <= 0 && o.orientation_noise <= 0) return T;
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> n(0.0, 1.0);
  const Vec3 dp(n(rng) * o.position_noise, n(rng) * o.position_noise, n(rng) * o.position_noise);
  const Vec3 dr(n(rng) * o.orientation_noise, n(rng) * o.orientation_noise, n(rng) * o.orientation_noise);
  Pose out = T;
  out.translation() += dp;
  if (dr.norm() > 0) out.linear() = Eigen::AngleAxisd(dr.norm(), dr.normalized()).toRotationMatrix() * T.linear();
  return out;
}

}  // namespace

GraspOutcome simulate_grasp(const std::vector<PhysicsBody>& bodies, const std::string& target, const Grasp& grasp,
                            const GripperSpec& g, const GraspSimOptions& o) {
  if (!(o.time_step > 0)) throw std::invalid_argument("time step must be positive");
  GraspOutcome out;
  const double force = std::min(o.finger_force, g.max_force);
  const double half_open = 0.5 * std::clamp(grasp.width, 0.0, g.max_opening);

  Sim sim;
  sim.world.setGravity(btVector3(0, 0, btScalar(-9.81)));
  btContactSolverInfo& info = sim.world.getSolverInfo();
  info.m_numIterations = o.solver_iterations;
  info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;  // friction in both tangent directions
  info.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;            // deterministic order

  std::vector<SceneBody> scene;
  for (const auto& b : bodies) scene.push_back(add_scene_body(sim, b));
  const auto target_it = std::find_if(scene.begin(), scene.end(), [&](const SceneBody& s) { return s.name == target; });
  if (!target.empty() && target_it == scene.end()) throw std::invalid_argument("target '" + target + "' is not in the scene");

  // Palm: kinematic, driven along the trajectory (Bullet derives its velocity).
  const Pose T_grasp = noisy(grasp.T_base_grasp, o);
  const Vec3 approach = T_grasp.linear().col(2);
  Pose T_pre = T_grasp;
  T_pre.translation() -= o.approach_distance * approach;
  btBoxShape* palm_shape = static_cast<btBoxShape*>(sim.shapes.make(CollisionShape::box(g.palm_size), true));
  btRigidBody* palm = sim.add(palm_shape, to_bt(T_pre * g.T_grasp_palm), 0, btVector3(0, 0, 0));
  palm->setCollisionFlags(palm->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  palm->setActivationState(DISABLE_DEACTIVATION);
  palm->setFriction(btScalar(g.finger_friction));

  // Fingers: dynamic boxes on sliders, their x axis pointing outwards along +-y.
  const Pose T_palm_grasp = g.T_grasp_palm.inverse();
  std::array<btRigidBody*, 2> fingers{};
  std::array<btSliderConstraint*, 2> sliders{};
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;
    // Finger frame at closed position (inner face on the grasp centre plane), x outwards.
    Pose T_grasp_finger0 = Pose::Identity();
    T_grasp_finger0.translation() = Vec3(0, sign * 0.5 * g.finger_size.y(), g.finger_centre_z);
    T_grasp_finger0.linear() = Eigen::AngleAxisd(sign * std::numbers::pi / 2, Vec3::UnitZ()).toRotationMatrix();  // x -> +-y
    Pose T_grasp_finger = T_grasp_finger0;
    T_grasp_finger.translation().y() += sign * half_open;
    // The box is built in grasp-aligned axes; in the finger frame (x outwards) it is rotated.
    btCompoundShape* rotated = sim.shapes.make_compound(
        {{"finger", Pose(Eigen::AngleAxisd(-sign * std::numbers::pi / 2, Vec3::UnitZ())), CollisionShape::box(g.finger_size)}}, true);
    btVector3 finger_inertia;
    rotated->calculateLocalInertia(btScalar(g.finger_mass), finger_inertia);
    btRigidBody* f = sim.add(rotated, to_bt(T_pre * T_grasp_finger), g.finger_mass, finger_inertia);
    f->setActivationState(DISABLE_DEACTIVATION);
    f->setFriction(btScalar(g.finger_friction));
    f->setSpinningFriction(btScalar(g.finger_spinning_friction));
    auto slider = std::make_unique<btSliderConstraint>(*palm, *f, to_bt(T_palm_grasp * T_grasp_finger0),
                                                       btTransform::getIdentity(), true);
    slider->setLowerLinLimit(0);
    slider->setUpperLinLimit(btScalar(0.5 * g.max_opening));
    slider->setLowerAngLimit(0);
    slider->setUpperAngLimit(0);
    slider->setPoweredLinMotor(true);
    sim.world.addConstraint(slider.get(), true);
    sliders[side] = slider.get();
    fingers[side] = f;
    sim.constraints.push_back(std::move(slider));
  }

  auto set_palm = [&](const Pose& T_base_grasp) {
    palm->getMotionState()->setWorldTransform(to_bt(T_base_grasp * g.T_grasp_palm));
  };
  // Position hold: a stiff, strong servo on the slider (used while not squeezing).
  auto hold_fingers = [&](double half) {
    for (auto* s : sliders) {
      s->setMaxLinMotorForce(btScalar(g.max_force));
      s->setTargetLinMotorVelocity(btScalar(std::clamp(20.0 * (half - s->getLinearPos()), -0.2, 0.2)));
    }
  };
  auto step = [&]() {
    sim.world.stepSimulation(btScalar(o.time_step), 0);
    ++out.steps;
  };
  auto steps_for = [&](double seconds) { return std::max(1, static_cast<int>(std::ceil(seconds / o.time_step))); };

  // 1. settle with the open gripper at the pre-grasp pose
  for (int i = 0, n = steps_for(o.settle_time); i < n; ++i) {
    set_palm(T_pre);
    hold_fingers(half_open);
    step();
  }
  for (auto& s : scene) s.start_z = s.body->getCenterOfMassPosition().z();

  // 2. approach
  const int n_approach = steps_for(o.approach_distance / o.approach_speed);
  for (int i = 1; i <= n_approach; ++i) {
    Pose T = T_grasp;
    T.translation() -= (1.0 - static_cast<double>(i) / n_approach) * o.approach_distance * approach;
    set_palm(T);
    hold_fingers(half_open);
    step();
  }

  // 3. close with the force-limited motor until the fingers stall
  for (auto* s : sliders) {
    s->setMaxLinMotorForce(btScalar(force));
    s->setTargetLinMotorVelocity(btScalar(-o.close_speed));
  }
  int still = 0;
  std::array<double, 2> last{sliders[0]->getLinearPos(), sliders[1]->getLinearPos()};
  for (int i = 0, n = steps_for(o.max_close_time); i < n; ++i) {
    set_palm(T_grasp);
    step();
    if (target_it != scene.end()) {
      for (auto* f : fingers) out.target_touched |= touching(sim.dispatcher, f, target_it->body);
    }
    // Stalled: both fingers slower than 2 mm/s for 0.1 s (squeezing or shut).
    bool stalled = true;
    for (int k = 0; k < 2; ++k) {
      const double pos = sliders[k]->getLinearPos();
      stalled &= std::abs(pos - last[k]) < 2e-3 * o.time_step;
      last[k] = pos;
    }
    still = stalled ? still + 1 : 0;
    if (still * o.time_step > 0.1) break;
  }

  // 4. lift straight up, 5. hold (only when the arm's lift really runs)
  const int n_lift = o.lift ? steps_for(o.lift_height / o.lift_speed) : 0;
  out.lift_ran = o.lift;
  Pose T_up = T_grasp;
  for (int i = 1; i <= n_lift; ++i) {
    T_up = T_grasp;
    T_up.translation().z() += o.lift_height * static_cast<double>(i) / n_lift;
    set_palm(T_up);
    step();
  }
  for (int i = 0, n = o.lift ? steps_for(o.hold_time) : 0; i < n; ++i) {
    set_palm(T_up);
    step();
  }

  // Outcome
  out.final_opening = sliders[0]->getLinearPos() + sliders[1]->getLinearPos();
  double best_lift = 0, held_lift = 0;
  const SceneBody* held_scene = nullptr;
  for (auto& s : scene) {
    if (!s.dynamic) continue;
    const Pose T_body = from_bt(s.body->getCenterOfMassTransform() * s.T_body_com.inverse());
    out.final_poses.emplace_back(s.name, T_body);
    const double lift = s.body->getCenterOfMassPosition().z() - s.start_z;
    const bool held = touching(sim.dispatcher, fingers[0], s.body) && touching(sim.dispatcher, fingers[1], s.body);
    if (target_it != scene.end() && &s == &*target_it) out.target_lift = lift;
    if (held && (out.held_body.empty() || lift > held_lift)) {
      held_lift = lift;
      out.held_body = s.name;
      held_scene = &s;
    }
    if (o.lift && held && lift >= o.min_lift && lift > best_lift) {
      best_lift = lift;
      out.lifted_body = s.name;
    }
  }
  if (held_scene) {
    // The part in the fingers: contact points per part, parts both fingers touch first.
    const size_t n = held_scene->part_names.size();
    std::vector<int> left(n, 0), right(n, 0);
    count_part_contacts(sim.dispatcher, fingers[0], held_scene->body, left);
    count_part_contacts(sim.dispatcher, fingers[1], held_scene->body, right);
    std::map<std::string, std::pair<int, int>> score;  // part -> (fingers touching, contact points)
    std::map<std::string, std::pair<bool, bool>> by;
    for (size_t k = 0; k < n; ++k) {
      const std::string& name = held_scene->part_names[k];
      by[name].first |= left[k] > 0;
      by[name].second |= right[k] > 0;
      score[name].second += left[k] + right[k];
    }
    std::pair<int, int> best{0, 0};
    for (auto& [name, sc] : score) {
      sc.first = int(by[name].first) + int(by[name].second);
      if (sc > best) {
        best = sc;
        out.held_part = name;
      }
    }
  }
  out.lifted_height = best_lift;
  const bool closed_fully = out.final_opening < 1e-3;
  if (!out.lifted_body.empty() && (target.empty() || out.lifted_body == target)) {
    out.success = true;
    out.reason = "'" + out.lifted_body + "' held and lifted " + fmt(best_lift) + " m";
  } else if (!out.lifted_body.empty()) {
    out.reason = "lifted '" + out.lifted_body + "' instead of the target '" + target + "'";
  } else if (!o.lift) {
    out.reason = out.held_body.empty() ? "closed without a lift; nothing between the fingers"
                                       : "closed on '" + out.held_body + "' without a lift (the lift did not run)";
  } else if (closed_fully && !out.target_touched) {
    out.reason = "fingers closed on air: nothing between the fingers";
  } else if (out.target_touched) {
    out.reason = "target '" + target + "' slipped: it rose " + fmt(out.target_lift) + " m of the required " +
                 fmt(o.min_lift) + " m";
  } else {
    out.reason = "the fingers never touched the target; nothing was lifted";
  }
  return out;
}

}  // namespace bcse::robot
