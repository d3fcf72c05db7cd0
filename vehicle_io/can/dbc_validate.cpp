#include "vehicle_io/can/dbc_validate.h"

#include <map>
#include <set>

#include "vehicle_io/can/dbc_error.h"
#include "vehicle_io/can/signal_layout.h"

namespace sp::can {
namespace {

std::uint64_t key(std::uint32_t id, bool extended) {
  return (static_cast<std::uint64_t>(extended) << 32) | id;
}

void check_signals(const Message& m, const DbcValidateOptions& opt, DbcValidation& out) {
  auto error = [&](int line, const std::string& r) { out.errors.push_back({line, r}); };
  auto overlap = [&](int line, const std::string& r) {
    (opt.strict ? out.errors : out.warnings).push_back({line, r});
  };
  std::set<std::string> names;
  int multiplexers = 0;
  bool any_multiplexed = false;
  std::vector<std::vector<int>> bits(m.signals.size());
  for (std::size_t i = 0; i < m.signals.size(); ++i) {
    const Signal& s = m.signals[i];
    const std::string where = "signal " + m.name + "." + s.name;
    if (!names.insert(s.name).second) error(s.line, "duplicate " + where);
    if (s.factor == 0.0) error(s.line, where + ": factor must not be 0");
    if (s.mux == MuxRole::kMultiplexer) ++multiplexers;
    if (s.mux == MuxRole::kMultiplexed) any_multiplexed = true;
    bits[i] = signal_bit_positions(s, m.dlc * 8);
    if (bits[i].empty()) {
      error(s.line, where + " (start " + std::to_string(s.start_bit) + ", length " +
                        std::to_string(s.length) + ") exceeds the message's dlc of " +
                        std::to_string(m.dlc) + " bytes");
    }
  }
  if (multiplexers > 1) error(m.line, "message " + m.name + " has more than one multiplexer (M)");
  if (any_multiplexed && multiplexers == 0) {
    error(m.line, "message " + m.name + " has multiplexed signals (mN) but no multiplexer (M)");
  }
  for (std::size_t i = 0; i < m.signals.size(); ++i) {
    for (std::size_t j = i + 1; j < m.signals.size(); ++j) {
      const Signal& a = m.signals[i];
      const Signal& b = m.signals[j];
      const bool exclusive = a.mux == MuxRole::kMultiplexed && b.mux == MuxRole::kMultiplexed &&
                             a.mux_value != b.mux_value;
      if (exclusive || bits[i].empty() || bits[j].empty()) continue;
      const std::set<int> sa(bits[i].begin(), bits[i].end());
      for (int p : bits[j]) {
        if (sa.contains(p)) {
          overlap(b.line, "signal " + m.name + "." + b.name + " overlaps " + a.name + " at bit " +
                              std::to_string(p));
          break;
        }
      }
    }
  }
}

}  // namespace

DbcValidation check_dbc(const DbcDocument& doc, const DbcValidateOptions& opt) {
  DbcValidation out;
  auto dangling = [&](int line, const std::string& r) {
    (opt.strict ? out.errors : out.warnings).push_back({line, r});
  };
  for (int line : doc.multiplexer_extended_lines) {
    out.errors.push_back({line, "extended multiplexing (mNM) is not supported"});
  }
  std::map<std::uint64_t, const Message*> ids;
  std::set<std::string> names;
  for (const Message& m : doc.messages) {
    if (m.dlc > 8)
      out.errors.push_back({m.line, "message " + m.name + ": dlc " + std::to_string(m.dlc) +
                                        " > 8 (CAN FD is not supported)"});
    if (!m.extended && m.id > 0x7FF) {
      out.errors.push_back({m.line, "message " + m.name + ": standard id " + std::to_string(m.id) +
                                        " exceeds 11 bits (set bit 31 for extended ids)"});
    }
    if (m.extended && m.id > 0x1FFFFFFF)
      out.errors.push_back({m.line, "message " + m.name + ": extended id exceeds 29 bits"});
    if (!ids.emplace(key(m.id, m.extended), &m).second)
      out.errors.push_back(
          {m.line, "duplicate message id " + std::to_string(m.id) + " (" + m.name + ")"});
    if (!names.insert(m.name).second)
      out.errors.push_back({m.line, "duplicate message name " + m.name});
    if (m.dlc <= 8) check_signals(m, opt, out);
  }
  auto find_signal = [&](std::uint32_t id, bool ext, const std::string& sig) -> const Signal* {
    const auto it = ids.find(key(id, ext));
    return it == ids.end() ? nullptr : it->second->find_signal(sig);
  };
  auto check_ref = [&](const DbcObjectRef& r, int line, const char* what) {
    if (r.object == "BO_" && !ids.contains(key(r.id, r.extended))) {
      dangling(line, std::string(what) + " refers to unknown message id " + std::to_string(r.id));
    } else if (r.object == "SG_" && find_signal(r.id, r.extended, r.name) == nullptr) {
      dangling(line, std::string(what) + " refers to unknown signal " + std::to_string(r.id) + " " +
                         r.name);
    }
  };
  for (const auto& c : doc.comments) check_ref(c.target, c.line, "CM_");
  for (const auto& a : doc.attribute_values) check_ref(a.target, a.line, "BA_");
  for (const auto& c : doc.choices) {
    if (find_signal(c.id, c.extended, c.signal) == nullptr)
      dangling(c.line, "VAL_ refers to unknown signal " + std::to_string(c.id) + " " + c.signal);
  }
  for (const auto& v : doc.value_types) {
    const Signal* s = find_signal(v.id, v.extended, v.signal);
    if (s == nullptr) {
      dangling(v.line,
               "SIG_VALTYPE_ refers to unknown signal " + std::to_string(v.id) + " " + v.signal);
    } else if ((v.type == 1 && s->length != 32) || (v.type == 2 && s->length != 64)) {
      out.errors.push_back({v.line, "SIG_VALTYPE_ " + v.signal +
                                        ": float needs 32 bits, double 64, signal has " +
                                        std::to_string(s->length)});
    }
  }
  return out;
}

std::vector<std::string> validate_dbc(const DbcDocument& doc, const DbcValidateOptions& opt) {
  const DbcValidation v = check_dbc(doc, opt);
  if (!v.errors.empty()) {
    std::string reason = v.errors.front().reason;
    if (v.errors.size() > 1)
      reason += " (and " + std::to_string(v.errors.size() - 1) + " more errors)";
    throw DbcError(doc.source, v.errors.front().line, reason);
  }
  std::vector<std::string> warnings;
  for (const auto& w : v.warnings)
    warnings.push_back(doc.source + ":" + std::to_string(w.line) + ": " + w.reason);
  return warnings;
}

}  // namespace sp::can
