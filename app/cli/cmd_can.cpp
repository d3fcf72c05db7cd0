// `speedpilot can dump DBC` and `speedpilot can decode DBC LOG`: wiring over vehicle_io/can.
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

  auto dbc = std::make_shared<std::string>();
  CLI::App* dump = can->add_subcommand("dump", "List the messages and signals of a DBC file");
  dump->add_option("DBC", *dbc, "DBC file")->required();
  dump->callback([dbc] {
    const can::Database db = can::load_dbc_file(*dbc);
    for (const auto& w : db.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    std::fputs(can::dump_dbc(db).c_str(), stdout);
  });

  auto dbc2 = std::make_shared<std::string>();
  auto log = std::make_shared<std::string>();
  CLI::App* decode = can->add_subcommand("decode", "Decode the frames of a candump log with a DBC file");
  decode->add_option("DBC", *dbc2, "DBC file")->required();
  decode->add_option("LOG", *log, "candump log file (candump -l format)")->required();
  decode->callback([dbc2, log] {
    const can::Database db = can::load_dbc_file(*dbc2);
    std::ifstream in(*log);
    if (!in) throw std::runtime_error(*log + ": cannot open file");
    const can::DecodeLogStats s = can::decode_log(db, in, std::cout, *log);
    std::fprintf(stderr, "%llu frames: %llu decoded, %llu unknown id, %llu dlc mismatch\n",
                 static_cast<unsigned long long>(s.frames), static_cast<unsigned long long>(s.decoded),
                 static_cast<unsigned long long>(s.unknown_id), static_cast<unsigned long long>(s.dlc_mismatch));
  });
}

}  // namespace sp::app
