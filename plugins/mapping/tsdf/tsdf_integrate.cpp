// The integration kernel: one voxel row at a time. An AVX2 path does eight
// voxels per step (the depth lookup is a gather); the scalar path serves the
// row ends and CPUs without AVX2.
#include "tsdf_kernel.hpp"

#include <immintrin.h>

#include <algorithm>
#include <cstring>

namespace bcse::mapping {
namespace {

inline void scalar_range(const RowArgs& a, int x0, int x1, float* sdf, float* weight, std::uint8_t* state) {
  for (int x = x0; x <= x1; ++x) {
    const float fx = static_cast<float>(x);
    const float X = a.ax + fx * a.bx, Y = a.ay + fx * a.by, Z = a.az + fx * a.bz;
    const float iz = 1.0f / Z;
    const int u = std::clamp(static_cast<int>(a.fx * X * iz + (a.cx + 0.5f)), 0, a.width - 1);
    const int v = std::clamp(static_cast<int>(a.fy * Y * iz + (a.cy + 0.5f)), 0, a.height - 1);
    const float d = a.depth[v * a.width + u];
    const float s = d - Z;
    if (!(d > 0.0f && s >= -a.trunc)) continue;
    const float t = std::min(s, a.trunc);
    const float w0 = weight[x];
    const float s1 = (sdf[x] * w0 + t) / (w0 + 1.0f);
    sdf[x] = s1;
    weight[x] = std::min(w0 + 1.0f, a.max_weight);
    state[x] = s1 > a.band ? kStateFree : s1 >= -a.band ? kStateOccupied : kStateNegative;
  }
}

// Writes the state codes of eight voxels from three lane masks (bit k for voxel k):
// free (sdf > band), not below -band, and updated (the others keep their code).
__attribute__((target("avx2,fma,bmi2"))) inline void store_codes(std::uint8_t* state, unsigned free, unsigned above,
                                                                 unsigned upd) {
  constexpr std::uint64_t kOnes = 0x0101010101010101ull;
  const std::uint64_t f = _pdep_u64(free, kOnes), o = _pdep_u64(above & ~free, kOnes),
                      n = _pdep_u64(~above & ~free & 0xffu, kOnes), m = _pdep_u64(upd, kOnes) * 0xff;
  const std::uint64_t codes = f * kStateFree | o * kStateOccupied | n * kStateNegative;
  std::uint64_t old;
  std::memcpy(&old, state, 8);
  old = (old & ~m) | (codes & m);
  std::memcpy(state, &old, 8);
}

__attribute__((target("avx2,fma,bmi2"))) void avx2_range(const RowArgs& a, int x0, int x1, float* sdf, float* weight,
                                                     std::uint8_t* state) {
  const __m256 lane = _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256 ax = _mm256_set1_ps(a.ax), ay = _mm256_set1_ps(a.ay), az = _mm256_set1_ps(a.az);
  const __m256 bx = _mm256_set1_ps(a.bx), by = _mm256_set1_ps(a.by), bz = _mm256_set1_ps(a.bz);
  const __m256 fx = _mm256_set1_ps(a.fx), fy = _mm256_set1_ps(a.fy);
  const __m256 cx = _mm256_set1_ps(a.cx + 0.5f), cy = _mm256_set1_ps(a.cy + 0.5f);
  const __m256 one = _mm256_set1_ps(1.0f), zero = _mm256_setzero_ps();
  const __m256 trunc = _mm256_set1_ps(a.trunc), ntrunc = _mm256_set1_ps(-a.trunc);
  const __m256 band = _mm256_set1_ps(a.band), nband = _mm256_set1_ps(-a.band);
  const __m256 maxw = _mm256_set1_ps(a.max_weight);
  const __m256i umax = _mm256_set1_epi32(a.width - 1), vmax = _mm256_set1_epi32(a.height - 1);
  const __m256i izero = _mm256_setzero_si256(), width = _mm256_set1_epi32(a.width);
  int x = x0;
  for (; x + 7 <= x1; x += 8) {
    const __m256 xs = _mm256_add_ps(_mm256_set1_ps(static_cast<float>(x)), lane);
    const __m256 X = _mm256_fmadd_ps(xs, bx, ax), Y = _mm256_fmadd_ps(xs, by, ay), Z = _mm256_fmadd_ps(xs, bz, az);
    const __m256 iz = _mm256_div_ps(one, Z);
    __m256i u = _mm256_cvttps_epi32(_mm256_fmadd_ps(_mm256_mul_ps(fx, X), iz, cx));
    __m256i v = _mm256_cvttps_epi32(_mm256_fmadd_ps(_mm256_mul_ps(fy, Y), iz, cy));
    u = _mm256_min_epi32(_mm256_max_epi32(u, izero), umax);
    v = _mm256_min_epi32(_mm256_max_epi32(v, izero), vmax);
    const __m256i idx = _mm256_add_epi32(_mm256_mullo_epi32(v, width), u);
    const __m256 d = _mm256_i32gather_ps(a.depth, idx, 4);
    const __m256 s = _mm256_sub_ps(d, Z);
    const __m256 upd = _mm256_and_ps(_mm256_cmp_ps(d, zero, _CMP_GT_OQ), _mm256_cmp_ps(s, ntrunc, _CMP_GE_OQ));
    if (_mm256_testz_ps(upd, upd)) continue;  // nothing in these eight (behind the surface or no depth)
    const __m256 t = _mm256_min_ps(s, trunc);
    const __m256 w0 = _mm256_loadu_ps(weight + x), s0 = _mm256_loadu_ps(sdf + x);
    const __m256 w0p = _mm256_add_ps(w0, one);
    const __m256 sn = _mm256_div_ps(_mm256_fmadd_ps(s0, w0, t), w0p);
    const __m256 s1 = _mm256_blendv_ps(s0, sn, upd);
    _mm256_storeu_ps(sdf + x, s1);
    _mm256_storeu_ps(weight + x, _mm256_blendv_ps(w0, _mm256_min_ps(w0p, maxw), upd));
    // New state codes where updated; untouched lanes keep theirs. One 8-byte store,
    // so that reading the eight codes back (the block summaries) is forwarded from it.
    store_codes(state + x, _mm256_movemask_ps(_mm256_cmp_ps(s1, band, _CMP_GT_OQ)),
                _mm256_movemask_ps(_mm256_cmp_ps(s1, nband, _CMP_GE_OQ)), _mm256_movemask_ps(upd));
  }
  scalar_range(a, x, x1, sdf, weight, state);
}

inline void scalar_free(const RowArgs& a, int x0, int x1, float* sdf, float* weight, std::uint8_t* state) {
  for (int x = x0; x <= x1; ++x) {
    const float w0 = weight[x];
    const float s1 = (sdf[x] * w0 + a.trunc) / (w0 + 1.0f);
    sdf[x] = s1;
    weight[x] = std::min(w0 + 1.0f, a.max_weight);
    state[x] = s1 > a.band ? kStateFree : s1 >= -a.band ? kStateOccupied : kStateNegative;
  }
}

__attribute__((target("avx2,fma,bmi2"))) void avx2_free(const RowArgs& a, int x0, int x1, float* sdf, float* weight,
                                                    std::uint8_t* state) {
  const __m256 one = _mm256_set1_ps(1.0f), trunc = _mm256_set1_ps(a.trunc), maxw = _mm256_set1_ps(a.max_weight);
  const __m256 band = _mm256_set1_ps(a.band), nband = _mm256_set1_ps(-a.band);
  int x = x0;
  for (; x + 7 <= x1; x += 8) {
    const __m256 w0 = _mm256_loadu_ps(weight + x), s0 = _mm256_loadu_ps(sdf + x);
    const __m256 w0p = _mm256_add_ps(w0, one);
    const __m256 s1 = _mm256_div_ps(_mm256_fmadd_ps(s0, w0, trunc), w0p);
    _mm256_storeu_ps(sdf + x, s1);
    _mm256_storeu_ps(weight + x, _mm256_min_ps(w0p, maxw));
    store_codes(state + x, _mm256_movemask_ps(_mm256_cmp_ps(s1, band, _CMP_GT_OQ)),
                _mm256_movemask_ps(_mm256_cmp_ps(s1, nband, _CMP_GE_OQ)), 0xff);
  }
  scalar_free(a, x, x1, sdf, weight, state);
}

// Counts of codes 1, 2 and 3 (0 is the rest), 32 bytes a step: per-byte counters
// summed into 64-bit lanes before they can wrap.
__attribute__((target("avx2,fma,bmi2"))) void avx2_count(const std::uint8_t* s, std::size_t n, std::size_t c[4]) {
  const __m256i one = _mm256_set1_epi8(1), two = _mm256_set1_epi8(2), three = _mm256_set1_epi8(3);
  __m256i tot1 = _mm256_setzero_si256(), tot2 = tot1, tot3 = tot1;
  std::size_t i = 0;
  while (i + 32 <= n) {
    __m256i a1 = _mm256_setzero_si256(), a2 = a1, a3 = a1;
    for (int k = 0; k < 255 && i + 32 <= n; ++k, i += 32) {
      const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(s + i));
      a1 = _mm256_sub_epi8(a1, _mm256_cmpeq_epi8(v, one));  // a match is -1
      a2 = _mm256_sub_epi8(a2, _mm256_cmpeq_epi8(v, two));
      a3 = _mm256_sub_epi8(a3, _mm256_cmpeq_epi8(v, three));
    }
    const __m256i z = _mm256_setzero_si256();
    tot1 = _mm256_add_epi64(tot1, _mm256_sad_epu8(a1, z));
    tot2 = _mm256_add_epi64(tot2, _mm256_sad_epu8(a2, z));
    tot3 = _mm256_add_epi64(tot3, _mm256_sad_epu8(a3, z));
  }
  alignas(32) std::uint64_t l1[4], l2[4], l3[4];
  _mm256_store_si256(reinterpret_cast<__m256i*>(l1), tot1);
  _mm256_store_si256(reinterpret_cast<__m256i*>(l2), tot2);
  _mm256_store_si256(reinterpret_cast<__m256i*>(l3), tot3);
  std::size_t k1 = l1[0] + l1[1] + l1[2] + l1[3], k2 = l2[0] + l2[1] + l2[2] + l2[3], k3 = l3[0] + l3[1] + l3[2] + l3[3];
  for (; i < n; ++i) k1 += s[i] == 1, k2 += s[i] == 2, k3 += s[i] == 3;
  c[1] += k1, c[2] += k2, c[3] += k3, c[0] += n - k1 - k2 - k3;
}

bool have_avx2() {
  static const bool yes =
      __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2");
  return yes;
}
}  // namespace

void integrate_row(const RowArgs& a, int x0, int x1, float* sdf, float* weight, std::uint8_t* state) {
  if (have_avx2())
    avx2_range(a, x0, x1, sdf, weight, state);
  else
    scalar_range(a, x0, x1, sdf, weight, state);
}

void count_codes(const std::uint8_t* state, std::size_t n, std::size_t c[4]) {
  if (have_avx2()) return avx2_count(state, n, c);
  for (std::size_t i = 0; i < n; ++i) ++c[state[i]];
}

void integrate_free_row(const RowArgs& a, int x0, int x1, float* sdf, float* weight, std::uint8_t* state) {
  if (have_avx2())
    avx2_free(a, x0, x1, sdf, weight, state);
  else
    scalar_free(a, x0, x1, sdf, weight, state);
}

}  // namespace bcse::mapping
