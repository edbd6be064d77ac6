// bcse scene render|generate|check: the simulated world's scene files.
#include "commands.hpp"
#include "common.hpp"

#include <bcse/world/outputs.hpp>
#include <bcse/world/scene.hpp>

#include <iostream>

namespace bcse::cli {

Command add_scene_command(CLI::App& app) {
  auto* sub = app.add_subcommand("scene", "Render, generate or check scene files of the simulated world");
  sub->require_subcommand(1);
  struct Opts {
    std::string scene, out, kind = "occluded";
    std::uint64_t seed = 0;
    int count = 1;
    std::vector<std::string> files;
  };
  auto o = std::make_shared<Opts>();

  auto* render = sub->add_subcommand("render", "Write the initial colour, depth (16-bit mm) and masks, a contact "
                                               "sheet and the frames of the history video");
  render->add_option("scene", o->scene, "scene file")->required()->check(CLI::ExistingFile);
  render->add_option("--out", o->out, "output folder")->required();
  render->add_option("--seed", o->seed, "noise seed");

  auto* generate = sub->add_subcommand("generate", "Write procedurally generated, validated scene files");
  generate->add_option("--seed", o->seed, "seed of the first scene");
  generate->add_option("--kind", o->kind, "visible, occluded or heavy_occlusion")
      ->check(CLI::IsMember({"visible", "occluded", "heavy_occlusion"}));
  generate->add_option("--count", o->count, "how many scenes (seeds seed, seed+1, ...)")->check(CLI::PositiveNumber);
  generate->add_option("--out", o->out, "output folder")->required();

  auto* check = sub->add_subcommand("check", "Load scene files and report every error with file:line:column");
  check->add_option("files", o->files, "scene files")->required()->check(CLI::ExistingFile);

  return {sub, [o, render, generate, check]() {
            try {
              if (render->parsed()) {
                for (const auto& f : world::render_scene_outputs(o->scene, o->out, o->seed)) std::cout << f.string() << "\n";
              } else if (generate->parsed()) {
                for (int i = 0; i < o->count; ++i)
                  std::cout << world::generate_scene(o->seed + i, world::parse_scene_kind(o->kind), o->out).string() << "\n";
              } else if (check->parsed()) {
                bool ok = true;
                for (const auto& f : o->files) {
                  try {
                    world::load_scene(f);
                    std::cerr << f << ": ok\n";
                  } catch (const world::SceneError& e) {
                    std::cerr << e.what();
                    if (std::string(e.what()).back() != '\n') std::cerr << "\n";
                    ok = false;
                  }
                }
                return ok ? int(kOk) : int(kInputError);
              }
            } catch (const world::SceneError& e) {
              std::cerr << e.what() << "\n";
              return int(kInputError);
            }
            return int(kOk);
          }};
}

}  // namespace bcse::cli
