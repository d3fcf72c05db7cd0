// `speedpilot dataset stats DIR [--sheet out.png]`: validate a dataset and describe it.
#include <opencv2/imgcodecs.hpp>

#include <cstdio>

#include "app/cli/commands.h"
#include "app/recording/dataset_stats.h"

namespace sp::app {

void register_dataset(CLI::App& app) {
  struct Args {
    std::string dir, sheet;
    int samples = 24;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("dataset", "Dataset tools");
  cmd->require_subcommand(1);
  CLI::App* stats = cmd->add_subcommand("stats", "Validate a dataset, print its statistics, write a contact sheet");
  stats->add_option("dir", a->dir, "Dataset directory")->required();
  stats->add_option("--sheet", a->sheet, "Write a contact sheet PNG of sample frames with their labels");
  stats->add_option("--samples", a->samples, "Frames on the contact sheet")->capture_default_str();
  stats->callback([a] {
    const data::Dataset ds = data::Dataset::open(a->dir);
    std::printf("%s", rec::format_stats(ds, rec::compute_stats(ds)).c_str());
    if (!a->sheet.empty()) {
      if (!cv::imwrite(a->sheet, rec::contact_sheet(ds, a->samples))) throw std::runtime_error("cannot write " + a->sheet);
      std::printf("contact sheet: %s\n", a->sheet.c_str());
    }
  });
}

}  // namespace sp::app
