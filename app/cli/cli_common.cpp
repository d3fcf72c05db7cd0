#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include "app/cli/commands.h"

namespace sp::app {

std::string asset_path(const std::string& relative) {
  namespace fs = std::filesystem;
  if (const char* root = std::getenv("SPEEDPILOT_ROOT")) {
    const fs::path p = fs::path(root) / relative;
    if (fs::exists(p)) return p.string();
  }
  if (fs::exists(relative)) return relative;
  // build/bin/speedpilot -> repository root is two levels up.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (fs::path dir = exe.parent_path(); !dir.empty() && dir != dir.root_path(); dir = dir.parent_path()) {
      if (fs::exists(dir / relative)) return (dir / relative).string();
    }
  }
  return relative;
}

int run_cli(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "speedpilot: error: %s\n", e.what());
    return 2;
  }
  return 0;
}

}  // namespace sp::app
