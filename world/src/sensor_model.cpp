// D435i-like sensor effects on ideal depth and colour. Every random draw comes from a counter-based
// hash of (seed, frame, stream, pixel or grid node): no state, no dependence on thread order.
#include <bcse/world/sensor_model.hpp>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <emmintrin.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>

namespace bcse::world {

namespace {

std::uint64_t mix(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  std::uint64_t z = a * 0x9E3779B97F4A7C15ull ^ (b + 0x632BE59BD9B4E019ull) * 0xBF58476D1CE4E5B9ull ^ c * 0x94D049BB133111EBull;
  z ^= z >> 30;
  z *= 0xBF58476D1CE4E5B9ull;
  z ^= z >> 27;
  z *= 0x94D049BB133111EBull;
  z ^= z >> 31;
  return z;
}

double uniform(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  return (static_cast<double>(mix(a, b, c) >> 11) + 0.5) / 9007199254740992.0;
}

// Standard normal samples drawn once (Box-Muller over the hash): a lookup per pixel instead of
// log/cos keeps the noise cheap and identical on every run.
const std::array<float, 65536>& gaussian_table() {
  static const std::array<float, 65536> t = [] {
    std::array<float, 65536> g{};
    for (std::size_t i = 0; i < g.size(); ++i) {
      const double u1 = uniform(0x5eed, 0, 2 * i), u2 = uniform(0x5eed, 0, 2 * i + 1);
      g[i] = static_cast<float>(std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * M_PI * u2));
    }
    return g;
  }();
  return t;
}

// Standard normal CDF on [-6, 6] in 4096 steps (the hole field compares against it per pixel).
const std::array<float, 4097>& phi_table() {
  static const std::array<float, 4097> t = [] {
    std::array<float, 4097> a{};
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = static_cast<float>(0.5 * std::erfc(-(-6.0 + 12.0 * i / 4096.0) / std::sqrt(2.0)));
    return a;
  }();
  return t;
}

float phi(float h) {
  const auto& t = phi_table();
  const float s = std::clamp((h + 6.f) * (4096.f / 12.f), 0.f, 4095.999f);
  const int i = static_cast<int>(s);
  return t[i] + (s - i) * (t[i + 1] - t[i]);
}

// phi over n values in place, four per SSE instruction: the same float operations as phi() (the
// clamp as max/min, equal for the finite values the fields give), so the same values.
void phi_row(float* v, int n) {
  const auto& t = phi_table();
  const __m128 six = _mm_set1_ps(6.f), scale = _mm_set1_ps(4096.f / 12.f), lo = _mm_setzero_ps(), hi = _mm_set1_ps(4095.999f);
  int x = 0;
  for (; x + 4 <= n; x += 4) {
    const __m128 s = _mm_min_ps(_mm_max_ps(_mm_mul_ps(_mm_add_ps(_mm_loadu_ps(v + x), six), scale), lo), hi);
    const __m128i i = _mm_cvttps_epi32(s);
    alignas(16) int k[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(k), i);
    const __m128 t0 = _mm_set_ps(t[k[3]], t[k[2]], t[k[1]], t[k[0]]);
    const __m128 t1 = _mm_set_ps(t[k[3] + 1], t[k[2] + 1], t[k[1] + 1], t[k[0] + 1]);
    _mm_storeu_ps(v + x, _mm_add_ps(t0, _mm_mul_ps(_mm_sub_ps(s, _mm_cvtepi32_ps(i)), _mm_sub_ps(t1, t0))));
  }
  for (; x < n; ++x) v[x] = phi(v[x]);
}

double bits24(std::uint64_t h, int shift) { return static_cast<double>((h >> shift) & 0xFFFFFF) * 0x1.0p-24; }

// Streams of the hash, so the fields are independent of each other.
enum Stream : std::uint64_t { kWhite = 1, kNoiseField, kHoleField, kFlying, kColor };

// Unit-variance Gaussian field correlated over `cell` pixels: independent normals on a grid,
// smoothstep-interpolated and renormalised by the weights' norm so the variance is 1 everywhere.
class Field {
 public:
  Field(int W, int H, double cell, std::uint64_t key, std::uint64_t frame)
      : cell_(static_cast<float>(std::max(1.0, cell))),
        nx_(static_cast<int>(W / cell_) + 2),
        ny_(static_cast<int>(H / cell_) + 2),
        g_(static_cast<std::size_t>(nx_) * ny_),
        col_(static_cast<std::size_t>(W)),
        row_(static_cast<std::size_t>(H)) {
    const auto& gauss = gaussian_table();
    for (std::size_t i = 0; i < g_.size(); ++i) g_[i] = gauss[mix(key, frame, i) >> 48];
    // Grid cell and smoothstep weight per column and per row, computed once instead of per pixel
    // (the same float operations, so the same values).
    auto s = [](float t) { return t * t * (3 - 2 * t); };
    for (int x = 0; x < W; ++x) {
      const float fx = x / cell_;
      const int i = static_cast<int>(fx);
      col_[static_cast<std::size_t>(x)] = {i, s(fx - i)};
    }
    for (int y = 0; y < H; ++y) {
      const float fy = y / cell_;
      const int j = static_cast<int>(fy);
      row_[static_cast<std::size_t>(y)] = {j, s(fy - j)};
    }
    norm_ = norms(W, H);
  }
  float at(int x, int y) const {
    const Node& c = col_[static_cast<std::size_t>(x)];
    const Node& r = row_[static_cast<std::size_t>(y)];
    const float sx = c.w, sy = r.w;
    const float w00 = (1 - sx) * (1 - sy), w10 = sx * (1 - sy), w01 = (1 - sx) * sy, w11 = sx * sy;
    const float* r0 = &g_[static_cast<std::size_t>(r.k) * nx_ + c.k];
    const float* r1 = r0 + nx_;
    const float v = w00 * r0[0] + w10 * r0[1] + w01 * r1[0] + w11 * r1[1];
    return v / (*norm_)[static_cast<std::size_t>(y) * col_.size() + static_cast<std::size_t>(x)];
  }
  // at(x, y) for the whole row y into out, four columns per SSE instruction: the same float
  // operations in the same order (no FMA at this -march), so the same values.
  void row(int y, float* out) const {
    const int W = static_cast<int>(col_.size());
    const Node& r = row_[static_cast<std::size_t>(y)];
    const __m128 one = _mm_set1_ps(1.f), sy = _mm_set1_ps(r.w), one_sy = _mm_set1_ps(1 - r.w);
    const float* r0 = &g_[static_cast<std::size_t>(r.k) * nx_];
    const float* r1 = r0 + nx_;
    const float* nrm = &(*norm_)[static_cast<std::size_t>(y) * col_.size()];
    int x = 0;
    for (; x + 4 <= W; x += 4) {
      const Node* c = &col_[static_cast<std::size_t>(x)];
      const __m128 sx = _mm_set_ps(c[3].w, c[2].w, c[1].w, c[0].w);
      const __m128 one_sx = _mm_sub_ps(one, sx);
      const __m128 w00 = _mm_mul_ps(one_sx, one_sy), w10 = _mm_mul_ps(sx, one_sy), w01 = _mm_mul_ps(one_sx, sy), w11 = _mm_mul_ps(sx, sy);
      const __m128 g00 = _mm_set_ps(r0[c[3].k], r0[c[2].k], r0[c[1].k], r0[c[0].k]);
      const __m128 g10 = _mm_set_ps(r0[c[3].k + 1], r0[c[2].k + 1], r0[c[1].k + 1], r0[c[0].k + 1]);
      const __m128 g01 = _mm_set_ps(r1[c[3].k], r1[c[2].k], r1[c[1].k], r1[c[0].k]);
      const __m128 g11 = _mm_set_ps(r1[c[3].k + 1], r1[c[2].k + 1], r1[c[1].k + 1], r1[c[0].k + 1]);
      const __m128 v = _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(w00, g00), _mm_mul_ps(w10, g10)), _mm_mul_ps(w01, g01)),
                                  _mm_mul_ps(w11, g11));
      _mm_storeu_ps(out + x, _mm_div_ps(v, _mm_loadu_ps(nrm + x)));
    }
    for (; x < W; ++x) out[x] = at(x, y);
  }

 private:
  struct Node {
    int k;    // grid index
    float w;  // smoothstep of the offset in the cell
  };
  // The weights' norm per pixel depends on the image size and the cell only: computed once per
  // (width, height, cell) and shared by every later frame and thread.
  std::shared_ptr<const std::vector<float>> norms(int W, int H) const {
    static std::mutex mu;
    static std::map<std::tuple<int, int, float>, std::shared_ptr<const std::vector<float>>> cache;
    std::lock_guard<std::mutex> lock(mu);
    auto& slot = cache[{W, H, cell_}];
    if (!slot) {
      auto t = std::make_shared<std::vector<float>>(static_cast<std::size_t>(W) * H);
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
          const float sx = col_[static_cast<std::size_t>(x)].w, sy = row_[static_cast<std::size_t>(y)].w;
          const float w00 = (1 - sx) * (1 - sy), w10 = sx * (1 - sy), w01 = (1 - sx) * sy, w11 = sx * sy;
          (*t)[static_cast<std::size_t>(y) * W + x] = std::sqrt(w00 * w00 + w10 * w10 + w01 * w01 + w11 * w11);
        }
      slot = std::move(t);
    }
    return slot;
  }
  float cell_;
  int nx_, ny_;
  std::vector<float> g_;
  std::vector<Node> col_, row_;
  std::shared_ptr<const std::vector<float>> norm_;
};

