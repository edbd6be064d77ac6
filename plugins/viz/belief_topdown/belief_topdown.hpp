// viz.belief_topdown: the search as a picture per step, for a newcomer to look at
// first. Top-down over the map's workspace: occupancy (dark: occupied, grey:
// unknown, light: free), the belief's mass per column as a heat map, candidate
// views as dots coloured by score (blue low, red high), the chosen view ringed
// in white with its viewing direction. With a `box` bound (the target's true
// box, from an evaluation stage that reads ground truth) the box is drawn in
// green and the file is named eval_*.png, so pictures that show truth say so.
#pragma once

#include <bcse/plugin.hpp>
#include <bcse/roles/views.hpp>

namespace bcse::viz {

/// The picture as RGB8 (`px` pixels per cell, `margin` metres around the workspace).
ColorImage draw_topdown(const Belief& b, const VoxelGrid& grid, const ViewList* views, const ViewCandidate* best,
                        const OrientedBox3* box, int px, double margin);

class BeliefTopdown : public Stage {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  void reset(const EpisodeSpec& episode, Context& ctx) override;
  void run(std::string_view op, Io& io, Context& ctx) override;

 private:
  int px_ = 4, step_ = 0;
  double margin_ = 0.3;
};

}  // namespace bcse::viz
