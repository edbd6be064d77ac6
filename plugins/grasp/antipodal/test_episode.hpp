// Test and benchmark helper: one episode of a single-query scene with the
// shipped sim driver and TSDF modules, the grasp stage run as the program runs it.
#pragma once

#include "antipodal.hpp"

#include <bcse/framework/loader.hpp>
#include <bcse/roles/mapping.hpp>
#include <bcse/roles/robot_driver.hpp>
#include <bcse/testing.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace bcse::grasp::testing_support {

using namespace bcse;
namespace fs = std::filesystem;

inline const std::string kScenes = BCSE_GRASP_TEST_SCENES;

inline Registry& modules() {
  static Registry reg;
  static bool loaded = false;
  if (!loaded) {
    for (const char* m : {BCSE_SIM_MODULE, BCSE_TSDF_MODULE}) {
      PluginLoadError err;
      if (!load_plugin(m, reg, err)) throw std::runtime_error(err.str());
    }
    loaded = true;
  }
  return reg;
}

inline bcse::testing::StageHarness make(const std::string& type, const std::map<std::string, std::string>& params,
                           std::uint64_t seed) {
  const StageType* t = modules().find(type);
  if (!t) throw std::runtime_error("no stage type " + type);
  return bcse::testing::StageHarness(t->spec, t->factory(), params, seed);
}

/// The harness's context with the episode's driver behind ctx.robot().
struct WithRobot : Context {
  Context& base;
  RobotDriver* driver;
  fs::path out;
  WithRobot(Context& b, RobotDriver* d, fs::path o = {}) : base(b), driver(d), out(std::move(o)) {}
  const std::string& instance_name() const override { return base.instance_name(); }
  std::uint64_t seed() const override { return base.seed(); }
  void log(LogLevel l, std::string_view m) const override { base.log(l, m); }
  fs::path output_dir() const override { return out; }
  const GroundTruth* ground_truth() override { return driver->ground_truth(); }
  RobotDriver* robot() override { return driver; }
};

struct Outcome {
  bool planned = false, lifted = false, refined = false, abstained = false;
  std::string grasped, collided, reason;
  int views = 0;
};

/// One episode of a single-query scene with the grasp stage run as the program runs it.
struct Episode {
  bcse::testing::StageHarness driver_h, mapping_h, grasp_h;
  RobotDriver& driver;
  MappingBackend& mapping;
  grasp::Antipodal& grasps;
  std::shared_ptr<Map> map;
  RgbdFrame frame;
  Vec3 p_star = Vec3::Zero();

  Episode(const std::string& scene, std::uint64_t seed, const std::string& dir = kScenes,
          const std::string& query = {})
      : driver_h(make("robot_driver.sim", {{"scene", dir + "/" + scene}, {"history_speed", "4.0"}}, seed)),
        mapping_h(make("mapping.tsdf", {}, seed)),
        grasp_h(bcse::testing::StageHarness::of<grasp::Antipodal>({}, seed)),
        driver(dynamic_cast<RobotDriver&>(driver_h.stage())),
        mapping(dynamic_cast<MappingBackend&>(mapping_h.stage())),
        grasps(dynamic_cast<grasp::Antipodal&>(grasp_h.stage())) {
    EpisodeSpec e;
    e.scene = dir + "/" + scene;
    e.query = query;
    e.seed = seed;
    driver_h.reset(e);
    grasp_h.reset(e);
    const Video v = driver.history(driver_h.context());
    frame = *v.frames.back();
    map = mapping.create(frame, nullptr, mapping_h.context());
    p_star = visible_point(frame);
  }

  /// The target's pixel nearest the middle of its mask (part mask for a part), lifted.
  Vec3 visible_point(const RgbdFrame& f) const {
    const GroundTruth& gt = *driver.ground_truth();
    const std::string target = gt.target();
    const bool part = target.find('.') != std::string::npos;
    const auto mask = part ? gt.part_mask(f.stamp) : gt.instance_mask(f.stamp);
    const int id = gt.mask_id(target);
    std::vector<std::pair<int, int>> px;
    double su = 0, sv = 0;
    for (int y = 0; y < mask->height; ++y)
      for (int x = 0; x < mask->width; ++x)
        if (mask->at(x, y) == id && f.depth.at(x, y) > 0) px.emplace_back(x, y), su += x, sv += y;
    if (px.empty()) throw std::runtime_error("target not visible in the test scene");
    su /= double(px.size()), sv /= double(px.size());
    auto best = *std::min_element(px.begin(), px.end(), [&](auto a, auto b) {
      return std::hypot(a.first - su, a.second - sv) < std::hypot(b.first - su, b.second - sv);
    });
    const float d = f.depth.at(best.first, best.second);
    return f.T_base_camera * f.intrinsics.unproject(best.first + 0.5, best.second + 0.5, d);
  }

  Outcome run(int view_budget = 2, const OrientedBox3* box = nullptr) {
    Outcome o;
    WithRobot ctx(grasp_h.context(), &driver, std::getenv("BCSE_GRASP_TEST_OUT") ? fs::path(std::getenv("BCSE_GRASP_TEST_OUT")) : fs::path());
    for (int step = 0; step < 4; ++step) {
      const GraspRequest req{*map, p_star, box, &frame, o.views < view_budget};
      const GraspProposal p = grasps.generate(req, ctx);
      o.reason = p.reason;
      if (p.plan) {
        o.planned = true;
        const GraspResult r = driver.grasp(*p.plan, map.get(), driver_h.context());
        o.lifted = r.lifted;
        o.reason = r.reason;
        break;
      }
      if (!p.refine) {
        o.abstained = true;
        break;
      }
      o.refined = true;
      if (!driver.move_camera(p.refine->T_base_camera, map.get(), driver_h.context()).ok) break;
      ++o.views;
      frame = driver.observe(driver_h.context());
      mapping.integrate(*map, frame, nullptr, mapping_h.context());
    }
    o.grasped = driver.ground_truth()->grasped();
    o.collided = driver.ground_truth()->collided();
    return o;
  }
};

}  // namespace bcse::grasp::testing_support
