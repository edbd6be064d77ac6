// Mapping benchmarks on the 50 real 7-Scenes frames, each measured beside its peer:
//   integrate: mapping.tsdf vs Open3D 0.16 VoxelBlockGrid, 6 mm, trunc 3 cm, both cores;
//   render:    640x480 expected depth from the fused map vs VoxelBlockGrid::RayCast;
//   unknown:   ray traversal with unknown length (TsdfVolume::cast) vs OctoMap castRay
//              (unknown cells passed through) at 1 cm on maps of the same frames, one core;
//   agreement: Chamfer distance between our surface and VoxelBlockGrid's (not a timing).
// Run: build/bin/bench_mapping (after tools/bench-deps.sh for the Open3D cases).
#include "../common/nearest.hpp"
#include "../common/seven_scenes.hpp"
#include "../tsdf/tsdf_map.hpp"
#ifdef BCSE_BENCH_OCTOMAP
#include "../octomap/octomap_map.hpp"

#include <octomap/OcTree.h>
#endif
#ifdef BCSE_BENCH_OPEN3D
#include <open3d/Open3D.h>
#endif

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <sys/resource.h>

#include <filesystem>
#include <map>
#include <memory>

using namespace bcse;
using namespace bcse::mapping;

namespace {
const std::vector<double> kBounds{-2.65, -1.65, 1.23, 0.2, 0.52, 3.68};

const std::vector<RgbdFrame>& frames() {
  static const auto f = load_seven_scenes(std::filesystem::path(BCSE_SHARED_DIR) / "data/rgbd-7scenes-50");
  return f;
}
TsdfConfig tsdf_config(double voxel) {
  TsdfConfig c;
  c.lattice = lattice_over(kBounds, voxel);
  c.truncation = 0.03;
  c.max_weight = 1e6;
  c.surface_min_weight = 3;
  c.keyframes = {0, 0};
  return c;
}
const TsdfMap& fused(double voxel, std::size_t stride) {
  static std::map<std::pair<double, std::size_t>, std::unique_ptr<TsdfMap>> maps;
  auto& m = maps[{voxel, stride}];
  if (!m) {
    m = std::make_unique<TsdfMap>(tsdf_config(voxel));
    for (std::size_t i = 0; i < frames().size(); i += stride) m->integrate(frames()[i], nullptr);
  }
  return *m;
}

// CPU time of the whole process (every thread), in seconds: on a shared machine
// steadier than wall time, and what both cores together spend.
double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
struct CpuMeter {
  benchmark::State& state;
  const char* name;
  double per;  // divides the CPU time per iteration (e.g. frames)
  double t0 = process_cpu_s();
  ~CpuMeter() { state.counters[name] = 1e3 * (process_cpu_s() - t0) / (double(state.iterations()) * per); }
};

// Wall time per frame (real time: both cores work).
void per_frame(benchmark::State& state, std::size_t n) {
  state.counters["frames"] = double(n);
  state.counters["s_per_frame"] =
      benchmark::Counter(double(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_TsdfIntegrate50Frames6mm(benchmark::State& state) {
  const auto& f = frames();
  CpuMeter cpu{state, "cpu_ms_per_frame", double(f.size())};
  for (auto _ : state) {
    TsdfMap map(tsdf_config(0.006));
    for (const auto& fr : f) map.integrate(fr, nullptr);
    benchmark::DoNotOptimize(map.revision());
  }
  per_frame(state, f.size());
}
BENCHMARK(BM_TsdfIntegrate50Frames6mm)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

void BM_TsdfRenderDepth640x480(benchmark::State& state) {
  const TsdfMap& map = fused(0.006, 1);
  const RgbdFrame& fr = frames()[25];
  CpuMeter cpu{state, "cpu_ms", 1.0};
  for (auto _ : state) benchmark::DoNotOptimize(map.render_depth(fr.intrinsics, fr.T_base_camera).data.data());
}
BENCHMARK(BM_TsdfRenderDepth640x480)->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();

// The same image through the plain per-voxel walk (what render_depth did before its
// fast walk, and what the tests hold it to bit for bit): the before figure, same run.
void BM_TsdfRenderDepthPlainWalk640x480(benchmark::State& state) {
  const TsdfMap& map = fused(0.006, 1);
  const RgbdFrame& fr = frames()[25];
  CpuMeter cpu{state, "cpu_ms", 1.0};
  for (auto _ : state)
    benchmark::DoNotOptimize(map.volume().render_depth_reference(fr.intrinsics, fr.T_base_camera).data.data());
}
BENCHMARK(BM_TsdfRenderDepthPlainWalk640x480)->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();

#ifdef BCSE_BENCH_OPEN3D
namespace o3 = open3d;
o3::t::geometry::Image o3_depth(const RgbdFrame& f) {
  o3::core::Tensor t({f.depth.height, f.depth.width, 1}, o3::core::UInt16);
  auto* p = t.GetDataPtr<std::uint16_t>();
  for (std::size_t i = 0; i < f.depth.data.size(); ++i) p[i] = static_cast<std::uint16_t>(std::lround(f.depth.data[i] * 1000.0f));
  return o3::t::geometry::Image(t);
}
o3::core::Tensor o3_intrinsic(const CameraIntrinsics& k) {
  return o3::core::Tensor::Init<double>({{k.fx, 0, k.cx}, {0, k.fy, k.cy}, {0, 0, 1}});
}
o3::core::Tensor o3_extrinsic(const Pose& T_world_camera) {
  const Eigen::Matrix4d E = T_world_camera.inverse().matrix();
  o3::core::Tensor t({4, 4}, o3::core::Float64);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) t.GetDataPtr<double>()[4 * r + c] = E(r, c);
  return t;
}
o3::t::geometry::VoxelBlockGrid o3_grid() {
  return o3::t::geometry::VoxelBlockGrid({"tsdf", "weight"}, {o3::core::Float32, o3::core::Float32}, {{1}, {1}}, 0.006f,
                                         16, 20000, o3::core::Device("CPU:0"));
}
struct O3Frames {
  std::vector<o3::t::geometry::Image> depth;
  std::vector<o3::core::Tensor> extrinsic;
  o3::core::Tensor intrinsic;
};
const O3Frames& o3_frames() {
  static const O3Frames f = [] {
    O3Frames out;
    for (const auto& fr : frames()) {
      out.depth.push_back(o3_depth(fr));
      out.extrinsic.push_back(o3_extrinsic(fr.T_base_camera));
    }
    out.intrinsic = o3_intrinsic(frames()[0].intrinsics);
    return out;
  }();
  return f;
}
void o3_integrate(o3::t::geometry::VoxelBlockGrid& vbg, std::size_t i) {
  const auto& f = o3_frames();
  auto blocks = vbg.GetUniqueBlockCoordinates(f.depth[i], f.intrinsic, f.extrinsic[i], 1000.0f, 6.0f, 5.0f);
  vbg.Integrate(blocks, f.depth[i], f.intrinsic, f.extrinsic[i], 1000.0f, 6.0f, 5.0f);
}

void BM_Open3dVbgIntegrate50Frames6mm(benchmark::State& state) {
  o3_frames();
  CpuMeter cpu{state, "cpu_ms_per_frame", double(frames().size())};
  for (auto _ : state) {
    auto vbg = o3_grid();
    for (std::size_t i = 0; i < frames().size(); ++i) o3_integrate(vbg, i);
    benchmark::DoNotOptimize(vbg.GetHashMap().Size());
  }
  per_frame(state, frames().size());
}
BENCHMARK(BM_Open3dVbgIntegrate50Frames6mm)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

o3::t::geometry::VoxelBlockGrid& o3_fused() {
  static auto vbg = [] {
    auto g = o3_grid();
    for (std::size_t i = 0; i < frames().size(); ++i) o3_integrate(g, i);
    return g;
  }();
  return vbg;
}

void BM_Open3dVbgRayCast640x480(benchmark::State& state) {
  auto& vbg = o3_fused();
  const auto& f = o3_frames();
  auto blocks = vbg.GetUniqueBlockCoordinates(f.depth[25], f.intrinsic, f.extrinsic[25], 1000.0f, 6.0f, 5.0f);
  CpuMeter cpu{state, "cpu_ms", 1.0};
  for (auto _ : state) {
    auto r = vbg.RayCast(blocks, f.intrinsic, f.extrinsic[25], 640, 480, {"depth"}, 1000.0f, 0.1f, 6.0f, 3.0f, 5.0f);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Open3dVbgRayCast640x480)->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();

// Not a timing: whether the two integrations above give the same surface.
// Symmetric mean Chamfer distance (each nearest distance capped at the 3 cm
// truncation) between our surface() and VoxelBlockGrid::ExtractPointCloud(3),
// both over the same box; goal: under one voxel (6 mm).
void BM_SurfaceAgreementWithOpen3d6mm(benchmark::State& state) {
  const OrientedBox3 box = fused(0.006, 1).bounds();
  std::vector<Vec3> ours, theirs;
  for (const Vec3& p : fused(0.006, 1).surface().points)
    if (box.contains(p)) ours.push_back(p);
  const auto pos = o3_fused().ExtractPointCloud(3.0f).GetPointPositions().To(o3::core::Float32).Contiguous();
  const float* q = pos.GetDataPtr<float>();
  for (std::int64_t i = 0; i < pos.GetLength(); ++i) {
    const Vec3 p(q[3 * i], q[3 * i + 1], q[3 * i + 2]);
    if (box.contains(p)) theirs.push_back(p);
  }
  double acc = 0, comp = 0;
  for (auto _ : state) {
    const PointHash h_ours(ours, 0.012), h_theirs(theirs, 0.012);
    acc = mean_nearest(ours, h_theirs, 0.03);
    comp = mean_nearest(theirs, h_ours, 0.03);
  }
  state.counters["ours_points"] = double(ours.size());
  state.counters["open3d_points"] = double(theirs.size());
  state.counters["accuracy_mm"] = 1e3 * acc;
  state.counters["completeness_mm"] = 1e3 * comp;
  state.counters["chamfer_mm"] = 1e3 * 0.5 * (acc + comp);
}
BENCHMARK(BM_SurfaceAgreementWithOpen3d6mm)->Unit(benchmark::kMillisecond)->Iterations(1);
#endif

// Rays from a viewpoint none of the frames took (frame 25 moved back 0.4 m), on a
// 80 x 60 pixel grid, 4 m long: they cross free, unknown and occupied space.
struct Rays {
  std::vector<Vec3> dirs;
  Vec3 origin;
};
const Rays& rays() {
  static const Rays r = [] {
    Rays out;
    const RgbdFrame& f = frames()[25];
    out.origin = f.T_base_camera * Vec3(0, 0, -0.4);
    for (int v = 0; v < 480; v += 8)
      for (int u = 0; u < 640; u += 8)
        out.dirs.push_back(f.T_base_camera.linear() * Vec3((u - f.intrinsics.cx) / f.intrinsics.fx,
                                                           (v - f.intrinsics.cy) / f.intrinsics.fy, 1).normalized());
    return out;
  }();
  return r;
}
constexpr double kRange = 4.0;
constexpr std::size_t kStride = 10;  // 5 of the 50 frames: OctoMap takes seconds per frame at 1 cm

void BM_TsdfCastUnknownLength1cm(benchmark::State& state) {
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  const TsdfMap& map = fused(0.01, kStride);
  const auto& r = rays();
  double unknown = 0;
  for (auto _ : state)
    for (const auto& d : r.dirs) unknown += map.cast(r.origin, d, kRange).unknown_length;
  state.counters["rays_per_s"] = benchmark::Counter(double(r.dirs.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["mean_unknown_m"] = unknown / double(state.iterations() * r.dirs.size());
}
BENCHMARK(BM_TsdfCastUnknownLength1cm)->Unit(benchmark::kMillisecond)->MinTime(1.0);

#ifdef BCSE_BENCH_OCTOMAP
const OctomapMap& octomap_fused() {
  static const auto m = [] {
    OctomapConfig c;
    c.bounds = kBounds;
    c.resolution = 0.01;
    c.keyframes = {0, 0};
    auto map = std::make_unique<OctomapMap>(c);
    for (std::size_t i = 0; i < frames().size(); i += kStride) map->integrate(frames()[i], nullptr);
    return map;
  }();
  return *m;
}

void BM_OctomapCastRayIgnoreUnknown1cm(benchmark::State& state) {
  const octomap::OcTree& tree = octomap_fused().tree();
  const auto& r = rays();
  const octomap::point3d o(float(r.origin.x()), float(r.origin.y()), float(r.origin.z()));
  std::size_t hits = 0;
  for (auto _ : state)
    for (const auto& d : r.dirs) {
      octomap::point3d end;
      hits += tree.castRay(o, octomap::point3d(float(d.x()), float(d.y()), float(d.z())), end, true, kRange);
    }
  state.counters["rays_per_s"] = benchmark::Counter(double(r.dirs.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["hit_share"] = double(hits) / double(state.iterations() * r.dirs.size());
}
BENCHMARK(BM_OctomapCastRayIgnoreUnknown1cm)->Unit(benchmark::kMillisecond)->MinTime(1.0);

// The same traversal through OctoMap with the unknown length summed (computeRayKeys).
void BM_OctomapMapCastUnknownLength1cm(benchmark::State& state) {
  const OctomapMap& map = octomap_fused();
  const auto& r = rays();
  double unknown = 0;
  for (auto _ : state)
    for (const auto& d : r.dirs) unknown += map.cast(r.origin, d, kRange).unknown_length;
  state.counters["rays_per_s"] = benchmark::Counter(double(r.dirs.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["mean_unknown_m"] = unknown / double(state.iterations() * r.dirs.size());
}
BENCHMARK(BM_OctomapMapCastUnknownLength1cm)->Unit(benchmark::kMillisecond)->MinTime(1.0);
#endif
}  // namespace

BENCHMARK_MAIN();
