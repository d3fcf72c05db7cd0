#include "controllers/fuzzy_gain_scheduler.h"

#include <fl/Headers.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "controllers/load_error.h"

namespace sp::ctl {
namespace {

constexpr const char* kInputError = "speed_error_mps";
constexpr const char* kInputRate = "error_rate_mps2";
constexpr const char* kOutputs[] = {"kp_scale", "ki_scale", "kd_scale"};

constexpr std::size_t kMaxFllBytes = 1u << 20;  // 1 MiB
constexpr std::size_t kMaxFllLines = 20000;

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string join(const std::vector<std::string>& lines, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count; ++i) out += lines[i] + "\n";
  return out;
}

/// fuzzylite appends "{at ::fn() [line:N]}" pointing into its own sources; drop it so the only
/// line number in our message is the one in the user's file.
std::string clean_fl_message(std::string msg) {
  if (const auto at = msg.find("{at "); at != std::string::npos) msg.erase(at);
  while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
  return msg;
}

std::unique_ptr<fl::Engine> import(const std::string& text) {
  return std::unique_ptr<fl::Engine>(fl::FllImporter().fromString(text));
}

/// FllImporter reports what is wrong but not where. Every FLL line is parsed on its own, so a
/// prefix of the file fails to import exactly when it holds the offending line: the shortest
/// failing prefix, found by bisection (log2(lines) imports, not one per line), ends at it.
int locate_failing_line(const std::vector<std::string>& lines) {
  auto fails = [&](std::size_t n) {
    try {
      import(join(lines, n));
      return false;
    } catch (const std::exception&) {
      return true;
    }
  };
  if (lines.empty() || !fails(lines.size())) return 0;
  std::size_t lo = 0, hi = lines.size();  // prefix lo imports (0: empty), prefix hi fails
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    (fails(mid) ? hi : lo) = mid;
  }
  return static_cast<int>(hi);
}

/// 1-based line of the first line whose trimmed text starts with `prefix` at or after `from`.
int find_line(const std::vector<std::string>& lines, const std::string& prefix, int from = 1) {
  for (std::size_t i = static_cast<std::size_t>(std::max(from, 1)) - 1; i < lines.size(); ++i) {
    const auto first = lines[i].find_first_not_of(" \t");
    if (first != std::string::npos && lines[i].compare(first, prefix.size(), prefix) == 0)
      return static_cast<int>(i + 1);
  }
  return 0;
}

/// fuzzylite 6.0's FllImporter constructs the defuzzifier of a `defuzzifier:` line before it
/// reads the parameter, and leaks it when the parameter is bad (found by fuzz_controller_config).
/// Those lines are checked here first, the way the importer reads them (space-separated).
void check_defuzzifier_lines(const std::vector<std::string>& lines, const std::string& source) {
  static const std::set<std::string> weighted{"WeightedAverage", "WeightedSum"};
  static const std::set<std::string> integral{"Centroid", "Bisector", "SmallestOfMaximum", "LargestOfMaximum",
                                              "MeanOfMaximum"};
  static const std::set<std::string> weighted_types{"Automatic", "TakagiSugeno", "Tsukamoto"};
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::istringstream words(lines[i]);
    std::string key, name, parameter, extra;
    words >> key;
    if (key != "defuzzifier:") continue;
    words >> name >> parameter >> extra;
    const int line = static_cast<int>(i + 1);
    if (name.empty() || name == "none") continue;  // the importer's own message is fine
    if (parameter.empty()) continue;
    if (weighted.count(name) != 0 && weighted_types.count(parameter) == 0)
      throw LoadError(source, line, "defuzzifier " + name + ": type must be Automatic, TakagiSugeno or Tsukamoto");
    if (integral.count(name) != 0 &&
        (parameter.size() > 9 || !std::all_of(parameter.begin(), parameter.end(), [](unsigned char c) { return std::isdigit(c); })))
      throw LoadError(source, line, "defuzzifier " + name + ": resolution must be a whole number (at most 9 digits)");
    if (!extra.empty()) throw LoadError(source, line, "defuzzifier " + name + ": unexpected '" + extra.substr(0, 40) + "'");
  }
}

void check_rules(const fl::Engine& engine, const std::vector<std::string>& lines,
                 const std::string& source) {
  // fuzzylite logs and skips a rule that does not parse; we refuse the file instead.
  int cursor = 1;
  for (const fl::RuleBlock* block : engine.ruleBlocks()) {
    cursor = std::max(cursor, find_line(lines, "RuleBlock:", cursor));
    for (const fl::Rule* rule : block->rules()) {
      const int line = find_line(lines, "rule:", cursor);
      cursor = line + 1;
      if (rule->isLoaded()) continue;
      std::string reason = "rule does not parse";
      try {
        std::unique_ptr<fl::Rule>(fl::Rule::parse(rule->getText(), &engine));
      } catch (const std::exception& ex) {
        reason = "rule '" + rule->getText() + "': " + clean_fl_message(ex.what());
      }
      throw LoadError(source, line, reason);
    }
  }
  if (engine.numberOfRuleBlocks() == 0 || engine.getRuleBlock(0)->numberOfRules() == 0)
    throw LoadError(source, 0, "no rules (expected a RuleBlock with at least one rule)");
}

