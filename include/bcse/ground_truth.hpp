// The one door to simulation ground truth. Metrics and oracle stages use it;
// every use is recorded in the run record (see Context::ground_truth).
#pragma once

#include "bcse/export.hpp"
#include "bcse/types.hpp"

#include <optional>
#include <string>
#include <vector>

namespace bcse {

class BCSE_API GroundTruth {
 public:
  virtual ~GroundTruth();
  /// The true event log of the history video.
  virtual EventRecord events() const = 0;
  /// The query's target, "object" or "object.part".
  virtual std::string target() const = 0;
  /// The target's annotated oriented box in the robot base frame.
  virtual OrientedBox3 target_box() const = 0;
  /// Instance id of an object or part in the masks, or 0 if unknown.
  virtual int mask_id(const std::string& object_or_part) const = 0;
  /// Instance (objects) and part masks of a frame rendered by this episode,
  /// identified by its stamp; nullopt if that frame is not known.
  virtual std::optional<MaskImage> instance_mask(double stamp) const = 0;
  virtual std::optional<MaskImage> part_mask(double stamp) const = 0;
  /// The target's box (base frame) at a history frame given by its stamp, as the
  /// person moved it; nullopt for stamps not in the history.
  virtual std::optional<OrientedBox3> target_box_at(double stamp) const = 0;
  /// Pose (base frame) of the body with this instance id at a history stamp.
  virtual std::optional<Pose> instance_pose(int instance_id, double stamp) const = 0;
  /// What the last grasp lifted ("object", "object.part" or empty).
  virtual std::string grasped() const = 0;
  /// What the arm hit when a motion stopped at an unexpected contact this episode
  /// ("link5 with wall", "gripper_finger_l with red_mug.handle"), empty if nothing.
  virtual std::string collided() const { return {}; }
};

}  // namespace bcse
