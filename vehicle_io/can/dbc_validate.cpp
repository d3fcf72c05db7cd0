#include "vehicle_io/can/dbc_validate.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include "vehicle_io/can/can_frame.h"
#include "vehicle_io/can/signal_layout.h"

namespace sp::can {
namespace {

std::string hex(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%X", static_cast<unsigned>(v));
  return buf;
}

bool is_fd_length(int dlc) {
  static constexpr int kLengths[] = {12, 16, 20, 24, 32, 48, 64};
  return dlc <= 8 || std::find(std::begin(kLengths), std::end(kLengths), dlc) != std::end(kLengths);
}

bool disjoint(const std::vector<std::pair<std::uint64_t, std::uint64_t>>& a,
              const std::vector<std::pair<std::uint64_t, std::uint64_t>>& b) {
  for (const auto& [alo, ahi] : a) {
    for (const auto& [blo, bhi] : b) {
      if (alo <= bhi && blo <= ahi) return false;
    }
  }
  return true;
}

class Checker {
 public:
  Checker(const DbcDocument& doc, const DbcValidateOptions& opt) : doc_(doc), opt_(opt) {}

  DbcValidation run() {
    std::map<std::uint64_t, std::size_t> ids;
    std::set<std::string> names;
    for (std::size_t mi = 0; mi < doc_.messages.size(); ++mi) {
      const Message& m = doc_.messages[mi];
      if (m.extended && m.id > kExtendedIdMask) {
        error({m.line, "message " + m.name + ": id " + hex(m.id) + " exceeds 29 bits", mi});
        continue;
      }
      if (!ids.emplace(dbc_id_key(m.id, m.extended), mi).second) {
        error({m.line, "duplicate message id " + hex(m.id) + " (" + m.name + ")", mi});
        continue;
      }
      if (!names.insert(m.name).second) {
        ids.erase(dbc_id_key(m.id, m.extended));
        error({m.line, "duplicate message name " + m.name, mi});
        continue;
      }
      if (!is_fd_length(m.dlc)) {
        out_.warnings.push_back(
            {m.line, "message " + m.name + ": dlc " + std::to_string(m.dlc) +
                         " is not a CAN FD length (12, 16, 20, 24, 32, 48 or 64 bytes)"});
      }
      check_signals(mi);
    }
    ids_ = std::move(ids);
    check_references();
    return std::move(out_);
  }

 private:
  void error(DbcFinding f) { out_.errors.push_back(std::move(f)); }
  void strict_or_warn(DbcFinding f) {
    (opt_.strict && !opt_.lenient ? out_.errors : out_.warnings).push_back(std::move(f));
  }

