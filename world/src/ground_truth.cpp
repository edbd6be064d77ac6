#include <bcse/world/ground_truth.hpp>

#include <stdexcept>

namespace bcse::world {

std::size_t count_pixels(const MaskImage& mask, std::uint16_t id) {
  std::size_t n = 0;
  for (auto v : mask.data) n += v == id;
  return n;
}

OrientedBox3 part_box(const Body& body, int part_index, const Pose& T) {
  Eigen::AlignedBox3d local;
  if (part_index < 0) local = body.local_bounds();
  else
    for (const auto& p : body.parts.at(part_index).primitives) local.extend(bounds(p));
  OrientedBox3 box;
  box.center = T * local.center();
  box.rotation = T.linear();
  box.extents = local.sizes();
  return box;
}

GroundTruth::GroundTruth(std::shared_ptr<const Scene> scene, std::shared_ptr<const History> history)
    : scene_(std::move(scene)), history_(std::move(history)) {
  if (!scene_ || !history_) throw std::invalid_argument("GroundTruth needs a scene and its history");
  if (history_->truth.empty()) throw std::invalid_argument("GroundTruth: the history has no frames");
}

const EventRecord& GroundTruth::event_log() const {
  note("event_log");
  return history_->events;
}

std::size_t GroundTruth::frame_count() const { return history_->truth.size(); }

static int body_or_throw(const Scene& s, const std::string& name) {
  const int i = s.find(name);
  if (i < 0) throw std::out_of_range("ground truth: no body '" + name + "' in scene " + s.name);
  return i;
}

std::uint16_t GroundTruth::instance_id(const std::string& body) const {
  note("instance_id");
  return Scene::instance_id(body_or_throw(*scene_, body));
}

std::uint16_t GroundTruth::part_id(const std::string& body, const std::string& part) const {
  note("part_id");
  const int b = body_or_throw(*scene_, body);
  const int p = scene_->bodies[b].part_index(part);
  if (p < 0) throw std::out_of_range("ground truth: '" + body + "' has no part '" + part + "'");
  return scene_->part_id(b, p);
}

Pose GroundTruth::pose(const std::string& body, std::size_t frame) const {
  note("pose");
  return history_->truth.at(frame).poses.at(body_or_throw(*scene_, body));
}

Pose GroundTruth::final_pose(const std::string& body) const {
  note("final_pose");
  return history_->truth.back().poses.at(body_or_throw(*scene_, body));
}

const MaskImage& GroundTruth::instance_mask(std::size_t frame) const {
  note("instance_mask");
  return history_->truth.at(frame).instance;
}

const MaskImage& GroundTruth::part_mask(std::size_t frame) const {
  note("part_mask");
  return history_->truth.at(frame).part;
}

TargetTruth GroundTruth::target(const std::string& query_id) const {
  note("target");
  for (const auto& q : scene_->queries) {
    if (q.id != query_id) continue;
    TargetTruth t;
    t.object = q.target_object;
    t.part = q.target_part;
    const int b = body_or_throw(*scene_, q.target_object);
    t.instance_id = Scene::instance_id(b);
    const int p = q.target_part.empty() ? -1 : scene_->bodies[b].part_index(q.target_part);
    t.part_id = p < 0 ? 0 : scene_->part_id(b, p);
    t.box = part_box(scene_->bodies[b], p, history_->truth.back().poses.at(b));
    return t;
  }
  throw std::out_of_range("ground truth: no query '" + query_id + "' in scene " + scene_->name);
}

std::size_t GroundTruth::target_pixels(const std::string& query_id, std::size_t frame) const {
  const TargetTruth t = target(query_id);
  note("target_pixels");
  const FrameTruth& f = history_->truth.at(frame);
  if (f.instance.empty()) throw std::logic_error("ground truth: masks were not kept (HistoryOptions::keep_masks)");
  return t.part_id ? count_pixels(f.part, t.part_id) : count_pixels(f.instance, t.instance_id);
}

bool GroundTruth::target_visible(const std::string& query_id, std::size_t frame, std::size_t min_pixels) const {
  return target_pixels(query_id, frame) >= min_pixels;
}

}  // namespace bcse::world
