#include "controllers/fuzzy_gain_scheduler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "controllers/load_error.h"

namespace sp::ctl {
namespace {

const char* kRuleBase = "assets/controllers/speed_gain_rules.fll";

// A minimal valid rule base; line numbers below are 1-based lines of this text.
const std::string kMinimal = R"(Engine: minimal
InputVariable: speed_error_mps
  range: -6 6
  lock-range: true
  term: N Ramp 0 -1
  term: P Ramp 0 1
InputVariable: error_rate_mps2
  range: -4 4
  lock-range: true
  term: Z Triangle -1 0 1
OutputVariable: kp_scale
  range: 0.5 2
  defuzzifier: WeightedAverage TakagiSugeno
  default: 1
  term: H Constant 2
OutputVariable: ki_scale
  range: 0.1 3
  defuzzifier: WeightedAverage TakagiSugeno
  default: 1
  term: H Constant 3
OutputVariable: kd_scale
  range: 0.1 3
  defuzzifier: WeightedAverage TakagiSugeno
  default: 1
  term: H Constant 1.5
RuleBlock: rules
  conjunction: AlgebraicProduct
  implication: none
  activation: General
  rule: if speed_error_mps is P then kp_scale is H and ki_scale is H and kd_scale is H
)";

std::string replace_line(std::string text, int line, const std::string& with) {
  std::size_t begin = 0;
  for (int l = 1; l < line; ++l) begin = text.find('\n', begin) + 1;
  const std::size_t end = text.find('\n', begin);
  return text.replace(begin, end - begin, with);
}

/// Loads `text`, expecting a LoadError; returns its message.
std::string load_error(const std::string& text) {
  try {
    FuzzyGainScheduler::from_string(text, "rules.fll");
  } catch (const LoadError& e) {
    return e.what();
  }
  ADD_FAILURE() << "rule base was accepted";
  return {};
}

TEST(FuzzyGainScheduler, LoadsTheShippedRuleBase) {
  FuzzyGainScheduler s = FuzzyGainScheduler::load(kRuleBase);
  EXPECT_EQ(s.rule_count(), 15u);
  // On target and steady: only "ZE and Z" fires -> strong integral action.
  const GainScale steady = s.evaluate(0.0, 0.0);
  EXPECT_NEAR(steady.kp, 1.0, 1e-9);
  EXPECT_NEAR(steady.ki, 10.0, 1e-9);
  // Far below the target: integral quiet, nominal kp.
  const GainScale far = s.evaluate(4.0, 0.0);
  EXPECT_NEAR(far.kp, 1.0, 1e-9);
  EXPECT_NEAR(far.ki, 0.1, 1e-9);
  // Closing in fast: more damping, integral quiet.
  const GainScale closing = s.evaluate(0.5, -2.0);
  EXPECT_NEAR(closing.kd, 1.5, 1e-9);
  EXPECT_NEAR(closing.ki, 0.1, 1e-9);
}

TEST(FuzzyGainScheduler, ScalesVarySmoothlyBetweenRules) {
  FuzzyGainScheduler s = FuzzyGainScheduler::load(kRuleBase);
  const double ki_near = s.evaluate(0.05, 0.0).ki, ki_mid = s.evaluate(0.25, 0.0).ki;
  EXPECT_GT(ki_near, ki_mid);
  EXPECT_GT(ki_mid, 1.0);
  EXPECT_LT(ki_near, 10.0);
}

TEST(FuzzyGainScheduler, NonFiniteInputsGiveTheFixedGains) {
  FuzzyGainScheduler s = FuzzyGainScheduler::load(kRuleBase);
  const GainScale g = s.evaluate(std::numeric_limits<double>::quiet_NaN(), 0.0);
  EXPECT_EQ(g.kp, 1.0);
  EXPECT_EQ(g.ki, 1.0);
  EXPECT_EQ(g.kd, 1.0);
}

TEST(FuzzyGainScheduler, CopiesAreIndependentEngines) {
  FuzzyGainScheduler a = FuzzyGainScheduler::from_string(kMinimal, "m");
  FuzzyGainScheduler b = a;
  EXPECT_NEAR(a.evaluate(1.0, 0.0).kp, 2.0, 1e-9);
  EXPECT_NEAR(b.evaluate(-1.0, 0.0).kp, 1.0, 1e-9);  // no rule fires: default 1
  EXPECT_NEAR(a.evaluate(1.0, 0.0).kp, 2.0, 1e-9);
}

TEST(FuzzyGainScheduler, UnknownTermTypeNamesFileLineAndType) {
  const std::string msg = load_error(replace_line(kMinimal, 10, "  term: Z Triangel -1 0 1"));
  EXPECT_NE(msg.find("rules.fll:10:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Triangel"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("[line:"), std::string::npos) << "fuzzylite's own source line leaked: " << msg;
}

// Found by fuzz_controller_config: fuzzylite leaked the defuzzifier of a line with a bad
// parameter (LeakSanitizer); the loader refuses those lines itself, with their line.
TEST(FuzzyGainScheduler, BadDefuzzifierParameterNamesItsLine) {
  std::string msg = load_error(replace_line(kMinimal, 13, "  defuzzifier: WeightedAverage TakaSugeno"));
  EXPECT_NE(msg.find("rules.fll:13: defuzzifier WeightedAverage: type must be"), std::string::npos) << msg;
  msg = load_error(replace_line(kMinimal, 13, "  defuzzifier: Centroid 1e3"));
  EXPECT_NE(msg.find("rules.fll:13: defuzzifier Centroid: resolution must be a whole number"), std::string::npos) << msg;
  msg = load_error(replace_line(kMinimal, 13, "  defuzzifier: WeightedAverage TakagiSugeno extra"));
  EXPECT_NE(msg.find("rules.fll:13: defuzzifier WeightedAverage: unexpected 'extra'"), std::string::npos) << msg;
}

TEST(FuzzyGainScheduler, FuzzFindingAFunctionTermThatDoesNotParseIsRefusedWithItsLine) {
  // fuzz_controller_config (21 Dec 2026): a Function term whose formula is three numbers; the
  // refusal stands (fuzzylite's own leak on that path is suppressed in tests/fuzz/lsan.supp).
  const std::string msg = load_error(replace_line(kMinimal, 5, "  term: N Function 0.000 0.500 2.000"));
  EXPECT_NE(msg.find("rules.fll:5:"), std::string::npos) << msg;
}

TEST(FuzzyGainScheduler, BadNumberAndUnknownKeyNameTheirLines) {
  EXPECT_NE(load_error(replace_line(kMinimal, 5, "  term: N Ramp 0 minus1")).find("rules.fll:5:"),
            std::string::npos);
  const std::string msg = load_error(replace_line(kMinimal, 12, "  rang: 0.5 2"));
  EXPECT_NE(msg.find("rules.fll:12:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("rang"), std::string::npos) << msg;
}

TEST(FuzzyGainScheduler, RuleThatDoesNotParseIsRefusedNotSkipped) {
  const std::string msg = load_error(replace_line(
      kMinimal, 30,
      "  rule: if speed_error_mps is Q then kp_scale is H and ki_scale is H and kd_scale is H"));
  EXPECT_NE(msg.find("rules.fll:30:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("rule"), std::string::npos) << msg;
}

TEST(FuzzyGainScheduler, MissingInterfaceVariableIsNamed) {
  std::string text = kMinimal;
  text.replace(text.find("OutputVariable: kd_scale"), 24, "OutputVariable: kd_gain_");
  const std::string msg = load_error(text);
  EXPECT_NE(msg.find("rules.fll"), std::string::npos) << msg;
  EXPECT_NE(msg.find("kd_scale"), std::string::npos) << msg;
}

TEST(FuzzyGainScheduler, NonPositiveScaleRangeNamesTheRangeLine) {
  const std::string msg = load_error(replace_line(kMinimal, 12, "  range: 0 2"));
  EXPECT_NE(msg.find("rules.fll:12:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("kp_scale"), std::string::npos) << msg;
}

TEST(FuzzyGainScheduler, MalformedFileOnDiskIsReportedWithItsPath) {
  const auto path = std::filesystem::temp_directory_path() / "sp_ctl_malformed_rules.fll";
  std::ofstream(path) << replace_line(kMinimal, 15, "  term: H Constant two");
  try {
    FuzzyGainScheduler::load(path.string());
    FAIL() << "malformed file accepted";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(e.line(), 15);
    EXPECT_NE(std::string(e.what()).find(path.string() + ":15:"), std::string::npos);
  }
  std::filesystem::remove(path);
  EXPECT_THROW(FuzzyGainScheduler::load("assets/controllers/no_such_file.fll"), LoadError);
}

}  // namespace
}  // namespace sp::ctl