// std::round for 0 <= q < 2^52 without the libm call (no SSE4.1 rounding instruction at the
// default -march): q - trunc(q) is exact there, so halves round up as std::round does.
inline double round_positive(double q) {
  if (!(q < 0x1.0p52)) return std::round(q);
  const double r = static_cast<double>(static_cast<std::int64_t>(q));
  return q - r >= 0.5 ? r + 1.0 : r;
}

}  // namespace

void apply_sensor_model(const SensorModel& m, const SensorSwitches& sw, const CameraIntrinsics& K,
                        const IdealSurface& surf, const DepthImage& ideal_depth, DepthImage& depth, ColorImage* color) {
  const int W = ideal_depth.width, H = ideal_depth.height;
  const std::vector<float>& ideal = ideal_depth.data;
  depth.width = W, depth.height = H, depth.channels = 1;
  depth.data.resize(ideal.size());
  const double fB = (m.focal_px > 0 ? m.focal_px : K.fx) * m.baseline;
  const auto& gauss = gaussian_table();
  const std::uint64_t seed = sw.seed, frame = sw.frame_index;
  const Field noise_field(W, H, m.noise_cell, mix(seed, kNoiseField, 0), frame);
  const Field hole_field(W, H, m.hole_cell, mix(seed, kHoleField, 0), frame);
  const double a_white = std::sqrt(std::clamp(1.0 - m.noise_correlation, 0.0, 1.0));
  const double a_corr = std::sqrt(std::clamp(m.noise_correlation, 0.0, 1.0));
  const bool have_surface = surf.cos_view.size() == ideal.size() && surf.albedo.size() == ideal.size();

  const bool occlusion = sw.holes && m.occlusion && fB > 0;
  const int grow = static_cast<int>(std::lround(m.occlusion_margin));
  const bool quantise = m.depth_unit > 0;
  // The SSE2 second pass rounds through int32 (cvttpd2dq): exact while every quotient z / unit of
  // an in-range depth stays below 2^30, as it does for any real camera (10 m / 1 mm = 10^4).
  const bool packed = !quantise || K.max_depth / m.depth_unit < 0x1.0p30;

  // Row by row; each row in two passes. The first decides every pixel's fate (occlusion band,
  // holes, edges, flying pixels) and leaves the survivors' depth and disparity error in row
  // buffers; the second runs the divisions of the noise model and the quantisation over them
  // without branches between, so consecutive pixels' division chains overlap in the core.
  tbb::parallel_for(tbb::blocked_range<int>(0, H, 8), [&](const tbb::blocked_range<int>& rows) {
    std::vector<std::uint8_t> occluded(static_cast<std::size_t>(W));
    std::vector<std::uint8_t> band(static_cast<std::size_t>(W));
    std::vector<int> keep_x(static_cast<std::size_t>(W));
    std::vector<double> keep_z(static_cast<std::size_t>(W)), keep_e(static_cast<std::size_t>(W));
    std::vector<double> xr_row(static_cast<std::size_t>(W));
    // The row's hole probabilities phi(hole field) and correlated noise, computed ahead in SSE.
    std::vector<float> hole_p(static_cast<std::size_t>(W)), noise_v(static_cast<std::size_t>(W));
    std::vector<std::uint64_t> hash_row(static_cast<std::size_t>(W));
    std::vector<double> err_row(static_cast<std::size_t>(W)), partner_row(static_cast<std::size_t>(W));
    std::vector<std::uint8_t> edge_row(static_cast<std::size_t>(W));
    for (int y = rows.begin(); y != rows.end(); ++y) {
      const float* row_ideal = &ideal[static_cast<std::size_t>(y) * W];
      float* row_out = &depth.data[static_cast<std::size_t>(y) * W];
      // Stereo occlusion, from the right: a point lands at x_r = x - fB/z in the right imager; it
      // is hidden there when a point to its right lands further left (a nearer surface).
      std::fill(occluded.begin(), occluded.end(), std::uint8_t{0});
      if (occlusion) {
        // x_r of the whole row first, two divisions per instruction (IEEE-exact, so the same
        // values as one at a time); the scan from the right then only compares.
        {
          const __m128d vfB = _mm_set1_pd(fB), two = _mm_set1_pd(2.0);
          __m128d vx = _mm_set_pd(1.0, 0.0);
          int x = 0;
          for (; x + 2 <= W; x += 2, vx = _mm_add_pd(vx, two)) {
            const __m128d z = _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(row_ideal + x))));
            _mm_storeu_pd(&xr_row[static_cast<std::size_t>(x)], _mm_sub_pd(vx, _mm_div_pd(vfB, z)));
          }
          for (; x < W; ++x) xr_row[static_cast<std::size_t>(x)] = x - fB / row_ideal[x];
        }
        double min_xr = std::numeric_limits<double>::infinity();
        for (int x = W - 1; x >= 0; --x) {
          const float z = row_ideal[x];
          if (!(z > 0)) continue;
          const double xr = xr_row[static_cast<std::size_t>(x)];
          if (min_xr < xr - 0.25) occluded[static_cast<std::size_t>(x)] = 1;
          min_xr = std::min(min_xr, xr);
        }
        if (grow > 0) {
          band = occluded;
          for (int x = 0; x < W; ++x)
            if (band[static_cast<std::size_t>(x)])
              for (int k = std::max(0, x - grow); k <= std::min(W - 1, x + grow); ++k) occluded[static_cast<std::size_t>(k)] = 1;
        }
      }
      if (sw.holes) {
        hole_field.row(y, hole_p.data());
        phi_row(hole_p.data(), W);
      }
      if (sw.noise) noise_field.row(y, noise_v.data());
      // The row's hashes and disparity errors ahead of the branchy pass: the random lookups into
      // the 256 KB normal table overlap here instead of stalling it.
      for (int x = 0; x < W; ++x) {
        const std::size_t xs = static_cast<std::size_t>(x);
        const std::uint64_t h = mix(seed ^ kWhite, frame, static_cast<std::size_t>(y) * W + x);
        hash_row[xs] = h;
        if (sw.noise) err_row[xs] = m.sigma_d * (a_white * gauss[h >> 48] + a_corr * noise_v[xs]);
      }
      // The neighbour across the largest depth jump of every pixel, two per instruction without
      // branches: the same double operations in the same order (left, right, up, down) as look()
      // in the pass below, which does the odd last column.
      const int paired = W & ~1;
      {
        const __m128d zero = _mm_setzero_pd(), inf = _mm_set1_pd(std::numeric_limits<double>::infinity());
        const __m128d jump_rel = _mm_set1_pd(m.edge_jump);
        const __m128d abs_mask = _mm_castsi128_pd(_mm_set1_epi64x(0x7FFFFFFFFFFFFFFFll));
        const __m128d all = _mm_castsi128_pd(_mm_set1_epi32(-1));
        const float* up = y > 0 ? row_ideal - W : nullptr;
        const float* down = y + 1 < H ? row_ideal + W : nullptr;
        auto load2 = [](const float* p) {
          return _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p))));
        };
        for (int x = 0; x < paired; x += 2) {
          const __m128d z = load2(row_ideal + x);
          __m128d worst = zero, partner = zero, edge = zero;
          auto look2 = [&](__m128d zn, __m128d present) {
            const __m128d hit = _mm_cmpgt_pd(zn, zero);
            const __m128d jump = _mm_or_pd(_mm_and_pd(hit, _mm_and_pd(_mm_sub_pd(zn, z), abs_mask)), _mm_andnot_pd(hit, inf));
            const __m128d other = _mm_or_pd(_mm_and_pd(hit, zn), _mm_andnot_pd(hit, z));
            const __m128d thr = _mm_mul_pd(jump_rel, _mm_min_pd(other, z));  // std::min(z, other)
            const __m128d take = _mm_and_pd(present, _mm_and_pd(_mm_cmpgt_pd(jump, thr), _mm_cmpgt_pd(jump, worst)));
            worst = _mm_or_pd(_mm_and_pd(take, jump), _mm_andnot_pd(take, worst));
            partner = _mm_or_pd(_mm_and_pd(take, zn), _mm_andnot_pd(take, partner));
            edge = _mm_or_pd(edge, take);
          };
          const float left0 = x > 0 ? row_ideal[x - 1] : 0.f, right1 = x + 2 < W ? row_ideal[x + 2] : 0.f;
          look2(_mm_set_pd(row_ideal[x], left0), _mm_castsi128_pd(_mm_set_epi64x(-1, x > 0 ? -1 : 0)));
          look2(_mm_set_pd(right1, row_ideal[x + 1]), _mm_castsi128_pd(_mm_set_epi64x(x + 2 < W ? -1 : 0, -1)));
          if (up) look2(load2(up + x), all);
          if (down) look2(load2(down + x), all);
          _mm_storeu_pd(&partner_row[static_cast<std::size_t>(x)], partner);
          const int bits = _mm_movemask_pd(edge);
          edge_row[static_cast<std::size_t>(x)] = bits & 1;
          edge_row[static_cast<std::size_t>(x) + 1] = (bits >> 1) & 1;
        }
        for (int x = paired; x < W; ++x) partner_row[static_cast<std::size_t>(x)] = 0, edge_row[static_cast<std::size_t>(x)] = 0;
      }
      int kept = 0;
      for (int x = 0; x < W; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * W + x;
        double z = row_ideal[x];
        if (!(z > 0)) {
          row_out[x] = row_ideal[x];  // no hit (0) stays as it is
          continue;
        }
        bool valid = !occluded[static_cast<std::size_t>(x)];
        // One hash per pixel: its top 16 bits pick the white noise, two 24-bit fields the edge draws.
        const std::uint64_t h = hash_row[static_cast<std::size_t>(x)];
        // The neighbour across the largest depth jump (a silhouette against nothing counts too).
        double partner = partner_row[static_cast<std::size_t>(x)], worst = 0;
        bool edge = edge_row[static_cast<std::size_t>(x)] != 0;
        auto look = [&](int nx, int ny) {
          if (nx < 0 || ny < 0 || nx >= W || ny >= H) return;
          const float zn = ideal[static_cast<std::size_t>(ny) * W + nx];
          const double jump = zn > 0 ? std::abs(zn - z) : std::numeric_limits<double>::infinity();
          if (jump > m.edge_jump * std::min<double>(z, zn > 0 ? zn : z) && jump > worst) {
            worst = jump, edge = true;
            partner = zn;
          }
        };
        if (x >= paired) look(x - 1, y), look(x + 1, y), look(x, y - 1), look(x, y + 1);
        if (valid && sw.holes) {
          double keep = 1.0 - m.dropout;
          if (have_surface) {
            const double c = surf.cos_view[i], lum = surf.albedo[i];
            if (lum < m.dark_albedo) keep *= 1.0 - m.dark_hole * (m.dark_albedo - lum) / m.dark_albedo;
            if (c < m.grazing_cos) keep = 0;
            else if (c < m.grazing_soft_cos) keep *= (c - m.grazing_cos) / (m.grazing_soft_cos - m.grazing_cos);
            if (c > m.specular_cos) keep *= 1.0 - m.specular_hole;
          }
          if (keep <= 0 || hole_p[static_cast<std::size_t>(x)] < 1.0 - keep) valid = false;
          if (valid && edge && bits24(h, 24) < m.edge_invalid) valid = false;
        }
        if (!valid) {
          row_out[x] = 0.f;
          continue;
        }
        double e = 0;
        if (sw.noise) {
          if (edge && partner > 0 && bits24(h, 0) < m.flying)
            z += (0.15 + 0.7 * uniform(seed ^ kFlying, frame, i)) * (partner - z);
          e = err_row[static_cast<std::size_t>(x)];
        }
        keep_x[static_cast<std::size_t>(kept)] = x;
        keep_z[static_cast<std::size_t>(kept)] = z;
        keep_e[static_cast<std::size_t>(kept)] = e;
        ++kept;
      }
      int k = 0;
      if (packed) {
        // Two pixels per instruction, the same IEEE operations in the same order as the scalar
        // loop below (divisions, compares and the rounding of round_positive), so the same bits.
        const __m128d vfB = _mm_set1_pd(fB), vmin = _mm_set1_pd(K.min_depth), vmax = _mm_set1_pd(K.max_depth);
        const __m128d unit = _mm_set1_pd(m.depth_unit), zero = _mm_setzero_pd(), half = _mm_set1_pd(0.5), one = _mm_set1_pd(1.0);
        for (; k + 2 <= kept; k += 2) {
          const std::size_t s = static_cast<std::size_t>(k);
          __m128d z = _mm_loadu_pd(&keep_z[s]);
          if (sw.noise) {
            const __m128d d = _mm_add_pd(_mm_div_pd(vfB, z), _mm_loadu_pd(&keep_e[s]));
            z = _mm_and_pd(_mm_cmpgt_pd(d, zero), _mm_div_pd(vfB, d));
          }
          z = _mm_andnot_pd(_mm_or_pd(_mm_cmplt_pd(z, vmin), _mm_cmpgt_pd(z, vmax)), z);
          if (quantise) {
            const __m128d q = _mm_div_pd(z, unit);
            const __m128d r = _mm_cvtepi32_pd(_mm_cvttpd_epi32(q));
            const __m128d rounded = _mm_add_pd(r, _mm_and_pd(_mm_cmpge_pd(_mm_sub_pd(q, r), half), one));
            const __m128d pos = _mm_cmpgt_pd(z, zero);
            z = _mm_or_pd(_mm_and_pd(pos, _mm_mul_pd(rounded, unit)), _mm_andnot_pd(pos, z));
          }
          alignas(16) float f[4];
          _mm_store_ps(f, _mm_cvtpd_ps(z));
          row_out[keep_x[s]] = f[0];
          row_out[keep_x[s + 1]] = f[1];
        }
      }
      for (; k < kept; ++k) {
        double z = keep_z[static_cast<std::size_t>(k)];
        if (sw.noise) {
          const double d = fB / z + keep_e[static_cast<std::size_t>(k)];
          z = d > 0 ? fB / d : 0;
        }
        if (z < K.min_depth || z > K.max_depth) z = 0;
        if (z > 0 && quantise) z = round_positive(z / m.depth_unit) * m.depth_unit;
        row_out[keep_x[static_cast<std::size_t>(k)]] = static_cast<float>(z);
      }
    }
  });

  if (color && sw.noise && m.color_sigma > 0) {
    const float s = static_cast<float>(m.color_sigma);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, color->data.size() / 3, 4096), [&](const tbb::blocked_range<std::size_t>& r) {
      // One hash per pixel gives the three channels' samples. Sixteen pixels (48 bytes) at a time
      // in SSE2: the samples gathered, then v + s g, the clamp, + 0.5 and the truncation four
      // channels per instruction (the same float operations as the scalar loop, so the same bytes).
      std::size_t px = r.begin();
      const __m128 vs = _mm_set1_ps(s), lo = _mm_setzero_ps(), hi = _mm_set1_ps(255.f), half = _mm_set1_ps(0.5f);
      const __m128i zero = _mm_setzero_si128();
      for (; px + 16 <= r.end(); px += 16) {
        alignas(16) float g[48];
        for (std::size_t p = 0; p < 16; ++p) {
          const std::uint64_t h = mix(seed ^ kColor, frame, px + p);
          for (std::size_t c = 0; c < 3; ++c) g[3 * p + c] = gauss[(h >> (16 * c)) & 0xFFFF];
        }
        std::uint8_t* base = &color->data[3 * px];
        for (int b = 0; b < 3; ++b) {
          const __m128i bytes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(base + 16 * b));
          const __m128i w[2] = {_mm_unpacklo_epi8(bytes, zero), _mm_unpackhi_epi8(bytes, zero)};
          __m128i q[4];
          for (int j = 0; j < 4; ++j) {
            const __m128i v32 = (j & 1) ? _mm_unpackhi_epi16(w[j >> 1], zero) : _mm_unpacklo_epi16(w[j >> 1], zero);
            __m128 f = _mm_add_ps(_mm_cvtepi32_ps(v32), _mm_mul_ps(vs, _mm_load_ps(&g[16 * b + 4 * j])));
            f = _mm_add_ps(_mm_min_ps(_mm_max_ps(f, lo), hi), half);
            q[j] = _mm_cvttps_epi32(f);
          }
          const __m128i out = _mm_packus_epi16(_mm_packs_epi32(q[0], q[1]), _mm_packs_epi32(q[2], q[3]));
          _mm_storeu_si128(reinterpret_cast<__m128i*>(base + 16 * b), out);
        }
      }
      for (; px != r.end(); ++px) {
        const std::uint64_t h = mix(seed ^ kColor, frame, px);
        for (std::size_t c = 0; c < 3; ++c) {
          std::uint8_t& v = color->data[3 * px + c];
          const float f = v + s * gauss[(h >> (16 * c)) & 0xFFFF];
          v = static_cast<std::uint8_t>(std::clamp(f, 0.f, 255.f) + 0.5f);
        }
      }
    });
  }
}

}  // namespace bcse::world
