// Byte check of render_depth across builds: fuses the 50 real 7-Scenes frames at
// 6 mm (as bench_mapping does), renders frames 0, 25, 49 from their poses plus two
// poses off the camera path, with the fast walk and the plain one, and either
// writes the images (`write DIR`, from the build to compare against) or compares
// them byte for byte (`check DIR`), printing the FNV-1a hash of each image and, where
// pixels differ, how many and by how much (median and max |difference|).
// `time N` instead renders frame 25 N times on one thread and prints the minimum and
// median thread CPU time per image: steadier than the benchmark's on a loaded machine.
#include "../common/seven_scenes.hpp"
#include "../tsdf/tsdf_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <tbb/global_control.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace bcse;
using namespace bcse::mapping;

namespace {
std::uint64_t fnv1a(const std::vector<float>& d) {
  std::uint64_t h = 1469598103934665603ull;
  const auto* p = reinterpret_cast<const unsigned char*>(d.data());
  for (std::size_t i = 0; i < d.size() * sizeof(float); ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * double(ts.tv_sec) + 1e-6 * double(ts.tv_nsec);
}
}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc == 3 ? argv[1] : "";
  if (mode != "write" && mode != "check" && mode != "time") {
    std::fprintf(stderr, "usage: %s write|check DIR | time N\n", argv[0]);
    return 2;
  }
  const bool write = mode == "write";
  const std::filesystem::path dir = argv[2];
  const auto frames = load_seven_scenes(std::filesystem::path(BCSE_SHARED_DIR) / "data/rgbd-7scenes-50");
  TsdfConfig c;
  c.lattice = lattice_over({-2.65, -1.65, 1.23, 0.2, 0.52, 3.68}, 0.006);
  c.truncation = 0.03;
  c.max_weight = 1e6;
  c.surface_min_weight = 3;
  c.keyframes = {0, 0};
  TsdfMap map(c);
  for (const auto& f : frames) map.integrate(f, nullptr);

  std::vector<std::pair<std::string, Pose>> poses = {
      {"f0", frames[0].T_base_camera}, {"f25", frames[25].T_base_camera}, {"f49", frames[49].T_base_camera}};
  Pose back = frames[25].T_base_camera;
  back.translation() = back * Vec3(0.1, -0.05, -0.6);
  poses.emplace_back("back", back);
  Pose turned = frames[10].T_base_camera;
  turned.linear() = turned.linear() * Eigen::AngleAxisd(0.5, Vec3(0.3, 1, 0.2).normalized()).toRotationMatrix();
  poses.emplace_back("turned", turned);

  if (mode == "time") {
    const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    for (const bool fast : {true, false}) {
      std::vector<double> ms;
      for (int r = 0; r < std::max(1, std::atoi(argv[2])); ++r) {
        const double t0 = thread_cpu_ms();
        const DepthImage d = fast ? map.render_depth(frames[0].intrinsics, poses[1].second)
                                  : map.volume().render_depth_reference(frames[0].intrinsics, poses[1].second);
        ms.push_back(thread_cpu_ms() - t0);
      }
      std::sort(ms.begin(), ms.end());
      std::printf("%s walk, frame 25: min %.1f ms, median %.1f ms CPU per image (one thread, %zu renders)\n",
                  fast ? "fast " : "plain", ms.front(), ms[ms.size() / 2], ms.size());
    }
    return 0;
  }
  if (write) std::filesystem::create_directories(dir);
  int bad = 0;
  for (const auto& [name, T] : poses)
    for (const bool fast : {true, false}) {
      const DepthImage d = fast ? map.render_depth(frames[0].intrinsics, T)
                                : map.volume().render_depth_reference(frames[0].intrinsics, T);
      const std::string file = name + (fast ? "_fast.bin" : "_plain.bin");
      std::size_t hit = 0;
      for (float z : d.data) hit += z > 0;
      std::printf("%-16s fnv1a %016llx  %zu pixels hit", file.c_str(), static_cast<unsigned long long>(fnv1a(d.data)), hit);
      if (write) {
        std::ofstream(dir / file, std::ios::binary)
            .write(reinterpret_cast<const char*>(d.data.data()), std::streamsize(d.data.size() * sizeof(float)));
        std::printf("\n");
        continue;
      }
      std::vector<float> ref(d.data.size());
      std::ifstream in(dir / file, std::ios::binary);
      if (!in.read(reinterpret_cast<char*>(ref.data()), std::streamsize(ref.size() * sizeof(float)))) {
        std::printf("  no reference\n");
        ++bad;
        continue;
      }
      std::vector<double> diff;
      std::size_t differ = 0;
      for (std::size_t i = 0; i < ref.size(); ++i)
        if (std::memcmp(&ref[i], &d.data[i], sizeof(float)) != 0) {
          ++differ;
          diff.push_back(std::abs(double(ref[i]) - d.data[i]));
        }
      if (differ) {
        std::sort(diff.begin(), diff.end());
        std::printf("  DIFFER: %zu pixels, |d| median %.3g mm, max %.3g mm\n", differ, 1e3 * diff[diff.size() / 2],
                    1e3 * diff.back());
        ++bad;
      } else {
        std::printf("  identical\n");
      }
    }
  return bad ? 1 : 0;
}
