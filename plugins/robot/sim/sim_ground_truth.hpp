// The SDK's ground-truth door for one simulated episode: the world's truth
// plus what the driver itself knows (frames it rendered, what a grasp lifted).
#pragma once

#include <bcse/ground_truth.hpp>
#include <bcse/world/ground_truth.hpp>

#include <map>
#include <memory>
#include <string>

namespace bcse::robot_sim {

class SimGroundTruth final : public GroundTruth {
 public:
  SimGroundTruth(std::shared_ptr<const world::Scene> scene, std::shared_ptr<const world::History> history,
                 std::string query_id);

  EventRecord events() const override;
  std::string target() const override;
  OrientedBox3 target_box() const override;
  int mask_id(const std::string& object_or_part) const override;
  std::optional<MaskImage> instance_mask(double stamp) const override;
  std::optional<MaskImage> part_mask(double stamp) const override;
  std::optional<OrientedBox3> target_box_at(double stamp) const override;
  std::optional<Pose> instance_pose(int instance_id, double stamp) const override;
  std::string grasped() const override { return grasped_; }
  std::string collided() const override { return collided_; }

  /// Masks of an observation the driver rendered after the history.
  void add_observation(double stamp, MaskImage instance, MaskImage part);
  void set_grasped(std::string what) { grasped_ = std::move(what); }
  void set_collided(std::string what) { collided_ = std::move(what); }

 private:
  std::optional<std::size_t> history_frame(double stamp) const;
  std::shared_ptr<const world::Scene> scene_;
  std::shared_ptr<const world::History> history_;
  world::GroundTruth truth_;
  std::string query_;
  std::map<double, std::pair<MaskImage, MaskImage>> observations_;
  std::string grasped_;
  std::string collided_;
};

}  // namespace bcse::robot_sim
