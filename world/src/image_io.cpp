#include <bcse/world/image_io.hpp>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_ONLY_PNG
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb_image.h>
#include <stb_image_write.h>
#pragma GCC diagnostic pop

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace bcse::world {

namespace {

// stb writes 16-bit PNGs only through its zlib path; build them ourselves: big-endian samples.
void write_png16(const std::filesystem::path& path, int w, int h, const std::vector<std::uint16_t>& v) {
  std::vector<unsigned char> bytes(v.size() * 2);
  for (std::size_t i = 0; i < v.size(); ++i) {
    bytes[2 * i] = static_cast<unsigned char>(v[i] >> 8);
    bytes[2 * i + 1] = static_cast<unsigned char>(v[i] & 0xff);
  }
  // Stored (uncompressed-filter) rows compressed with stb's zlib.
  std::vector<unsigned char> raw;
  raw.reserve((2 * w + 1) * h);
  for (int y = 0; y < h; ++y) {
    raw.push_back(0);
    raw.insert(raw.end(), bytes.begin() + 2 * w * y, bytes.begin() + 2 * w * (y + 1));
  }
  int zlen = 0;
  unsigned char* z = stbi_zlib_compress(raw.data(), static_cast<int>(raw.size()), &zlen, 6);
  if (!z) throw std::runtime_error("cannot compress " + path.string());
  std::ofstream out(path, std::ios::binary);
  if (!out) {
    STBIW_FREE(z);
    throw std::runtime_error("cannot write " + path.string());
  }
  auto be32 = [](std::vector<unsigned char>& b, std::uint32_t x) {
    for (int s = 24; s >= 0; s -= 8) b.push_back(static_cast<unsigned char>(x >> s));
  };
  auto chunk = [&](const char* type, const std::vector<unsigned char>& data) {
    std::vector<unsigned char> c;
    be32(c, static_cast<std::uint32_t>(data.size()));
    c.insert(c.end(), type, type + 4);
    c.insert(c.end(), data.begin(), data.end());
    const unsigned crc = stbiw__crc32(c.data() + 4, static_cast<int>(c.size() - 4));
    be32(c, crc);
    out.write(reinterpret_cast<const char*>(c.data()), static_cast<std::streamsize>(c.size()));
  };
  const unsigned char sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  out.write(reinterpret_cast<const char*>(sig), 8);
  std::vector<unsigned char> ihdr;
  be32(ihdr, static_cast<std::uint32_t>(w));
  be32(ihdr, static_cast<std::uint32_t>(h));
  ihdr.insert(ihdr.end(), {16, 0, 0, 0, 0});  // 16-bit greyscale
  chunk("IHDR", ihdr);
  chunk("IDAT", std::vector<unsigned char>(z, z + zlen));
  chunk("IEND", {});
  STBIW_FREE(z);
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

void write_png(const std::filesystem::path& path, const ColorImage& rgb) {
  if (rgb.channels != 3 || rgb.empty()) throw std::invalid_argument("write_png: need an RGB image");
  if (!stbi_write_png(path.string().c_str(), rgb.width, rgb.height, 3, rgb.data.data(), rgb.width * 3))
    throw std::runtime_error("cannot write " + path.string());
}

void write_depth_png(const std::filesystem::path& path, const DepthImage& depth) {
  std::vector<std::uint16_t> mm(depth.data.size());
  for (std::size_t i = 0; i < mm.size(); ++i) {
    const double v = std::round(depth.data[i] * 1000.0);
    mm[i] = (depth.data[i] > 0 && v < 65535) ? static_cast<std::uint16_t>(v) : 0;
  }
  write_png16(path, depth.width, depth.height, mm);
}

void write_mask_png(const std::filesystem::path& path, const MaskImage& mask) {
  write_png16(path, mask.width, mask.height, mask.data);
}

ColorImage colorize_mask(const MaskImage& mask) {
  ColorImage out(mask.width, mask.height, 3);
  for (std::size_t i = 0; i < mask.data.size(); ++i) {
    const std::uint32_t id = mask.data[i];
    const std::uint32_t h = id * 2654435761u;
    for (int c = 0; c < 3; ++c) out.data[3 * i + c] = id ? static_cast<std::uint8_t>(64 + ((h >> (8 * c)) & 0xbf)) : 0;
  }
  return out;
}

namespace {
// The header's size before decoding: a 60000 x 60000 PNG of a few KiB would decode to 10 GB.
void check_image_size(const std::filesystem::path& path) {
  constexpr int kMaxImageSide = 4096;
  int w = 0, h = 0, n = 0;
  if (stbi_info(path.string().c_str(), &w, &h, &n) && (w > kMaxImageSide || h > kMaxImageSide))
    throw std::runtime_error("cannot read " + path.string() + ": " + std::to_string(w) + " x " + std::to_string(h) +
                             " pixels, more than " + std::to_string(kMaxImageSide) + " a side");
}
}  // namespace

ColorImage read_png_rgb(const std::filesystem::path& path) {
  int w = 0, h = 0, n = 0;
  check_image_size(path);
  unsigned char* p = stbi_load(path.string().c_str(), &w, &h, &n, 3);
  if (!p) throw std::runtime_error("cannot read " + path.string() + ": " + stbi_failure_reason());
  ColorImage img(w, h, 3);
  std::copy(p, p + static_cast<std::size_t>(w) * h * 3, img.data.begin());
  stbi_image_free(p);
  return img;
}

DepthImage read_depth_png(const std::filesystem::path& path) {
  int w = 0, h = 0, n = 0;
  check_image_size(path);
  stbi_us* p = stbi_load_16(path.string().c_str(), &w, &h, &n, 1);
  if (!p) throw std::runtime_error("cannot read " + path.string() + ": " + stbi_failure_reason());
  if (n != 1) {
    stbi_image_free(p);
    throw std::runtime_error(path.string() + " is not a single-channel depth image");
  }
  DepthImage d(w, h, 1, 0.f);
  for (std::size_t i = 0; i < d.data.size(); ++i) d.data[i] = (p[i] == 0 || p[i] == 65535) ? 0.f : p[i] * 0.001f;
  stbi_image_free(p);
  return d;
}

}  // namespace bcse::world