void check_interface(const fl::Engine& engine, const std::vector<std::string>& lines,
                     const std::string& source) {
  for (const char* name : {kInputError, kInputRate})
    if (!engine.hasInputVariable(name))
      throw LoadError(source, 0, std::string("missing InputVariable '") + name + "'");
  for (const char* name : kOutputs) {
    if (!engine.hasOutputVariable(name))
      throw LoadError(source, 0, std::string("missing OutputVariable '") + name + "'");
    const fl::OutputVariable* out = engine.getOutputVariable(name);
    if (!(out->getMinimum() > 0) || !(out->getMaximum() >= out->getMinimum())) {
      const int header = find_line(lines, std::string("OutputVariable: ") + name);
      throw LoadError(source, find_line(lines, "range:", header),
                      std::string(name) + " range must satisfy 0 < min <= max (gain scales)");
    }
  }
  std::string status;
  if (!engine.isReady(&status)) throw LoadError(source, 0, "engine not ready: " + status);
}

}  // namespace

FuzzyGainScheduler FuzzyGainScheduler::load(const std::string& fll_path) {
  std::ifstream in(fll_path, std::ios::binary);
  if (!in) throw LoadError(fll_path, 0, "cannot open rule base file");
  // Read at most one byte past the bound (a device such as /dev/zero never ends).
  std::string text(kMaxFllBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return from_string(text, fll_path);
}

FuzzyGainScheduler FuzzyGainScheduler::from_string(const std::string& fll_text,
                                                   const std::string& source_name) {
  fl::fuzzylite::setLogging(false);
  // Bounds before any parsing: a rule base is a few hundred lines.
  if (fll_text.size() > kMaxFllBytes)
    throw LoadError(source_name, 0, "file larger than " + std::to_string(kMaxFllBytes) + " bytes");
  const std::vector<std::string> lines = split_lines(fll_text);
  if (lines.size() > kMaxFllLines)
    throw LoadError(source_name, static_cast<int>(kMaxFllLines) + 1,
                    "more than " + std::to_string(kMaxFllLines) + " lines");
  check_defuzzifier_lines(lines, source_name);
  std::unique_ptr<fl::Engine> engine;
  try {
    engine = import(fll_text);
  } catch (const std::exception& ex) {
    throw LoadError(source_name, locate_failing_line(lines), clean_fl_message(ex.what()));
  }
  check_rules(*engine, lines, source_name);
  check_interface(*engine, lines, source_name);
  return FuzzyGainScheduler(std::move(engine));
}

FuzzyGainScheduler::FuzzyGainScheduler(std::unique_ptr<fl::Engine> engine)
    : engine_(std::move(engine)) {}
FuzzyGainScheduler::FuzzyGainScheduler(const FuzzyGainScheduler& other)
    : engine_(other.engine_->clone()) {}
FuzzyGainScheduler& FuzzyGainScheduler::operator=(const FuzzyGainScheduler& other) {
  if (this != &other) engine_.reset(other.engine_->clone());
  return *this;
}
FuzzyGainScheduler::FuzzyGainScheduler(FuzzyGainScheduler&&) noexcept = default;
FuzzyGainScheduler& FuzzyGainScheduler::operator=(FuzzyGainScheduler&&) noexcept = default;
FuzzyGainScheduler::~FuzzyGainScheduler() = default;

std::size_t FuzzyGainScheduler::rule_count() const {
  std::size_t n = 0;
  for (const fl::RuleBlock* block : engine_->ruleBlocks()) n += block->numberOfRules();
  return n;
}

GainScale FuzzyGainScheduler::evaluate(double error_mps, double error_rate_mps2) {
  if (!std::isfinite(error_mps) || !std::isfinite(error_rate_mps2)) return {};
  engine_->getInputVariable(kInputError)->setValue(error_mps);
  engine_->getInputVariable(kInputRate)->setValue(error_rate_mps2);
  engine_->process();
  auto read = [this](const char* name) {
    const double v = engine_->getOutputVariable(name)->getValue();
    return std::isfinite(v) ? v : 1.0;
  };
  return {read(kOutputs[0]), read(kOutputs[1]), read(kOutputs[2])};
}

}  // namespace sp::ctl
