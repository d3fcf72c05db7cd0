#include "runtime/sim/operator_script.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sp::rt {

namespace {
constexpr std::string_view kKeys = "ebgadcotq";
}

OperatorScript OperatorScript::parse(const std::string& text, const std::string& source_name) {
  OperatorScript script;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  double last_t = 0.0;
  auto fail = [&](const std::string& why) {
    throw std::runtime_error(source_name + ":" + std::to_string(n) + ": " + why);
  };
  while (std::getline(in, line)) {
    ++n;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    std::string t_text, key, edge, extra;
    if (!(fields >> t_text)) continue;
    ScriptEvent ev;
    ev.line = n;
    try {
      std::size_t used = 0;
      ev.t_s = std::stod(t_text, &used);
      if (used != t_text.size()) fail("bad time '" + t_text + "'");
    } catch (const std::logic_error&) {
      fail("bad time '" + t_text + "' (expected seconds, e.g. 1.5)");
    }
    if (!std::isfinite(ev.t_s) || ev.t_s < 0) fail("time must be finite and >= 0");
    if (ev.t_s < last_t) fail("times must not decrease (" + t_text + " after " + std::to_string(last_t) + ")");
    last_t = ev.t_s;
    if (!(fields >> key)) fail("missing key after the time");
    if (key.size() != 1 || kKeys.find(key[0]) == std::string_view::npos)
      fail("unknown key '" + key + "' (keys: e b g a d c o t q)");
    ev.key = key[0];
    if (fields >> edge) {
      if (edge == "down") ev.edge = KeyEdge::kDown;
      else if (edge == "up") ev.edge = KeyEdge::kUp;
      else fail("unknown edge '" + edge + "' (down or up)");
    }
    if (fields >> extra) fail("unexpected '" + extra + "' after the event");
    script.events_.push_back(ev);
  }
  return script;
}

OperatorScript OperatorScript::load(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open operator script");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse(ss.str(), path);
}

OperatorScript OperatorScript::default_demo() { return parse("1.0 e\n", "<default script>"); }

std::vector<ScriptEvent> OperatorScript::due(double t_s) {
  std::vector<ScriptEvent> out;
  // Half a physics step of slack so "1.0" fires on the tick stamped 1.0 despite rounding.
  while (next_ < events_.size() && events_[next_].t_s <= t_s + 1e-6) out.push_back(events_[next_++]);
  return out;
}

}  // namespace sp::rt
