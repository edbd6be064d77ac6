#include "sim_ground_truth.hpp"

#include <cmath>

namespace bcse::robot_sim {

SimGroundTruth::SimGroundTruth(std::shared_ptr<const world::Scene> scene, std::shared_ptr<const world::History> history,
                               std::string query_id)
    : scene_(scene), history_(history), truth_(std::move(scene), std::move(history)), query_(std::move(query_id)) {}

EventRecord SimGroundTruth::events() const { return truth_.event_log(); }

std::string SimGroundTruth::target() const {
  const auto t = truth_.target(query_);
  return t.part.empty() ? t.object : t.object + "." + t.part;
}

OrientedBox3 SimGroundTruth::target_box() const { return truth_.target(query_).box; }

int SimGroundTruth::mask_id(const std::string& name) const {
  const auto dot = name.find('.');
  if (dot == std::string::npos) return truth_.instance_id(name);
  return truth_.part_id(name.substr(0, dot), name.substr(dot + 1));
}

std::optional<std::size_t> SimGroundTruth::history_frame(double stamp) const {
  for (std::size_t i = 0; i < history_->truth.size(); ++i) {
    if (std::abs(history_->truth[i].stamp - stamp) < 1e-9) return i;
  }
  return std::nullopt;
}

std::optional<MaskImage> SimGroundTruth::instance_mask(double stamp) const {
  if (const auto f = history_frame(stamp)) return truth_.instance_mask(*f);
  const auto it = observations_.find(stamp);
  if (it == observations_.end()) return std::nullopt;
  return it->second.first;
}

std::optional<MaskImage> SimGroundTruth::part_mask(double stamp) const {
  if (const auto f = history_frame(stamp)) return truth_.part_mask(*f);
  const auto it = observations_.find(stamp);
  if (it == observations_.end()) return std::nullopt;
  return it->second.second;
}

std::optional<OrientedBox3> SimGroundTruth::target_box_at(double stamp) const {
  const auto f = history_frame(stamp);
  if (!f) return std::nullopt;
  const auto t = truth_.target(query_);
  const int b = t.instance_id - 1;
  const int p = t.part.empty() ? -1 : scene_->bodies.at(b).part_index(t.part);
  return world::part_box(scene_->bodies.at(b), p, truth_.pose(t.object, *f));
}

std::optional<Pose> SimGroundTruth::instance_pose(int instance_id, double stamp) const {
  const auto f = history_frame(stamp);
  if (!f || instance_id < 1 || instance_id > int(scene_->bodies.size())) return std::nullopt;
  return truth_.pose(scene_->bodies[instance_id - 1].name, *f);
}

void SimGroundTruth::add_observation(double stamp, MaskImage instance, MaskImage part) {
  observations_[stamp] = {std::move(instance), std::move(part)};
}

}  // namespace bcse::robot_sim
