// `speedpilot replay LOG`: re-run supervisor + controllers on a run log; report the first
// differences, exit 1 if there are any.
#include <cstdio>

#include "app/cli/commands.h"
#include "app/runlog/replay.h"

namespace sp::app {
namespace {

int run_replay(const std::string& path, std::size_t max_reported) {
  runlog::RunLog log = runlog::read_run_log(path);
  log.header.controller_file = asset_path(log.header.controller_file);
  const runlog::ReplayReport r = runlog::replay(log, rt::LoopConfig{}, max_reported);
  for (const auto& d : r.first)
    std::printf("tick %llu (line %d): %s logged %s, replayed %s\n", static_cast<unsigned long long>(d.tick), d.line,
                d.field.c_str(), d.logged.c_str(), d.replayed.c_str());
  std::printf("replay %s: %zu ticks, %zu differ\n", path.c_str(), r.ticks, r.differing_ticks);
  return r.differing_ticks == 0 ? 0 : 1;
}

}  // namespace

void register_replay(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  auto max_reported = std::make_shared<std::size_t>(10);
  CLI::App* cmd = app.add_subcommand("replay", "Re-run supervisor and controllers on a run log; report differences");
  cmd->add_option("LOG", *path, "Run log (JSON lines, from demo/endurance --log)")->required();
  cmd->add_option("--max", *max_reported, "Differences to print")->capture_default_str();
  cmd->callback([path, max_reported] {
    const int rc = run_replay(*path, *max_reported);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace sp::app
