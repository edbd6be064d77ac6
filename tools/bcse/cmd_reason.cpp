// bcse reason VIDEO "INSTRUCTION" --out DIR: video reasoning on a plain video
// file or folder of frames (pipelines/reason.yaml: Record, Select, Locate, Point
// in the crop, an expanded crop and the full image).
#include "commands.hpp"
#include "common.hpp"

#include "bcse/framework/scheduler.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>

namespace bcse::cli {

namespace fs = std::filesystem;

namespace {
fs::path reason_pipeline() {
  fs::path p = default_pipeline().parent_path() / "reason.yaml";
  return p;
}
}  // namespace

Command add_reason_command(CLI::App& app, PluginOptions& plugins) {
  auto* sub = app.add_subcommand("reason", "Record, Select, Locate and Point on a plain video with an MLLM; write "
                                           "the event record, the selection, the box and point drawn on the last "
                                           "frame and a contact sheet of the frames the model saw");
  struct Opts {
    std::string video, instruction, out, pipeline;
    std::vector<std::string> sets;
  };
  auto o = std::make_shared<Opts>();
  sub->add_option("video", o->video, "video file (MP4 and friends, through OpenCV) or folder of frames")
      ->required()
      ->check(CLI::ExistingPath);
  sub->add_option("instruction", o->instruction, "the instruction, e.g. \"pick up the cup that was moved last\"")
      ->required();
  sub->add_option("--out", o->out, "output folder")->required();
  sub->add_option("--pipeline", o->pipeline, "pipeline (default: pipelines/reason.yaml)")->check(CLI::ExistingFile);
  sub->add_option("--set", o->sets, "override stage.param=value, e.g. reasoner.endpoint=http://HOST:8000/v1");
  return {sub, [&plugins, o]() {
            std::vector<Override> overrides{{"robot.instruction", o->instruction}};
            if (!parse_overrides(o->sets, overrides)) return int(kInputError);
            const fs::path file = o->pipeline.empty() ? reason_pipeline() : fs::path(o->pipeline);
            Registry reg;
            Pipeline p;
            if (!load_runnable(file, overrides, plugins, reg, p)) return int(kInputError);
            RunOptions ro;
            ro.scene = o->video;
            ro.out_dir = o->out;
            ro.max_episodes = 1;
            RunSummary s;
            try {
              s = run_pipeline(p, reg, ro);
            } catch (const SetupError& e) {
              std::cerr << "error: " << e.what() << "\n";
              return int(kInputError);
            }
            if (s.episodes.empty()) return int(kInputError);
            const EpisodeResult& e = s.episodes[0];
            if (e.status == EpisodeResult::Status::Error) {
              std::cerr << "error: " << e.cause << "\n";
              return int(kEpisodeFailed);
            }
            nlohmann::json v = nlohmann::json::parse(e.values_json.empty() ? "{}" : e.values_json);
            v["instruction"] = o->instruction;
            v["video"] = o->video;
            const fs::path out(o->out), ep = out / "episode-0";
            // The reasoner's pictures, under plain names: the last Point image is the answer.
            std::error_code ec;
            fs::copy_file(ep / "reasoner.frames_seen.jpg", out / "frames_seen.jpg", fs::copy_options::overwrite_existing, ec);
            int last = 0;
            while (fs::exists(ep / ("reasoner.point_" + std::to_string(last + 1) + ".jpg"))) ++last;
            if (last > 0)
              fs::copy_file(ep / ("reasoner.point_" + std::to_string(last) + ".jpg"), out / "last_frame_point.jpg",
                            fs::copy_options::overwrite_existing, ec);
            std::ofstream(out / "reason.json") << v.dump(2) << "\n";
            const bool visible = v.value("visible", false);
            std::cout << "target: " << v.value("target", std::string()) << "\ncue: " << v.value("cue", std::string())
                      << "\n"
                      << (visible ? "pixel: " + v["pixel"].dump() : std::string("NOT_VISIBLE")) << "\nrecords in "
                      << out.string() << " (reason.json, frames_seen.jpg, last_frame_point.jpg)\n";
            return visible ? int(kOk) : int(kEpisodeFailed);
          }};
}

}  // namespace bcse::cli
