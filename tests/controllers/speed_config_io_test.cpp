#include "controllers/speed_config_io.h"

#include <gtest/gtest.h>

#include "controllers/load_error.h"

namespace sp::ctl {
namespace {

const char* kShipped = "assets/controllers/speed_controller.yaml";

int error_line(const std::string& yaml, std::string* message = nullptr) {
  try {
    parse_speed_setup(yaml, "speed.yaml", ".");
  } catch (const LoadError& e) {
    if (message) *message = e.what();
    return e.line();
  }
  ADD_FAILURE() << "config accepted";
  return -1;
}

TEST(SpeedConfigIo, ShippedConfigLoadsWithTheIsoEnvelopeAndItsRuleBase) {
  const SpeedControllerSetup s = load_speed_setup(kShipped);
  EXPECT_EQ(s.config.validate(), "");
  EXPECT_DOUBLE_EQ(s.config.min_accel_mps2, -3.5);
  EXPECT_DOUBLE_EQ(s.config.max_accel_mps2, 2.0);
  EXPECT_DOUBLE_EQ(s.config.jerk_limit_mps3, 2.5);
  EXPECT_DOUBLE_EQ(s.config.approach_jerk_mps3, 1.0);
  EXPECT_TRUE(s.config.adapt_gains);
  EXPECT_EQ(s.rule_base_path, "assets/controllers/speed_gain_rules.fll");
  EXPECT_TRUE(make_speed_controller(kShipped).adaptive());
  EXPECT_FALSE(make_fixed_gain_controller(kShipped).adaptive());
}

TEST(SpeedConfigIo, EmptyDocumentGivesTheStructDefaults) {
  const SpeedControllerSetup s = parse_speed_setup("fuzzy:\n  enabled: false\n", "x", ".");
  EXPECT_DOUBLE_EQ(s.config.gains.kp, PidGains{}.kp);
  EXPECT_FALSE(s.config.adapt_gains);
  EXPECT_TRUE(s.rule_base_path.empty());
}

TEST(SpeedConfigIo, UnknownKeyWrongTypeAndInvalidValueNameTheirLine) {
  std::string msg;
  EXPECT_EQ(error_line("pid:\n  kp: 1.0\n  kq: 2.0\n", &msg), 3);
  EXPECT_NE(msg.find("speed.yaml:3:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("pid.kq"), std::string::npos) << msg;

  EXPECT_EQ(error_line("pid:\n  kp: fast\n", &msg), 2);
  EXPECT_NE(msg.find("pid.kp"), std::string::npos) << msg;

  EXPECT_EQ(error_line("envelope:\n  max_accel_mps2: 2.0\n  min_accel_mps2: 1.0\n", &msg), 3);
  EXPECT_NE(msg.find("envelope.min_accel_mps2"), std::string::npos) << msg;

  EXPECT_EQ(error_line("pid:\n  anti_windup: clamp\n", &msg), 2);
  EXPECT_NE(msg.find("anti_windup"), std::string::npos) << msg;

  // An approach bound steeper than the jerk limit could not be followed.
  EXPECT_EQ(error_line("envelope:\n  jerk_limit_mps3: 2.0\napproach:\n  jerk_mps3: 3.0\n", &msg), 4);
  EXPECT_NE(msg.find("approach.jerk_mps3"), std::string::npos) << msg;
}

TEST(SpeedConfigIo, FuzzFindingAComplexKeyIsRefusedWithItsLine) {
  // fuzz_controller_config (21 Dec 2026): "? kd: 0.3" makes a mapping the key; reading it as a
  // name threw yaml-cpp's TypedBadConversion past the loader (std::terminate).
  std::string msg;
  EXPECT_EQ(error_line("pid:\n  kp: 1.3\n? kd: 0.3\n", &msg), 3);
  EXPECT_NE(msg.find("not a plain name"), std::string::npos) << msg;
  EXPECT_EQ(error_line("pid:\n  ? [kp, ki]\n  : 1.0\n", &msg), 2);
  EXPECT_NE(msg.find("'pid.' has a key that is not a plain name"), std::string::npos) << msg;
}

TEST(SpeedConfigIo, AdaptationWithoutARuleBaseIsRefused) {
  std::string msg;
  EXPECT_EQ(error_line("fuzzy:\n  enabled: true\n", &msg), 1);
  EXPECT_NE(msg.find("rule_base"), std::string::npos) << msg;
}

TEST(SpeedConfigIo, MissingFileNamesThePath) {
  try {
    load_speed_setup("assets/controllers/absent.yaml");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.file(), "assets/controllers/absent.yaml");
  }
}

}  // namespace
}  // namespace sp::ctl
