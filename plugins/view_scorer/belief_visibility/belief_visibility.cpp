#include "belief_visibility.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace bcse::views {

StageSpec BeliefVisibility::spec() {
  return {.type = "view_scorer.belief_visibility",
          .description = "Eq. 5: belief mass a negative observation would downweight, times the transmittance of Eq. 3",
          .params = {param_bool("belief_weights", true,
                                "weight hypotheses by b_t; false: uniform over the hypotheses depth has not cleared"),
                     param_bool("transmittance", true, "attenuate through unknown space (false: sigma_t = 0, T = 1)"),
                     param_int("rays_x", 32, 4, 640, "rays across the image width; rows keep the aspect ratio"),
                     param_int("threads", 2, 1, 64, "views scored in parallel")}};
}

void BeliefVisibility::configure(const Params& p, Context&) {
  opt_.belief_weights = p.get_bool("belief_weights");
  transmittance_ = p.get_bool("transmittance");
  opt_.rays_x = static_cast<int>(p.get_int("rays_x"));
  threads_ = static_cast<int>(p.get_int("threads"));
}

void BeliefVisibility::score(ViewList& views, const ViewRequest& req, Context& ctx) {
  if (!req.belief) throw std::runtime_error("view_scorer.belief_visibility needs the belief (bind its 'belief' input)");
  const Belief& b = *req.belief;
  const VoxelGrid grid = req.map.grid();
  LookAhead opt = opt_;
  opt.sigma_t = transmittance_ ? b.model.sigma_t : 0.0;
  const CameraIntrinsics& k = req.camera->intrinsics;
  const LookAheadField field = lookahead_field(b, opt);
  const int n = static_cast<int>(views.size());
  const int workers = std::max(1, std::min(threads_, n));
  // Each view is independent: workers take interleaved views, so results do not
  // depend on the thread count.
  auto work = [&](int w) {
    for (int i = w; i < n; i += workers) views[i].score = lookahead_score(field, grid, k, views[i].T_base_camera, opt);
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& t : pool) t.join();
  if (!views.empty()) {
    const auto best = std::max_element(views.begin(), views.end(), [](auto& a, auto& c) { return a.score < c.score; });
    std::ostringstream s;
    s << n << " views scored, best S = " << best->score;
    ctx.log(LogLevel::Debug, s.str());
  }
}

}  // namespace bcse::views
