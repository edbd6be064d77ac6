// bcse scene render|generate|check: the simulated world's scene files.
#include "commands.hpp"
#include "common.hpp"

#include <bcse/world/outputs.hpp>
#include <bcse/world/scene.hpp>
#ifdef BCSE_HAVE_REACH
#include <bcse/reach/scene_reach.hpp>
#endif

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
    bool reach = false, heavy = false, no_reach = false, grasps = false;
    int hemisphere = 100;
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
  generate->add_option("--count", o->count,
                       "how many scenes (seeds seed, seed+1, ...; a seed with no valid scene is reported and "
                       "skipped, at most 4 x count of them)")
      ->check(CLI::PositiveNumber);
  generate->add_option("--out", o->out, "output folder")->required();
#ifdef BCSE_HAVE_REACH
  generate->add_flag("--no-reach", o->no_reach, "skip the arm's solvability check (scene check --reach) of each scene");
#endif

  auto* check = sub->add_subcommand("check", "Load scene files and report every error with file:line:column");
  check->add_option("files", o->files, "scene files")->required()->check(CLI::ExistingFile);
#ifdef BCSE_HAVE_REACH
  check->add_flag("--reach", o->reach,
                  "also check that the arm can solve each query: observation pose reachable (an error if not), a "
                  "feasible grasp, 3 reachable views of a hidden target, a visible target visible from the pose used");
  check->add_flag("--heavy", o->heavy,
                  "with --reach: heavy occlusion, i.e. no top view and at most 20% of the reachable hemisphere views "
                  "show a hidden target");
  check->add_flag("--grasps", o->grasps, "with --reach: print every grasp candidate's outcome, not only when none is feasible");
  check->add_option("--hemisphere", o->hemisphere, "with --heavy: reachable hemisphere views sampled")
      ->check(CLI::PositiveNumber);
#endif

  return {sub, [o, render, generate, check]() {
            try {
              if (render->parsed()) {
                for (const auto& f : world::render_scene_outputs(o->scene, o->out, o->seed)) std::cout << f.string() << "\n";
              } else if (generate->parsed()) {
                const world::SceneKind kind = world::parse_scene_kind(o->kind);
                world::SceneAcceptor accept;
#ifdef BCSE_HAVE_REACH
                if (!o->no_reach) {
                  accept = [kind](const std::filesystem::path& f) -> std::string {
                    reach::ReachOptions ro;
                    // The plain check (pose, grasp, >= 3 views); heavy_occlusion scenes also the
                    // heavy criteria (`scene check --reach --heavy`).
                    ro.heavy = kind == world::SceneKind::HeavyOcclusion;
                    ro.hemisphere_views = ro.heavy ? 100 : 0;
                    const auto r = reach::check_scene_reach(f, ro);
                    std::cerr << reach::format_reach(r);
                    if (!r.observation_ok) return r.observation_reason;
                    for (const auto& q : r.queries)
                      if (!q.ok()) return q.id + ": " + q.problems.front();
                    return "";
                  };
                }
#endif
                // Many seeds' draws do not fit (the shipped sets skip them): the next seed is
                // tried, so `--count N` writes N scenes; a run of misses is bounded.
                int written = 0, skipped = 0;
                for (std::uint64_t s = o->seed; written < o->count; ++s) {
                  try {
                    std::cout << world::generate_scene(s, kind, o->out, accept).string() << std::endl;
                    ++written;
                  } catch (const world::NoValidScene& e) {
                    std::cerr << "seed " << s << " skipped: " << e.what() << "\n";
                    if (++skipped >= 4 * o->count)
                      throw std::runtime_error(std::to_string(skipped) + " seeds from " + std::to_string(o->seed) +
                                               " had no valid scene; " + std::to_string(written) + " of " +
                                               std::to_string(o->count) + " written");
                  }
                }
              } else if (check->parsed()) {
                bool ok = true;
                for (const auto& f : o->files) {
                  try {
                    world::load_scene(f);
#ifdef BCSE_HAVE_REACH
                    if (o->reach) {
                      reach::ReachOptions ro;
                      ro.heavy = o->heavy;
                      ro.hemisphere_views = o->heavy ? o->hemisphere : 0;
                      ro.stop_early = false;  // report every feasible grasp and seeing view
                      if (o->grasps) ro.observe_rolls = 3;  // observability from every roll the arm reaches
                      const auto r = reach::check_scene_reach(f, ro);
                      std::cout << reach::format_reach(r, o->grasps);
                      if (!r.ok()) {
                        ok = false;
                        if (r.observation_ok) std::cout << f << ": error: some query cannot be solved by the arm\n";
                      } else {
                        std::cout << f << ": ok, every query solvable\n";
                      }
                      continue;
                    }
#endif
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
