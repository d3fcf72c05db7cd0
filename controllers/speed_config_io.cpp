#include "controllers/speed_config_io.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "controllers/load_error.h"

namespace sp::ctl {
namespace {

using FieldSetter = std::function<void(const YAML::Node&)>;
using LineMap = std::map<std::string, int>;  // YAML key path -> 1-based line

/// validate() names struct fields; this maps them to the YAML keys that set them.
const std::map<std::string, std::string> kFieldToKey = {
    {"gains.kp", "pid.kp"},
    {"gains.ki", "pid.ki"},
    {"gains.kd", "pid.kd"},
    {"gains.derivative_tau_s", "pid.derivative_tau_s"},
    {"gains.integral_limit", "pid.integral_limit_mps2"},
    {"gains.back_calculation_gain_1ps", "pid.back_calculation_gain_1ps"},
    {"min_accel_mps2", "envelope.min_accel_mps2"},
    {"max_accel_mps2", "envelope.max_accel_mps2"},
    {"jerk_limit_mps3", "envelope.jerk_limit_mps3"},
    {"emergency_min_accel_floor_mps2", "emergency.min_accel_floor_mps2"},
    {"emergency_jerk_limit_mps3", "emergency.jerk_limit_mps3"},
    {"standstill_speed_mps", "standstill.standstill_speed_mps"},
    {"stop_approach_speed_mps", "standstill.stop_approach_speed_mps"},
    {"standstill_hold_accel_mps2", "standstill.hold_accel_mps2"},
    {"feedforward_gain", "feedforward.gain"},
    {"feedforward_tau_s", "feedforward.tau_s"},
    {"approach_jerk_mps3", "approach.jerk_mps3"},
};

int line_of(const YAML::Node& node) {
  return node.Mark().line + 1;
}

/// Applies `setters` to the keys of `map`; unknown keys and bad values name their line.
void apply(const YAML::Node& map, const std::string& section,
           const std::map<std::string, FieldSetter>& setters, const std::string& source,
           LineMap& lines) {
  if (!map.IsMap()) throw LoadError(source, line_of(map), "'" + section + "' must be a mapping");
  for (const auto& kv : map) {
    // A key must be a plain name: YAML's complex keys ("? [a, b]: 1") are no field.
    if (!kv.first.IsScalar())
      throw LoadError(source, line_of(kv.first), "'" + section + "' has a key that is not a plain name");
    const auto key = kv.first.as<std::string>();
    const auto it = setters.find(key);
    if (it == setters.end())
      throw LoadError(source, line_of(kv.first), "unknown key '" + section + key + "'");
    lines[section + key] = line_of(kv.first);
    try {
      it->second(kv.second);
    } catch (const YAML::Exception&) {
      throw LoadError(source, line_of(kv.second),
                      "'" + section + key + "' has a value of the wrong type");
    }
  }
}

FieldSetter number(double& field) {
  return [&field](const YAML::Node& n) { field = n.as<double>(); };
}

}  // namespace

SpeedControllerSetup parse_speed_setup(const std::string& yaml_text, const std::string& source_name,
                                       const std::string& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& ex) {
    throw LoadError(source_name, ex.mark.line + 1, ex.msg);
  }
  SpeedControllerSetup setup;
  SpeedControllerConfig& c = setup.config;
  PidGains& g = c.gains;
  std::string rule_base;
  LineMap lines;

