// View scoring benchmarks, side by side on one map and belief (the issue's
// conditions): a 1 cm grid over a 0.6 x 0.6 x 0.4 m workspace after one view
// (table, two walls, their shadows unknown), an event-prior belief behind a wall;
// belief_visibility on 64 candidates (2 threads), breyer_ig on its 16 views.
//   ./build/bin/bench_view_scoring
#include "../breyer_ig/breyer_ig.hpp"
#include "belief_visibility.hpp"

#include "../../../tests/support/grid_map.hpp"

#include <benchmark/benchmark.h>
#include <bcse/testing.hpp>

using namespace bcse;
using bcse::testing::GridMap;

namespace {

Pose look_at(const Vec3& eye, const Vec3& target) {
  const Vec3 z = (target - eye).normalized();
  Vec3 x = z.cross(Vec3::UnitZ());
  if (x.norm() < 1e-6) x = Vec3::UnitX();
  x.normalize();
  Pose T = Pose::Identity();
  T.linear() << x, z.cross(x), z;
  T.translation() = eye;
  return T;
}

struct Fixture {
  std::shared_ptr<GridMap> map;
  Belief belief;
  RgbdFrame camera;
  OrientedBox3 box;
  ViewList views64, views16;

  Fixture() {
    VoxelGrid g = GridMap::make(Vec3(0.2, -0.3, -0.01), 0.01, 60, 60, 40, Cell::Free);
    const VoxelLattice& L = g.lattice;
    std::vector<std::uint8_t> occ(L.size(), 0);
    auto put = [&](int x0, int x1, int y0, int y1, int z0, int z1) {
      for (int z = z0; z < z1; ++z)
        for (int y = y0; y < y1; ++y)
          for (int x = x0; x < x1; ++x) occ[L.index(x, y, z)] = 1;
    };
    put(0, 60, 0, 60, 0, 1);      // table top
    put(20, 22, 10, 50, 1, 20);   // wall facing the first view
    put(38, 40, 5, 30, 1, 15);    // a lower wall further back
    const Vec3 eye(0.05, 0.0, 0.45);
    g.sdf.assign(L.size(), std::numeric_limits<float>::quiet_NaN());
    for (std::int64_t i = 0; i < std::int64_t(L.size()); ++i) {
      if (occ[i]) {
        g.cells[i] = Cell::Occupied;
        g.sdf[i] = -0.002f;
        continue;
      }
      // March towards the first camera: a cell behind an occupied one is in shadow.
      const Vec3 c = L.center(i), d = (eye - c).normalized();
      double hit = -1;
      for (double t = 0.01; t < (eye - c).norm(); t += 0.01) {
        const auto j = L.locate(c + t * d);
        if (j && occ[*j]) {
          hit = t;
          break;
        }
      }
      if (hit < 0) {
        g.sdf[i] = 0.03f;
      } else {
        g.cells[i] = Cell::Unknown;
        if (hit < 0.03) g.sdf[i] = float(-hit);  // just behind a surface: observed negative
      }
    }
    map = std::make_shared<GridMap>(g, 0.05);
    auto cells = admissible_cells(g, 0.0);
    std::vector<double> w(cells.size());
    const Vec3 mu(0.5, 0.0, 0.05);
    for (std::size_t i = 0; i < cells.size(); ++i)
      w[i] = 0.9 * std::exp(-0.5 * (L.center(cells[i]) - mu).squaredNorm() / 0.0025) + 0.1 / double(cells.size());
    belief = make_belief(L, cells, w, {});
    camera.intrinsics = {640, 480, 615.0, 615.0, 320.0, 240.0, 0.1, 2.0};
    box.center = Vec3(0.46, 0.0, 0.06);  // just behind the first wall: its rear side lies inside
    box.extents = Vec3(0.08, 0.08, 0.1);
    const Vec3 centre(0.5, 0.0, 0.1);
    for (int e = 0; e < 4; ++e)
      for (int a = 0; a < 16; ++a) {
        const double el = (30 + 12 * e) * M_PI / 180, az = a * 2 * M_PI / 16;
        ViewCandidate v;
        v.T_base_camera = look_at(centre + 0.45 * Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)), centre);
        views64.push_back(v);
      }
    const double r = 0.5 * box.extents.z() + 0.3;
    for (double th : {15.0, 30.0})
      for (int a = 0; a < 8; ++a) {
        const double t = th * M_PI / 180, az = a * 2 * M_PI / 8;
        ViewCandidate v;
        v.T_base_camera = look_at(box.center + r * Vec3(std::sin(t) * std::cos(az), std::sin(t) * std::sin(az), std::cos(t)), box.center);
        views16.push_back(v);
      }
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

template <typename S>
void run_scorer(benchmark::State& state, const std::map<std::string, std::string>& params, bool with_box, const ViewList& views) {
  Fixture& f = fixture();
  bcse::testing::StageHarness h = bcse::testing::StageHarness::of<S>(params);
  std::map<std::string, Value> in{{"views", Value::make(views)}, {"map", Value::share<Map>(f.map)},
                                  {"frame", Value::make(f.camera)}};
  if (with_box) in["box"] = Value::make(f.box);
  else in["belief"] = Value::make(f.belief);
  double best = 0;
  for (auto _ : state) best = h.run("score", in).at("best_score").as<double>();
  state.counters["best"] = best;
  state.counters["views"] = double(views.size());
}

void BM_BeliefVisibility64(benchmark::State& s) {
  run_scorer<views::BeliefVisibility>(s, {{"threads", std::to_string(s.range(0))}}, false, fixture().views64);
}
void BM_BreyerIg16(benchmark::State& s) { run_scorer<views::BreyerIg>(s, {}, true, fixture().views16); }

}  // namespace

BENCHMARK(BM_BeliefVisibility64)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BreyerIg16)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
