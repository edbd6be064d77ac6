// Point tracking through a video (CoTracker3 in the paper).
#pragma once

#include "bcse/stage.hpp"

namespace bcse {

/// tracks[k][f] is query k's pixel in frame f; visible[k][f] whether it is seen.
struct PixelTracks {
  std::vector<std::vector<Pixel>> tracks;
  std::vector<std::vector<bool>> visible;
};

class BCSE_API Tracker : public Stage {
 public:
  static constexpr const char* role = "tracker";
  static std::vector<OpSpec> role_ops();

  /// Tracks `queries`, given in frame `query_frame`, through every frame of `video`.
  virtual PixelTracks track(const Video& video, std::int64_t query_frame, const PixelList& queries,
                            Context& ctx) = 0;

  void run(std::string_view op, Io& io, Context& ctx) final;
};

}  // namespace bcse
