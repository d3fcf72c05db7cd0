#include "supervisor/network_watchdog.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sp::sup {
namespace {

TEST(SupNetworkWatchdog, EachOutputProblemHasItsFlag) {
  const NetworkWatchdogLimits l;
  const double t = 10.0;
  const NetworkOutputs good{8.0, 9.95, 0.05, 9.95};
  EXPECT_FALSE(check_network_outputs(t, good, l).any());

  struct Case {
    NetworkOutputs out;
    Fault expected;
  };
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  const Case cases[] = {
      {{nan, 9.95, 0.05, 9.95}, Fault::kSpeedNetNonFinite},
      {{inf, 9.95, 0.05, 9.95}, Fault::kSpeedNetNonFinite},
      {{-1.0, 9.95, 0.05, 9.95}, Fault::kSpeedNetOutOfRange},
      {{30.0, 9.95, 0.05, 9.95}, Fault::kSpeedNetOutOfRange},
      {{8.0, 9.70, 0.05, 9.95}, Fault::kSpeedNetLate},
      {{8.0, 10.5, 0.05, 9.95}, Fault::kSpeedNetLate},  // from the future
      {{8.0, nan, 0.05, 9.95}, Fault::kSpeedNetLate},
      {{8.0, 9.95, nan, 9.95}, Fault::kLateralNetNonFinite},
      {{8.0, 9.95, 0.9, 9.95}, Fault::kLateralNetOutOfRange},
      {{8.0, 9.95, -0.9, 9.95}, Fault::kLateralNetOutOfRange},
      {{8.0, 9.95, 0.05, 9.0}, Fault::kLateralNetLate},
  };
  for (const Case& c : cases) {
    const FaultSet f = check_network_outputs(t, c.out, l);
    EXPECT_TRUE(f.test(c.expected)) << fault_name(c.expected);
    FaultSet only;
    only.set(c.expected);
    EXPECT_EQ(f, only) << "exactly one flag, got " << f.names();
  }
}

}  // namespace
}  // namespace sp::sup
