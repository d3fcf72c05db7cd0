// libFuzzer target for the tree loader (bt/xml_loader, includes, scripts, the builder) and a few
// ticks of what loads. The input is one or two files: the text before the first line
// "--include--" is main.xml, the rest is inc.xml, both written to a private temp folder, so
// `<include path="inc.xml"/>` (or "main.xml": a cycle) reaches a second file. A LoadError is the
// expected outcome of a bad file, a RuntimeError of a bad tick (scripts, ports); anything else
// (crash, hang, LogicError, sanitizer report) is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <string_view>

#include "bt/behavior_tree.h"
#include "common/clock.h"

namespace {

const std::string& workDir() {
  static const std::string dir = [] {
    char pattern[] = "/tmp/fuzz_tree_xml.XXXXXX";
    const char* made = mkdtemp(pattern);
    if (made == nullptr) std::abort();
    return std::string(made);
  }();
  return dir;
}

void writeFile(const std::string& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  constexpr std::string_view kMarker = "\n--include--\n";
  const std::size_t split = input.find(kMarker);
  const std::string main_path = workDir() + "/main.xml";
  const std::string include_path = workDir() + "/inc.xml";
  writeFile(main_path, input.substr(0, split));
  writeFile(include_path, split == std::string_view::npos ? std::string_view()
                                                          : input.substr(split + kMarker.size()));

  sp::SimClock clock;
  sp::bt::BehaviorTreeFactory factory(clock);
  factory.registerScriptingEnum("RED", 0);
  factory.registerScriptingEnum("GREEN", 1);
  try {
    factory.registerBehaviorTreeFromFile(main_path);
    sp::bt::Tree tree = factory.createMainTree();
    for (int tick = 0; tick < 4; ++tick) {
      try {
        if (tree.tickOnce() != sp::bt::NodeStatus::RUNNING) break;
      } catch (const sp::bt::RuntimeError&) {
        break;
      }
      clock.advance_s(0.5);
    }
  } catch (const sp::bt::LoadError&) {
  }
  return 0;
}
