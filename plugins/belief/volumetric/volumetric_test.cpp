#include "volumetric.hpp"

#include "../../../tests/support/grid_map.hpp"

#include <bcse/testing.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace bcse;
using bcse::testing::GridMap;

namespace {

// 20 x 20 x 10 cells of 1 cm above the table (z = 0), all unknown.
VoxelGrid unknown_block() { return GridMap::make(Vec3(0, 0, 0), 0.01, 20, 20, 10, Cell::Unknown); }

RgbdFrame looking_down(double height, float depth_value) {
  RgbdFrame f;
  f.intrinsics = {32, 24, 30.0, 30.0, 16.0, 12.0, 0.05, 5.0};
  f.depth = DepthImage(32, 24, 1, depth_value);
  // Camera above the block's centre, z (optical axis) pointing down.
  f.T_base_camera.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  f.T_base_camera.translation() = Vec3(0.1, 0.1, height);
  return f;
}

}  // namespace

TEST(EventPrior, CovarianceIsMinimumSpreadForOnePointOrZeroLengthPath) {
  const Mat3 expect = 0.05 * 0.05 * Mat3::Identity();
  EXPECT_TRUE(belief::event_covariance({Vec3(0.1, 0.2, 0.3)}, 2.0, 0.05).isApprox(expect));
  EXPECT_TRUE(belief::event_covariance({Vec3(0.1, 0.2, 0.3), Vec3(0.1, 0.2, 0.3), Vec3(0.1, 0.2, 0.3)}, 2.0, 0.05)
                  .isApprox(expect));
}

TEST(EventPrior, TailCovarianceOfStraightPathMatchesClosedForm) {
  // Collinear along u, L = 0.3, h = L / rho = 0.15: C_tail = h^2 / 3 u u^T. The tail
  // spans three segments (0.05 + 0.05 + part of the first), unevenly sampled.
  const Vec3 u = Vec3(1, 2, -0.5).normalized();
  const Vec3 q0(0.2, -0.1, 0.05);
  std::vector<Vec3> P{q0, q0 + 0.2 * u, q0 + 0.25 * u, q0 + 0.3 * u};
  const Mat3 C = belief::tail_covariance(P, 2.0);
  const Mat3 expect = (0.15 * 0.15 / 3.0) * u * u.transpose();
  EXPECT_LT((C - expect).norm(), 1e-12) << C;
}

TEST(EventPrior, TailCovarianceOfBentPathMatchesNumericIntegral) {
  std::vector<Vec3> P{Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0.1, 0.1, 0), Vec3(0.1, 0.1, 0.05)};
  const double L = 0.25, h = L / 3.0;  // rho = 3
  // Midpoint rule over arc length s in [L - h, L].
  Mat3 num = Mat3::Zero();
  const int n = 200000;
  auto gamma = [&](double s) {
    for (std::size_t i = 1; i < P.size(); ++i) {
      const double len = (P[i] - P[i - 1]).norm();
      if (s <= len) return Vec3(P[i - 1] + (P[i] - P[i - 1]) * (s / len));
      s -= len;
    }
    return P.back();
  };
  for (int k = 0; k < n; ++k) {
    const Vec3 d = gamma(L - h + (k + 0.5) * h / n) - P.back();
    num += d * d.transpose() * (h / n);
  }
  num /= h;
  EXPECT_LT((belief::tail_covariance(P, 3.0) - num).norm(), 1e-8);
}

TEST(EventPrior, PriorSumsToOneAndKeepsMassEverywhereInOmega) {
  const VoxelGrid g = unknown_block();
  const auto cells = admissible_cells(g, 0.0);
  ASSERT_EQ(cells.size(), g.lattice.size());
  const double eps = 0.1;
  // Mean far outside Omega as well: the normalisation must not underflow.
  for (const Vec3& mu : {Vec3(0.05, 0.1, 0.03), Vec3(5, 5, 5)}) {
    auto w = belief::event_prior_weights(g.lattice, cells, mu, 0.05 * 0.05 * Mat3::Identity(), eps);
    const Belief b = make_belief(g.lattice, cells, w, {});
    double sum = 0, lowest = 1;
    for (double x : b.weights) sum += x, lowest = std::min(lowest, x);
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_GE(lowest, eps / double(cells.size()) * (1 - 1e-12));
  }
}

TEST(Omega, KeepsOnlyUnknownCellsAboveTheSupport) {
  VoxelGrid g = GridMap::make(Vec3(0, 0, -0.02), 0.01, 4, 4, 6, Cell::Unknown);
  g.cells[g.lattice.index(1, 1, 3)] = Cell::Free;
  g.cells[g.lattice.index(2, 2, 4)] = Cell::Occupied;
  const auto cells = admissible_cells(g, 0.0);
  EXPECT_EQ(cells.size(), 4u * 4u * 4u - 2u);  // 2 layers below z = 0 and 2 observed cells out
  for (auto i : cells) {
    EXPECT_GE(g.lattice.center(i).z(), 0.0);
    EXPECT_EQ(g.cells[i], Cell::Unknown);
  }
}

TEST(Likelihoods, StayInOpenZeroOne) {
  for (double miss : {1e-6, 0.1, 0.5, 1 - 1e-6})
    for (double free : {1e-6, 0.1, 1.0}) {
      ObservationModel m;
      m.point_miss = miss;
      m.free_likelihood = free;
      for (Evidence e : {Evidence::None, Evidence::Occluded, Evidence::Surface, Evidence::Free}) {
        for (double L : {depth_likelihood(e, m), negative_likelihood(e, m)}) {
          EXPECT_GT(L, 0.0);
          EXPECT_LE(L, 1.0);
        }
      }
      for (double v : {0.0, 0.3, 1.0}) {
        EXPECT_GT(miss_likelihood(v, m), 0.0);
        EXPECT_LE(miss_likelihood(v, m), 1.0);
      }
    }
}

