// The RGB-D sensor model applied to the renderer's ideal depth and colour: an active stereo camera
// like the RealSense D435i (left imager is the depth reference, the right one `baseline` to its
// right). Every effect is seeded by (seed, frame index, pixel), so frames replay byte-identically.
#pragma once

#include <bcse/types.hpp>

#include <cstdint>
#include <vector>

namespace bcse::world {

/// What the stereo matcher does to depth, and the colour imager's noise. Figures are D435i-like
/// at 640x480 and were calibrated against the shared Kinect frames where the two sensors agree
/// (where holes fall); see world/README.md, "Sensor model".
struct SensorModel {
  // Depth noise: disparity error e ~ N(0, sigma_d^2), z' = f B / (f B / z + e), i.e. to first order
  // sigma_z = z^2 sigma_d / (f B).
  double baseline = 0.05;    ///< stereo baseline B, metres (D435i: 50 mm)
  double sigma_d = 0.08;     ///< sub-pixel disparity error, pixels
  double focal_px = 0;       ///< focal length f of the matched images, pixels; 0: the camera's fx
  /// Share of the disparity variance that is spatially correlated (the matcher's window makes
  /// neighbouring pixels err together); the rest is independent per pixel.
  double noise_correlation = 0.7;
  double noise_cell = 6;     ///< correlation length of that share, pixels

  // Invalid depth. Each cause gives a probability per pixel; a pixel is dropped when a spatially
  // correlated uniform field falls below their combination, so holes come in blobs.
  bool occlusion = true;     ///< the band seen by the left imager but hidden from the right one
  /// The band grows by this many pixels each side: matching windows that straddle it fail too.
  double occlusion_margin = 3;
  double dark_albedo = 0.15; ///< surfaces darker than this (albedo luminance) start losing depth ...
  double dark_hole = 0.9;    ///< ... up to this probability at black
  double grazing_cos = 0.12; ///< |cos(view, normal)| below this: always invalid
  double grazing_soft_cos = 0.3;  ///< from here down to grazing_cos the hole probability rises to 1
  double specular_cos = 0.995;    ///< mirror-like return into the imagers (normal along the ray) ...
  double specular_hole = 0.4;     ///< ... saturates the pattern with this probability
  double dropout = 0.02;     ///< holes anywhere (weak texture, pattern interference)
  double hole_cell = 8;      ///< blob size of the hole field, pixels
  // Depth edges: a pixel next to a jump larger than edge_jump (relative) is dropped with
  // edge_invalid, else becomes a flying pixel (depth between both sides) with flying.
  double edge_jump = 0.03;
  double edge_invalid = 0.05;
  double flying = 0.4;

  double depth_unit = 0.001; ///< output quantisation, metres (D435i default depth unit); 0: none
  double color_sigma = 2.0;  ///< colour noise, 8-bit levels per channel
};

/// Per-pixel facts of the ideal render the model needs (row-major, width x height).
struct IdealSurface {
  std::vector<float> cos_view;  ///< |cos| between the viewing ray and the surface normal; 0: no hit
  std::vector<float> albedo;    ///< luminance of the surface albedo in [0,1]
};

struct SensorSwitches {
  bool noise = true;   ///< depth noise, flying pixels and colour noise
  bool holes = true;   ///< occlusion bands, dark/grazing/specular holes, dropouts, edge drops
  std::uint64_t seed = 0;
  std::uint64_t frame_index = 0;
};

/// Turns ideal depth (metres along the optical axis, 0 where nothing was hit; every hit, also
/// outside the range) into sensor depth, written to `depth` (sized like `ideal`; the two must not
/// be the same image): holes, noise, flying pixels, quantisation and the range
/// [K.min_depth, K.max_depth]. Adds colour noise to `color` in place when it is not null.
void apply_sensor_model(const SensorModel& model, const SensorSwitches& sw, const CameraIntrinsics& K,
                        const IdealSurface& surface, const DepthImage& ideal, DepthImage& depth, ColorImage* color);

}  // namespace bcse::world
