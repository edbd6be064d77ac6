// Images as the model receives them: crop, resize to a max side, JPEG, base64.
// OpenCV stays inside images.cpp.
#pragma once

#include <bcse/types.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace bcse::reasoner_openai {

/// Integer crop rectangle inside an image (x, y, width, height).
struct Rect {
  int x = 0, y = 0, w = 0, h = 0;
};

struct EncodedImage {
  std::string jpeg;   ///< JPEG bytes
  int width = 0;      ///< size of the image as sent
  int height = 0;
  Rect crop;          ///< the part of the source image it shows
};

/// The box clamped to the image and grown to at least `min_side` pixels a side.
Rect crop_rect(const ColorImage& img, const Box2D* box, int min_side = 16);
/// Crops, resizes so the longer side is at most `max_side` (never enlarges) and encodes.
EncodedImage encode_jpeg(const ColorImage& img, const Rect& crop, int max_side, int quality);
/// Encodes whole frames in parallel (OpenCV's thread pool).
std::vector<EncodedImage> encode_frames(const std::vector<const ColorImage*>& frames, int max_side, int quality);
std::string base64(const std::string& bytes);

/// The image with a ring and cross at the pixel (the appearance check's marker).
ColorImage with_marker(const ColorImage& img, const Pixel& px);
/// Writes the frame with the box and the point drawn (either may be null).
void write_annotated(const std::filesystem::path& file, const ColorImage& img, const Box2D* box, const Pixel* px);
/// Writes a grid of the sent frames, each labelled with its index in the video.
void write_contact_sheet(const std::filesystem::path& file, const std::vector<EncodedImage>& frames,
                         const std::vector<std::size_t>& indices);

}  // namespace bcse::reasoner_openai
