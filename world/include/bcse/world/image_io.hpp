// PNG reading and writing for the world's images (stb behind the scenes).
#pragma once

#include <bcse/types.hpp>

#include <filesystem>

namespace bcse::world {

/// Throws std::runtime_error on failure.
void write_png(const std::filesystem::path& path, const ColorImage& rgb);
/// 16-bit grey PNG of depth in millimetres; invalid depth (0) stays 0.
void write_depth_png(const std::filesystem::path& path, const DepthImage& depth);
/// 16-bit grey PNG of mask ids.
void write_mask_png(const std::filesystem::path& path, const MaskImage& mask);
/// A colour picture of a mask (ids hashed to colours), for looking at.
ColorImage colorize_mask(const MaskImage& mask);

ColorImage read_png_rgb(const std::filesystem::path& path);
/// 16-bit PNG in millimetres -> metres; `invalid` values (0 and 65535) become 0.
DepthImage read_depth_png(const std::filesystem::path& path);

}  // namespace bcse::world
