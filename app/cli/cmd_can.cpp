// `speedpilot can dump DBC [--lenient]` and `speedpilot can decode DBC LOG [--strict]`: wiring
// over vehicle_io/can.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "vehicle_io/can/dbc_load.h"
#include "vehicle_io/can/dbc_text.h"
#include "app/cli/commands.h"

namespace sp::app {

void register_can(CLI::App& app) {
  CLI::App* can = app.add_subcommand("can", "CAN database (DBC) and candump log tools");
  can->require_subcommand(1);

  struct DumpArgs {
    std::string dbc;
    bool lenient = false;
  };
  auto d = std::make_shared<DumpArgs>();
  CLI::App* dump = can->add_subcommand("dump", "List the messages and signals of a DBC file");
  dump->add_option("DBC", d->dbc, "DBC file")->required();
  dump->add_flag("--lenient", d->lenient,
                 "Warn about each error, skip what it names and go on (default: refuse the file, "
                 "listing every error)");
  dump->callback([d] {
    const can::Database db = can::load_dbc_file(d->dbc, {.lenient = d->lenient});
    for (const auto& w : db.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    std::fputs(can::dump_dbc(db).c_str(), stdout);
  });

  struct DecodeArgs {
    std::string dbc;
    std::string log;
    bool lenient = false;
    bool strict = false;
  };
  auto a = std::make_shared<DecodeArgs>();
  CLI::App* decode =
      can->add_subcommand("decode", "Decode the frames of a candump log with a DBC file");
  decode->add_option("DBC", a->dbc, "DBC file")->required();
  decode->add_option("LOG", a->log,
                     "candump log (candump -l, any can-utils variant) or candump's plain output")
      ->required();
  decode->add_flag("--lenient", a->lenient, "Load the DBC file leniently (as can dump --lenient)");
  decode->add_flag("--strict", a->strict,
                   "Stop at the first bad log line (default: report it with its number and go on)");
  decode->callback([a] {
    const can::Database db = can::load_dbc_file(a->dbc, {.lenient = a->lenient});
    for (const auto& w : db.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    std::ifstream in(a->log, std::ios::binary);
    if (!in) throw std::runtime_error(a->log + ": cannot open file");
    const can::DecodeLogStats s =
        can::decode_log(db, in, std::cout, a->log, {.strict = a->strict},
                        [](const std::string& msg) { std::fprintf(stderr, "warning: %s\n", msg.c_str()); });
    std::fprintf(stderr,
                 "%llu frames: %llu decoded, %llu unknown id, %llu remote, %llu dlc mismatch; "
                 "%llu bad lines skipped, %llu frames dropped (DROPCOUNT)\n",
                 static_cast<unsigned long long>(s.frames), static_cast<unsigned long long>(s.decoded),
                 static_cast<unsigned long long>(s.unknown_id), static_cast<unsigned long long>(s.remote),
                 static_cast<unsigned long long>(s.dlc_mismatch),
                 static_cast<unsigned long long>(s.bad_lines),
                 static_cast<unsigned long long>(s.dropped_frames));
  });
}

}  // namespace sp::app
