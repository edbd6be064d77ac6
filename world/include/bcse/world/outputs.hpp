// `bcse scene render` and `bcse scene generate` in library form.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace bcse::world {

enum class SceneKind { Visible, Occluded, HeavyOcclusion };
/// "visible", "occluded", "heavy_occlusion"; throws std::invalid_argument otherwise.
SceneKind parse_scene_kind(const std::string& kind);
const char* to_string(SceneKind kind);

/// A further test of a written candidate scene file (e.g. that the arm can solve it, which
/// needs the robot library): "" accepts it, anything else is the problem and rejects it.
using SceneAcceptor = std::function<std::string(const std::filesystem::path& candidate)>;

/// No attempt for a seed gave a scene that passes every check (the seed's draws do not fit).
class NoValidScene : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Writes a procedurally generated, validated scene file into `out_dir` and returns its path.
/// The scene's queries are checked by rendering: targets visible (Visible) or hidden from the
/// observation pose (Occluded) and also from above (HeavyOcclusion); then by `accept`, if given.
/// Throws NoValidScene when no attempt of `attempts` passes (other std::runtime_errors: I/O).
std::filesystem::path generate_scene(std::uint64_t seed, SceneKind kind, const std::filesystem::path& out_dir,
                                     const SceneAcceptor& accept = {}, int attempts = 40);

/// Plays the scene and writes into `out_dir`: color.png, depth.png (16-bit mm), instance_mask.png,
/// part_mask.png (16-bit ids), masks_preview.png, contact_sheet.png, history/frame-NNNNNN.{color,depth}.png,
/// events.txt. Returns the written files.
std::vector<std::filesystem::path> render_scene_outputs(const std::filesystem::path& scene_path,
                                                        const std::filesystem::path& out_dir, std::uint64_t seed);

}  // namespace bcse::world
