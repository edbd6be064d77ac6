// The one door to the simulated world's ground truth. Metrics and oracle stages read it here,
// and every read is reported to an observer so the run record can name the reader.
#pragma once

#include <bcse/types.hpp>
#include <bcse/world/scene.hpp>
#include <bcse/world/world.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace bcse::world {

struct TargetTruth {
  std::string object;
  std::string part;  ///< empty: the whole object
  std::uint16_t instance_id = 0;
  std::uint16_t part_id = 0;  ///< 0 when the target is a whole object
  /// Oriented box in the base frame, computed from the geometry at its final pose (not hand-annotated).
  OrientedBox3 box;
};

class GroundTruth {
 public:
  using Observer = std::function<void(std::string_view accessor)>;

  GroundTruth(std::shared_ptr<const Scene> scene, std::shared_ptr<const History> history);

  /// Called with the accessor name on every read.
  void set_observer(Observer observer) { observer_ = std::move(observer); }

  const EventRecord& event_log() const;
  std::size_t frame_count() const;
  std::uint16_t instance_id(const std::string& body) const;
  std::uint16_t part_id(const std::string& body, const std::string& part) const;
  Pose pose(const std::string& body, std::size_t frame) const;
  Pose final_pose(const std::string& body) const;
  const MaskImage& instance_mask(std::size_t frame) const;
  const MaskImage& part_mask(std::size_t frame) const;

  TargetTruth target(const std::string& query_id) const;
  /// Pixels of the query's target in a frame's masks (the last frame is the initial observation).
  std::size_t target_pixels(const std::string& query_id, std::size_t frame) const;
  bool target_visible(const std::string& query_id, std::size_t frame, std::size_t min_pixels = 20) const;

 private:
  void note(std::string_view what) const {
    if (observer_) observer_(what);
  }
  std::shared_ptr<const Scene> scene_;
  std::shared_ptr<const History> history_;
  Observer observer_;
};

/// Pixels in `mask` equal to `id`.
std::size_t count_pixels(const MaskImage& mask, std::uint16_t id);
/// The part's oriented box in the base frame when its body is at `T_base_body`.
OrientedBox3 part_box(const Body& body, int part_index, const Pose& T_base_body);

}  // namespace bcse::world
