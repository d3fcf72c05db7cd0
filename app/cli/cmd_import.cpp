// `speedpilot import`: a real car's video + speed log -> the dataset format.
#include <cstdio>

#include "app/cli/commands.h"
#include "app/recording/video_import.h"

namespace sp::app {

void register_import(CLI::App& app) {
  struct Args {
    std::string video, speed_log, out;
    rec::ImportOptions opt;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("import", "Import a real recording (video + speed log CSV t_s,speed_mps) as a dataset");
  cmd->add_option("--video", a->video, "Video file (anything cv::VideoCapture reads)")->required();
  cmd->add_option("--speed-log", a->speed_log, "CSV with header t_s,speed_mps")->required();
  cmd->add_option("--out", a->out, "Output dataset directory")->required();
  cmd->add_option("--fps", a->opt.fps, "Frame rate (default: from the container)");
  cmd->add_option("--time-offset", a->opt.time_offset_s, "Log time of the first video frame, s")->capture_default_str();
  cmd->callback([a] {
    const rec::ImportSummary s = rec::import_video(a->video, a->speed_log, a->out, a->opt);
    std::printf("import: %s -> %s (id %s): %zu frames in %zu sequences, %zu frames outside the log dropped\n",
                a->video.c_str(), a->out.c_str(), s.id.c_str(), s.frames, s.sequences, s.dropped);
  });
}

}  // namespace sp::app