  void check_signals(std::size_t mi) {
    const Message& m = doc_.messages[mi];
    std::set<std::string> names;
    int plain_switches = 0;
    for (const Signal& s : m.signals) plain_switches += s.mux == MuxRole::kMultiplexer ? 1 : 0;
    std::vector<std::vector<int>> bits(m.signals.size());
    std::vector<DbcMuxResolution> mux(m.signals.size());
    bool ambiguous_reported = false;
    for (std::size_t si = 0; si < m.signals.size(); ++si) {
      const Signal& s = m.signals[si];
      const std::string where = "signal " + m.name + "." + s.name;
      if (!names.insert(s.name).second) {
        error({s.line, "duplicate " + where, mi, si});
        continue;
      }
      if (s.factor == 0.0) error({s.line, where + ": factor must not be 0", mi, si});
      bits[si] = signal_bit_positions(s, m.dlc * 8);
      if (bits[si].empty()) {
        error({s.line,
               where + " (start " + std::to_string(s.start_bit) + ", length " +
                   std::to_string(s.length) + ") exceeds the message's dlc of " +
                   std::to_string(m.dlc) + " bytes",
               mi, si});
      }
      if (s.mux != MuxRole::kMultiplexed) continue;
      mux[si] = resolve_mux(doc_, m, s);
      const DbcMuxResolution& r = mux[si];
      if (r.entry == nullptr && plain_switches > 1 && !ambiguous_reported) {
        ambiguous_reported = true;
        out_.warnings.push_back(
            {s.line, where + " is multiplexed (m" + std::to_string(s.mux_value) +
                         ") without SG_MUL_VAL_ and message " + m.name + " has " +
                         std::to_string(plain_switches) +
                         " multiplexers (M): taken as selected by the first, " + r.switch_name});
      }
      if (r.switch_name.empty()) {
        error({s.line, "message " + m.name + " has multiplexed signals (mN) but no multiplexer (M)",
               mi, si});
        continue;
      }
      const Signal* sw = m.find_signal(r.switch_name);
      // Without an SG_MUL_VAL_ entry the switch is the message's own M signal: the line is the
      // multiplexed signal's (found by fuzz_dbc_parser: r.entry was dereferenced while null).
      const int at_line = r.entry != nullptr ? r.entry->line : s.line;
      if (sw == nullptr) {
        error({at_line,
               "SG_MUL_VAL_ " + s.name + ": switch " + r.switch_name + " is not a signal of " +
                   m.name,
               mi, si, kNoIndex, r.entry_index});
      } else if (!sw->is_switch()) {
        error({at_line,
               "SG_MUL_VAL_ " + s.name + ": switch " + r.switch_name +
                   " is not a multiplexer (M or mNM)",
               mi, si, kNoIndex, r.entry_index});
      } else if (sw == &s) {
        error({s.line, where + " selects itself", mi, si});
      }
    }
    check_mux_cycles(mi, mux);
    for (std::size_t i = 0; i < m.signals.size(); ++i) {
      for (std::size_t j = i + 1; j < m.signals.size(); ++j) {
        const Signal& a = m.signals[i];
        const Signal& b = m.signals[j];
        const bool exclusive = a.mux == MuxRole::kMultiplexed && b.mux == MuxRole::kMultiplexed &&
                               mux[i].switch_name == mux[j].switch_name &&
                               disjoint(mux[i].ranges, mux[j].ranges);
        if (exclusive || bits[i].empty() || bits[j].empty()) continue;
        const std::set<int> sa(bits[i].begin(), bits[i].end());
        for (int p : bits[j]) {
          if (sa.contains(p)) {
            strict_or_warn({b.line,
                            "signal " + m.name + "." + b.name + " overlaps " + a.name +
                                " at bit " + std::to_string(p),
                            mi, j});
            break;
          }
        }
      }
    }
  }

  // A switch chain (b selected by a, a by b) would leave neither present: refuse it.
  void check_mux_cycles(std::size_t mi, const std::vector<DbcMuxResolution>& mux) {
    const Message& m = doc_.messages[mi];
    for (std::size_t si = 0; si < m.signals.size(); ++si) {
      if (m.signals[si].mux != MuxRole::kMultiplexed) continue;
      std::set<std::string> seen{m.signals[si].name};
      std::size_t cur = si;
      for (std::size_t steps = 0; steps <= m.signals.size(); ++steps) {
        const Signal* sw = m.find_signal(mux[cur].switch_name);
        if (sw == nullptr || sw->mux != MuxRole::kMultiplexed) break;
        if (!seen.insert(sw->name).second) {
          error({m.signals[si].line,
                 "signal " + m.name + "." + m.signals[si].name +
                     ": its multiplexer chain loops (through " + sw->name + ")",
                 mi, si});
          break;
        }
        cur = static_cast<std::size_t>(sw - m.signals.data());
      }
    }
  }

  const Signal* find_signal(std::uint32_t id, bool ext, const std::string& sig) const {
    const auto it = ids_.find(dbc_id_key(id, ext));
    return it == ids_.end() ? nullptr : doc_.messages[it->second].find_signal(sig);
  }
  bool skipped(std::uint32_t id, bool ext) const {
    return std::find(doc_.skipped_ids.begin(), doc_.skipped_ids.end(), dbc_id_key(id, ext)) !=
           doc_.skipped_ids.end();
  }