  const std::map<std::string, FieldSetter> pid = {
      {"kp", number(g.kp)},
      {"ki", number(g.ki)},
      {"kd", number(g.kd)},
      {"derivative_tau_s", number(g.derivative_tau_s)},
      {"integral_limit_mps2", number(g.integral_limit)},
      {"back_calculation_gain_1ps", number(g.back_calculation_gain_1ps)},
      {"anti_windup", [&](const YAML::Node& n) {
         const auto v = n.as<std::string>();
         if (v == "conditional")
           g.anti_windup = AntiWindup::kConditional;
         else if (v == "back_calculation")
           g.anti_windup = AntiWindup::kBackCalculation;
         else
           throw LoadError(source_name, line_of(n),
                           "pid.anti_windup must be 'conditional' or 'back_calculation'");
       }}};
  const std::map<std::string, FieldSetter> envelope = {
      {"min_accel_mps2", number(c.min_accel_mps2)},
      {"max_accel_mps2", number(c.max_accel_mps2)},
      {"jerk_limit_mps3", number(c.jerk_limit_mps3)}};
  const std::map<std::string, FieldSetter> emergency = {
      {"min_accel_floor_mps2", number(c.emergency_min_accel_floor_mps2)},
      {"jerk_limit_mps3", number(c.emergency_jerk_limit_mps3)}};
  const std::map<std::string, FieldSetter> standstill = {
      {"standstill_speed_mps", number(c.standstill_speed_mps)},
      {"stop_approach_speed_mps", number(c.stop_approach_speed_mps)},
      {"hold_accel_mps2", number(c.standstill_hold_accel_mps2)}};
  const std::map<std::string, FieldSetter> feedforward = {
      {"gain", number(c.feedforward_gain)},
      {"tau_s", number(c.feedforward_tau_s)}};
  const std::map<std::string, FieldSetter> approach = {{"jerk_mps3", number(c.approach_jerk_mps3)}};
  const std::map<std::string, FieldSetter> fuzzy = {
      {"enabled", [&](const YAML::Node& n) { c.adapt_gains = n.as<bool>(); }},
      {"rule_base", [&](const YAML::Node& n) { rule_base = n.as<std::string>(); }}};

  const std::map<std::string, FieldSetter> sections = {
      {"pid", [&](const YAML::Node& n) { apply(n, "pid.", pid, source_name, lines); }},
      {"envelope",
       [&](const YAML::Node& n) { apply(n, "envelope.", envelope, source_name, lines); }},
      {"emergency",
       [&](const YAML::Node& n) { apply(n, "emergency.", emergency, source_name, lines); }},
      {"standstill",
       [&](const YAML::Node& n) { apply(n, "standstill.", standstill, source_name, lines); }},
      {"feedforward",
       [&](const YAML::Node& n) { apply(n, "feedforward.", feedforward, source_name, lines); }},
      {"approach",
       [&](const YAML::Node& n) { apply(n, "approach.", approach, source_name, lines); }},
      {"fuzzy", [&](const YAML::Node& n) { apply(n, "fuzzy.", fuzzy, source_name, lines); }}};
  if (!root.IsNull()) apply(root, "", sections, source_name, lines);

  if (auto err = c.validate(); !err.empty()) {
    const auto field = kFieldToKey.find(err.substr(0, err.find(' ')));
    if (field == kFieldToKey.end()) throw LoadError(source_name, 0, err);
    const auto line = lines.find(field->second);
    throw LoadError(source_name, line == lines.end() ? 0 : line->second,
                    field->second + ": " + err);
  }
  if (c.adapt_gains) {
    if (rule_base.empty())
      throw LoadError(source_name, lines.count("fuzzy") ? lines["fuzzy"] : 0,
                      "fuzzy.rule_base is required when fuzzy.enabled is true");
    const std::filesystem::path p(rule_base);
    setup.rule_base_path =
        p.is_absolute() ? p.string() : (std::filesystem::path(base_dir) / p).string();
  }
  return setup;
}

SpeedControllerSetup load_speed_setup(const std::string& yaml_path) {
  constexpr std::size_t kMaxBytes = 1u << 20;  // a controller config is a few hundred bytes
  std::ifstream in(yaml_path, std::ios::binary);
  if (!in) throw LoadError(yaml_path, 0, "cannot open speed controller config");
  std::string text(kMaxBytes + 1, '\0');  // at most one byte past the bound (/dev/zero never ends)
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxBytes) throw LoadError(yaml_path, 0, "file larger than 1 MiB");
  const auto dir = std::filesystem::path(yaml_path).parent_path().string();
  return parse_speed_setup(text, yaml_path, dir);
}

SpeedController make_speed_controller(const std::string& yaml_path) {
  SpeedControllerSetup s = load_speed_setup(yaml_path);
  if (!s.config.adapt_gains) return SpeedController(s.config);
  return SpeedController(s.config, FuzzyGainScheduler::load(s.rule_base_path));
}

SpeedController make_fixed_gain_controller(const std::string& yaml_path) {
  SpeedControllerSetup s = load_speed_setup(yaml_path);
  s.config.adapt_gains = false;
  return SpeedController(s.config);
}

}  // namespace sp::ctl