TEST(Transmittance, OneWithoutAttenuationAndKappaThroughInfiniteUnknown) {
  for (double d : {0.0, 0.1, 10.0}) EXPECT_DOUBLE_EQ(transmittance(d, 0.0, 0.33), 1.0);
  EXPECT_DOUBLE_EQ(transmittance(std::numeric_limits<double>::infinity(), 2.0, 0.33), 0.33);
  EXPECT_DOUBLE_EQ(transmittance(0.0, 2.0, 0.33), 1.0);
  EXPECT_NEAR(transmittance(0.5, 2.0, 0.33), 0.33 + 0.67 * std::exp(-1.0), 1e-15);
}

TEST(Update, NegativeObservationLowersOnlyTheCellsItSees) {
  const VoxelGrid g = unknown_block();
  auto cells = admissible_cells(g, 0.0);
  Belief b = make_belief(g.lattice, cells, std::vector<double>(cells.size(), 1.0), {});
  const std::vector<double> before = b.weights;
  // Camera 0.2 m above the table looking down; the depth says the table (0.2 m):
  // the rays pass through every cell they see. Its narrow view covers only the middle.
  const RgbdFrame f = looking_down(0.2, 0.2f);
  apply_observation(b, f, true);
  int seen = 0, unseen = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Evidence e = classify(b.point(i), f, b.model.depth_tolerance);
    if (visible(e)) {
      ++seen;
      EXPECT_LT(b.weights[i], before[i]);
    } else {
      ++unseen;
      EXPECT_GE(b.weights[i], before[i]);
    }
  }
  EXPECT_GT(seen, 100);
  EXPECT_GT(unseen, 100);
  double sum = 0;
  for (double w : b.weights) sum += w;
  EXPECT_NEAR(sum, 1.0, 1e-12);
}

TEST(Update, InvalidDepthIsNeutral) {
  const VoxelGrid g = unknown_block();
  auto cells = admissible_cells(g, 0.0);
  Belief b = make_belief(g.lattice, cells, std::vector<double>(cells.size(), 1.0), {});
  const auto before = b.weights;
  apply_observation(b, looking_down(0.2, 0.0f), false);  // no valid depth anywhere, Point found nothing to say
  for (std::size_t i = 0; i < b.size(); ++i) EXPECT_NEAR(b.weights[i], before[i], 1e-12 * before[i]);
}

TEST(Stages, EventPriorPeaksAtTheLastTrackPointAndUniformIsFlat) {
  GridMap map(unknown_block(), 0.05);
  Track3D track;
  track.points = {Vec3(0.02, 0.02, 0.02), Vec3(0.12, 0.1, 0.03)};
  track.stamps = {0, 1};
  auto h = bcse::testing::StageHarness::of<belief::EventPriorBelief>();
  auto out = h.run("init", {{"map", Value::share<Map>(std::make_shared<GridMap>(map))},
                            {"track", Value::make(track)}});
  const Belief& b = out.at("belief").as<Belief>();
  const auto top = std::max_element(b.weights.begin(), b.weights.end()) - b.weights.begin();
  EXPECT_LT((b.point(std::size_t(top)) - track.points.back()).norm(), 0.011);
  // sigma_t from the map's occupied fraction f = 0.05 at 1 cm: -ln(0.95) / 0.01.
  EXPECT_NEAR(b.model.sigma_t, -std::log(0.95) / 0.01, 1e-9);

  auto u = bcse::testing::StageHarness::of<belief::UniformBelief>({{"sigma_t_source", "fixed"}});
  auto out2 = u.run("init", {{"map", Value::share<Map>(std::make_shared<GridMap>(map))}});
  const Belief& bu = out2.at("belief").as<Belief>();
  for (double w : bu.weights) EXPECT_DOUBLE_EQ(w, 1.0 / double(bu.size()));
  EXPECT_DOUBLE_EQ(bu.model.sigma_t, 2.0);
}

TEST(Stages, EmptyOmegaIsAClearError) {
  auto h = bcse::testing::StageHarness::of<belief::UniformBelief>();
  GridMap map(GridMap::make(Vec3(0, 0, 0), 0.01, 4, 4, 4, Cell::Free));
  try {
    h.run("init", {{"map", Value::share<Map>(std::make_shared<GridMap>(map))}});
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("admissible workspace is empty"), std::string::npos);
  }
}

TEST(EventPrior, TrackEndingInMidAirRestsOnTheSupport) {
  Mat3 S = 0.05 * 0.05 * Mat3::Identity();
  // 0.25 m up, support at 0, rest 0.05: a drop of 0.2 m, half of it as a standard deviation.
  const Vec3 mu = belief::rest_on_support(Vec3(0.3, 0.1, 0.25), S, 0.0, 0.05);
  EXPECT_TRUE(mu.isApprox(Vec3(0.3, 0.1, 0.05)));
  EXPECT_NEAR(S(2, 2), 0.05 * 0.05 + 0.1 * 0.1, 1e-12);
  EXPECT_NEAR(S(0, 0), 0.05 * 0.05, 1e-12);
  // At or below the rest height nothing changes.
  Mat3 S2 = S;
  EXPECT_TRUE(belief::rest_on_support(Vec3(0.3, 0.1, 0.04), S2, 0.0, 0.05).isApprox(Vec3(0.3, 0.1, 0.04)));
  EXPECT_TRUE(S2.isApprox(S));
}