  void check_references() {
    auto check_ref = [&](const DbcObjectRef& r, int line, const char* what) {
      if ((r.object == "BO_" || r.object == "SG_") && skipped(r.id, r.extended)) return;
      if (r.object == "BO_" && !ids_.contains(dbc_id_key(r.id, r.extended))) {
        strict_or_warn({line, std::string(what) + " refers to unknown message id " + hex(r.id)});
      } else if (r.object == "SG_" && find_signal(r.id, r.extended, r.name) == nullptr) {
        strict_or_warn(
            {line, std::string(what) + " refers to unknown signal " + hex(r.id) + " " + r.name});
      }
    };
    for (const auto& c : doc_.comments) check_ref(c.target, c.line, "CM_");
    for (const auto& a : doc_.attribute_values) check_ref(a.target, a.line, "BA_");
    for (const auto& c : doc_.choices) {
      if (!skipped(c.id, c.extended) && find_signal(c.id, c.extended, c.signal) == nullptr)
        strict_or_warn({c.line, "VAL_ refers to unknown signal " + hex(c.id) + " " + c.signal});
    }
    for (std::size_t i = 0; i < doc_.mux_values.size(); ++i) {
      const auto& v = doc_.mux_values[i];
      if (!skipped(v.id, v.extended) && find_signal(v.id, v.extended, v.signal) == nullptr)
        strict_or_warn(
            {v.line, "SG_MUL_VAL_ refers to unknown signal " + hex(v.id) + " " + v.signal});
    }
    for (std::size_t i = 0; i < doc_.value_types.size(); ++i) {
      const auto& v = doc_.value_types[i];
      if (skipped(v.id, v.extended)) continue;
      const Signal* s = find_signal(v.id, v.extended, v.signal);
      if (s == nullptr) {
        strict_or_warn(
            {v.line, "SIG_VALTYPE_ refers to unknown signal " + hex(v.id) + " " + v.signal});
      } else if ((v.type == 1 && s->length != 32) || (v.type == 2 && s->length != 64)) {
        error({v.line,
               "SIG_VALTYPE_ " + v.signal + ": float needs 32 bits, double 64, signal has " +
                   std::to_string(s->length),
               kNoIndex, kNoIndex, i});
      }
    }
  }

  const DbcDocument& doc_;
  const DbcValidateOptions& opt_;
  DbcValidation out_;
  std::map<std::uint64_t, std::size_t> ids_;
};

}  // namespace

DbcMuxResolution resolve_mux(const DbcDocument& doc, const Message& m, const Signal& s) {
  DbcMuxResolution r;
  for (std::size_t i = 0; i < doc.mux_values.size(); ++i) {
    const DbcMuxValues& v = doc.mux_values[i];
    if (v.id == m.id && v.extended == m.extended && v.signal == s.name) {
      r.switch_name = v.switch_name;
      r.ranges = v.ranges;
      r.entry = &v;
      r.entry_index = i;
      return r;
    }
  }
  if (const Signal* mux = m.multiplexer()) r.switch_name = mux->name;
  r.ranges = {{s.mux_value, s.mux_value}};
  return r;
}

DbcValidation check_dbc(const DbcDocument& doc, const DbcValidateOptions& opt) {
  return Checker(doc, opt).run();
}

std::vector<std::string> validate_dbc(const DbcDocument& doc, const DbcValidateOptions& opt) {
  DbcValidation v = check_dbc(doc, opt);
  std::vector<DbcIssue> errors = doc.errors;
  for (auto& e : v.errors) errors.push_back({e.line, std::move(e.reason)});
  if (!errors.empty()) {
    std::stable_sort(errors.begin(), errors.end(),
                     [](const DbcIssue& a, const DbcIssue& b) { return a.line < b.line; });
    throw DbcError(doc.source, std::move(errors));
  }
  std::vector<DbcIssue> warnings = doc.warnings;
  for (auto& w : v.warnings) warnings.push_back({w.line, std::move(w.reason)});
  std::stable_sort(warnings.begin(), warnings.end(),
                   [](const DbcIssue& a, const DbcIssue& b) { return a.line < b.line; });
  std::vector<std::string> out;
  for (const auto& w : warnings) out.push_back(doc.source + ":" + std::to_string(w.line) + ": " + w.reason);
  return out;
}

}  // namespace sp::can
