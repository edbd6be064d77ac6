// Bullet collision checking of the arm against itself and a scene, for single
// configurations and for whole joint-space paths. Not thread-safe: one checker
// per thread (Bullet's broadphase is not re-entrant).
#pragma once

#include <bcse/robot/collision_object.hpp>
#include <bcse/robot/robot_model.hpp>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace bcse::robot {

struct CheckResult {
  bool ok = true;
  std::string reason;  ///< e.g. "link4 collides with table (penetration 3.1 mm)"
};

struct PathCheckResult {
  bool ok = true;
  std::string reason;
  int first_bad_index = -1;  ///< index into the densified samples (see interpolate())
  int samples = 0;           ///< samples checked
};

/// One colliding pair; `other` is a link (self-collision) or a scene object.
struct Contact {
  std::string link, other;
  bool self = false;
  double distance = 0;  ///< signed; negative is penetration (metres)
};

/// Motion checks never sample coarser than this, whatever the caller asks: the
/// longest joint move between two checked samples (rad) and the longest move of
/// any corner of the arm's collision boxes (m). A requested resolution may only
/// refine them.
constexpr double kMaxJointStep = 0.02;
constexpr double kMaxCartesianStep = 0.01;

struct CollisionCheckerOptions {
  /// Safety distance to the scene: closer than this counts as a collision
  /// (metres, at most 0.02: Bullet pads its broadphase boxes by that much).
  double padding = 0.0;
  /// The same between the arm's own links (their boxes are already generous).
  double self_padding = 0.0;
  /// Links that never move (the base) are not checked against the scene: the
  /// base stands on the table and that contact does not depend on q.
  bool ignore_static_links_vs_scene = true;
  /// Self-collision pairs found colliding in every one of this many sampled
  /// configurations are modelling artefacts and are disabled (0 = no sampling).
  int always_colliding_samples = 200;
};

class CollisionChecker {
 public:
  explicit CollisionChecker(RobotModelPtr model, CollisionCheckerOptions options = {});
  ~CollisionChecker();
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  const RobotModel& model() const;

  /// Replaces the scene (poses in the robot base frame). Names should be unique;
  /// reasons name the object.
  void set_scene(const CollisionScene& scene);
  void add_object(const CollisionObject& object);
  bool remove_object(const std::string& name);
  std::vector<std::string> scene_object_names() const;

  /// Gripper joint value used for the finger geometry (default: fully open).
  void set_gripper_value(double value);
  double gripper_value() const;
  /// Lets `link` touch scene object `object` (e.g. the fingers and the grasp
  /// target during the final approach). "*" as link means every link.
  void allow_contact(const std::string& link, const std::string& object);
  void clear_allowed_contacts();

  /// An object carried by `link` (pose in the link's frame), e.g. what the
  /// gripper holds: it moves with the link and is checked against the scene
  /// and the arm like a link, except against `touching` (the links holding it).
  /// Reasons name it `object.name`; its name must be new.
  void attach(const std::string& link, const CollisionObject& object, const std::vector<std::string>& touching);
  /// Drops every attached object; returns how many there were.
  size_t detach_all();
  std::vector<std::string> attached_names() const;

  /// Limits first, then self- and scene collision.
  CheckResult check_configuration(const JointVector& q);
  /// The straight joint-space segment, sampled so that no joint moves more than
  /// `resolution` rad between samples; both ends included.
  PathCheckResult check_path(const JointVector& from, const JointVector& to, double resolution = 0.02);
  /// A polyline through `waypoints`, densified the same way.
  PathCheckResult check_waypoints(const std::vector<JointVector>& waypoints, double resolution = 0.02);
  /// The samples check_path() and check_waypoints() check (first_bad_index
  /// indexes these): no joint moves more than min(resolution, kMaxJointStep)
  /// and no corner of a link's (or attached object's) collision box more than
  /// kMaxCartesianStep between two samples.
  std::vector<JointVector> samples(const JointVector& from, const JointVector& to, double resolution) const;
  std::vector<JointVector> samples(const std::vector<JointVector>& waypoints, double resolution) const;
  /// Joint-space only (no model): steps of at most min(resolution, kMaxJointStep).
  static std::vector<JointVector> interpolate(const JointVector& from, const JointVector& to, double resolution);
  static std::vector<JointVector> densify(const std::vector<JointVector>& waypoints, double resolution);

  /// Every colliding pair at q (no limit check), deepest first.
  std::vector<Contact> contacts(const JointVector& q);

  /// Self pairs never checked: joined by a joint, rigidly attached, or always
  /// colliding (over a deterministic sample of configurations; the sample uses
  /// the gripper value at construction).
  std::vector<std::pair<std::string, std::string>> disabled_self_pairs() const;
  /// Enabled self pairs that collide at q = 0: a warning about the model's
  /// geometry (kept enabled, because the pair can collide elsewhere too).
  std::vector<std::pair<std::string, std::string>> zero_pose_self_collisions() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bcse::robot
