// `bcse scene render` and `bcse scene generate` in library form.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace bcse::world {

enum class SceneKind { Visible, Occluded, HeavyOcclusion };
/// "visible", "occluded", "heavy_occlusion"; throws std::invalid_argument otherwise.
SceneKind parse_scene_kind(const std::string& kind);
const char* to_string(SceneKind kind);

/// Writes a procedurally generated, validated scene file into `out_dir` and returns its path.
/// The scene's queries are checked by rendering: targets visible (Visible) or hidden from the
/// observation pose (Occluded) and also from above (HeavyOcclusion).
std::filesystem::path generate_scene(std::uint64_t seed, SceneKind kind, const std::filesystem::path& out_dir);

/// Plays the scene and writes into `out_dir`: color.png, depth.png (16-bit mm), instance_mask.png,
/// part_mask.png (16-bit ids), masks_preview.png, contact_sheet.png, history/frame-NNNNNN.{color,depth}.png,
/// events.txt. Returns the written files.
std::vector<std::filesystem::path> render_scene_outputs(const std::filesystem::path& scene_path,
                                                        const std::filesystem::path& out_dir, std::uint64_t seed);

}  // namespace bcse::world
