// render_scene_outputs: the files `bcse scene render` writes.
#include <bcse/world/ground_truth.hpp>
#include <bcse/world/image_io.hpp>
#include <bcse/world/outputs.hpp>
#include <bcse/world/world.hpp>

#include <cstdio>
#include <fstream>

namespace bcse::world {

namespace {

// Frames of the video shrunk 4x into a grid of `cols` columns, nearest-neighbour.
ColorImage contact_sheet(const Video& video, int cols, int max_tiles) {
  const int n = std::min<int>(max_tiles, static_cast<int>(video.frames.size()));
  if (n == 0) return {};
  const int W = video.frames[0]->color.width / 4, H = video.frames[0]->color.height / 4, gap = 2;
  const int rows = (n + cols - 1) / cols;
  ColorImage sheet(cols * (W + gap) + gap, rows * (H + gap) + gap, 3, 255);
  for (int t = 0; t < n; ++t) {
    const std::size_t f = n == 1 ? 0 : static_cast<std::size_t>(t) * (video.frames.size() - 1) / (n - 1);
    const ColorImage& src = video.frames[f]->color;
    const int ox = gap + (t % cols) * (W + gap), oy = gap + (t / cols) * (H + gap);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        for (int c = 0; c < 3; ++c) sheet.at(ox + x, oy + y, c) = src.at(4 * x + 2, 4 * y + 2, c);
  }
  return sheet;
}

}  // namespace

std::vector<std::filesystem::path> render_scene_outputs(const std::filesystem::path& scene_path,
                                                        const std::filesystem::path& out_dir, std::uint64_t seed) {
  auto scene = std::make_shared<const Scene>(load_scene(scene_path));
  World world(*scene);
  HistoryOptions opt;
  opt.render.seed = seed;
  auto history = std::make_shared<const History>(world.play_history(opt));
  std::filesystem::create_directories(out_dir / "history");
  std::vector<std::filesystem::path> files;
  auto add = [&](const std::filesystem::path& p) {
    files.push_back(p);
    return p;
  };
  const RgbdFrame& last = *history->video.frames.back();
  const FrameTruth& truth = history->truth.back();
  write_png(add(out_dir / "color.png"), last.color);
  write_depth_png(add(out_dir / "depth.png"), last.depth);
  write_mask_png(add(out_dir / "instance_mask.png"), truth.instance);
  write_mask_png(add(out_dir / "part_mask.png"), truth.part);
  write_png(add(out_dir / "masks_preview.png"), colorize_mask(truth.instance));
  write_png(add(out_dir / "contact_sheet.png"), contact_sheet(history->video, 6, 24));
  for (std::size_t i = 0; i < history->video.frames.size(); ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "frame-%06zu", i);
    write_png(add(out_dir / "history" / (std::string(name) + ".color.png")), history->video.frames[i]->color);
    write_depth_png(add(out_dir / "history" / (std::string(name) + ".depth.png")), history->video.frames[i]->depth);
  }
  // Ground truth summary beside the pictures, for people looking at them.
  GroundTruth gt(scene, history);
  std::ofstream log(add(out_dir / "events.txt"));
  log << "# scene " << scene->name << ", " << history->video.frames.size() << " frames at " << history->video.fps
      << " fps, seed " << seed << "\n# action object other t_start t_end\n";
  for (const auto& e : gt.event_log())
    log << e.action << ' ' << e.object << ' ' << (e.other.empty() ? "-" : e.other) << ' ' << e.t_start << ' ' << e.t_end << "\n";
  log << "# query target visible_pixels_in_last_frame\n";
  for (const auto& q : scene->queries)
    log << q.id << ' ' << q.target_object << (q.target_part.empty() ? "" : "." + q.target_part) << ' '
        << gt.target_pixels(q.id, gt.frame_count() - 1) << "\n";
  return files;
}

}  // namespace bcse::world
