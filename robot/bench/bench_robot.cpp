// bench_robot: IK per camera pose, collision check per configuration and per
// path, simulated grasp. Goals: IK < 1 ms, path check < 5 ms.
#include "../tests/test_scene_fixtures.hpp"

#include <bcse/robot/collision_checker.hpp>
#include <bcse/robot/grasp_simulator.hpp>
#include <bcse/robot/robot_model.hpp>
#include <bcse/robot/safe_arm.hpp>

#include <benchmark/benchmark.h>

#include <numbers>

using namespace bcse;
using namespace bcse::robot;

namespace {
RobotModelPtr model() {
  static RobotModelPtr m = RobotModel::load(default_robot_urdf());
  return m;
}
const std::vector<fixtures::SampledView>& views() {
  static const auto v = fixtures::sample_table_views(*model(), 100, 99);
  return v;
}
const JointVector kHome{0, -0.6, 1.6, -1.0, 0, 0};
}  // namespace

static void BM_IkCameraPose(benchmark::State& state) {
  size_t i = 0, ok = 0, n = 0;
  for (auto _ : state) {
    const auto r = model()->ik_camera(views()[i++ % views().size()].T_base_camera, kHome);
    ok += r.ok;
    ++n;
    benchmark::DoNotOptimize(r);
  }
  state.counters["success"] = static_cast<double>(ok) / static_cast<double>(n);
}
BENCHMARK(BM_IkCameraPose)->Unit(benchmark::kMicrosecond);

static void BM_CheckConfiguration(benchmark::State& state) {
  CollisionChecker c(model());
  c.set_scene(fixtures::table_scene());
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(c.check_configuration(views()[i++ % views().size()].q));
}
BENCHMARK(BM_CheckConfiguration)->Unit(benchmark::kMicrosecond);

static void BM_CheckPath(benchmark::State& state) {
  CollisionChecker c(model());
  c.set_scene(fixtures::table_scene());
  size_t i = 0, samples = 0, n = 0;
  for (auto _ : state) {
    const auto& a = views()[i % views().size()].q;
    const auto& b = views()[(i + 1) % views().size()].q;
    ++i;
    const auto r = c.check_path(a, b, 0.02);
    samples += static_cast<size_t>(r.samples);
    ++n;
  }
  state.counters["samples/path"] = static_cast<double>(samples) / static_cast<double>(n);
}
BENCHMARK(BM_CheckPath)->Unit(benchmark::kMillisecond);

// What move_camera costs in the driver: IK with every solution's whole path
// checked (and the planner when the straight path is blocked).
static void BM_PlanCameraMove(benchmark::State& state) {
  auto checker = std::make_shared<CollisionChecker>(model());
  checker->set_scene(fixtures::table_scene());
  MotionOptions mo;
  mo.planner_attempts = static_cast<int>(state.range(0));
  SafeArm arm(model(), checker, views()[0].q, nullptr, mo);
  size_t i = 1, ok = 0, n = 0;
  for (auto _ : state) {
    const auto r = arm.plan_camera_to(views()[i++ % views().size()].T_base_camera);
    ok += r.ok;
    ++n;
  }
  state.counters["success"] = static_cast<double>(ok) / static_cast<double>(n);
}
BENCHMARK(BM_PlanCameraMove)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);  // arg: planner attempts

static void BM_SimulatedGrasp(benchmark::State& state) {
  const auto spec = GripperSpec::from_model(*model());
  Pose table = Pose::Identity();
  table.translation() = Vec3(0.5, 0, -0.025);
  Pose boxp = Pose::Identity();
  boxp.translation() = Vec3(0.5, 0, 0.03);
  const std::vector<PhysicsBody> bodies{
      {"table", table, {{"top", Pose::Identity(), CollisionShape::box({1.0, 1.0, 0.05})}}, 0.0, 0.8},
      {"box", boxp, {{"box", Pose::Identity(), CollisionShape::box({0.05, 0.05, 0.06})}}, 0.3, 0.6}};
  Grasp g;
  g.T_base_grasp = Pose::Identity();
  g.T_base_grasp.translation() = Vec3(0.5, 0, 0.035);
  g.T_base_grasp.linear() = Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitX()).toRotationMatrix();
  g.width = 0.08;
  for (auto _ : state) benchmark::DoNotOptimize(simulate_grasp(bodies, "box", g, spec));
}
BENCHMARK(BM_SimulatedGrasp)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
