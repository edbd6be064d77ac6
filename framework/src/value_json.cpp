#include "value_json.hpp"

#include "bcse/roles/belief.hpp"

namespace bcse {
using nlohmann::json;

static json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }
static json pose(const Pose& p) {
  Eigen::Quaterniond q(p.rotation());
  return {{"t", vec(p.translation())}, {"q_wxyz", json::array({q.w(), q.x(), q.y(), q.z()})}};
}

json value_to_json(const Value& v) {
  if (v.is<bool>()) return v.as<bool>();
  if (v.is<std::int64_t>()) return v.as<std::int64_t>();
  if (v.is<double>()) return v.as<double>();
  if (v.is<std::string>()) return v.as<std::string>();
  if (v.is<Vec3>()) return vec(v.as<Vec3>());
  if (v.is<Pose>()) return pose(v.as<Pose>());
  if (v.is<Pixel>()) return json::array({v.as<Pixel>().u, v.as<Pixel>().v});
  if (v.is<Box2D>()) {
    const auto& b = v.as<Box2D>();
    return json::array({b.x0, b.y0, b.x1, b.y1});
  }
  if (v.is<OrientedBox3>()) {
    const auto& b = v.as<OrientedBox3>();
    Eigen::Quaterniond q(b.rotation);
    return {{"center", vec(b.center)}, {"q_wxyz", json::array({q.w(), q.x(), q.y(), q.z()})}, {"extents", vec(b.extents)}};
  }
  if (v.is<EventRecord>()) {
    json a = json::array();
    for (const auto& e : v.as<EventRecord>())
      a.push_back({{"action", e.action}, {"object", e.object}, {"other", e.other}});
    return a;
  }
  if (v.is<Track3D>()) {
    json a = json::array();
    for (const auto& p : v.as<Track3D>().points) a.push_back(vec(p));
    return a;
  }
  if (v.is<Grasp>()) return {{"pose", pose(v.as<Grasp>().T_base_grasp)}, {"width", v.as<Grasp>().width}};
  if (v.is<ViewCandidate>()) return {{"pose", pose(v.as<ViewCandidate>().T_base_camera)}, {"score", v.as<ViewCandidate>().score}};
  if (v.is<JointVector>()) return v.as<JointVector>();
  if (v.is<GraspList>()) return {{"type", "GraspList"}, {"size", v.as<GraspList>().size()}};
  if (v.is<ViewList>()) return {{"type", "ViewList"}, {"size", v.as<ViewList>().size()}};
  if (v.is<Video>()) return {{"type", "Video"}, {"frames", v.as<Video>().frames.size()}};
  if (v.is<Belief>()) return {{"type", "Belief"}, {"hypotheses", v.as<Belief>().cells.size()}};
  return {{"type", v.type()}};
}

json param_to_json(const ParamValue& v) {
  return std::visit([](const auto& x) { return json(x); }, v);
}

}  // namespace bcse
