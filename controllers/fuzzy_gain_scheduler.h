// Fuzzy gain scheduler: a fuzzylite inference system that maps (speed error, error rate) to
// multiplicative scales on the PID gains. The rule base is data (FLL file, see
// assets/controllers/speed_gain_rules.fll and docs/controllers.md).
//
// Contract:
//  - load()/from_string() throw LoadError naming the file, the 1-based line and the reason for
//    any malformed line (unknown key, unknown term type, bad number, rule that does not parse),
//    and for a rule base that lacks the interface below or whose scale ranges are not > 0.
//  - The interface: input variables `speed_error_mps`, `error_rate_mps2`; output variables
//    `kp_scale`, `ki_scale`, `kd_scale`. Inputs outside their range are clamped (lock-range).
//  - evaluate() is deterministic and total for finite inputs; a non-finite input or an output
//    the rules do not cover returns the unit scale {1,1,1} (the fixed-gain controller).
#pragma once

#include <memory>
#include <string>

#include "controllers/pid.h"

namespace fl {
class Engine;
}

namespace sp::ctl {

class FuzzyGainScheduler {
 public:
  static FuzzyGainScheduler load(const std::string& fll_path);
  /// `source_name` is used in error messages in place of a file name.
  static FuzzyGainScheduler from_string(const std::string& fll_text,
                                        const std::string& source_name);

  FuzzyGainScheduler(const FuzzyGainScheduler& other);
  FuzzyGainScheduler& operator=(const FuzzyGainScheduler& other);
  FuzzyGainScheduler(FuzzyGainScheduler&&) noexcept;
  FuzzyGainScheduler& operator=(FuzzyGainScheduler&&) noexcept;
  ~FuzzyGainScheduler();

  /// error_mps = target - measured speed; error_rate_mps2 = its time derivative.
  [[nodiscard]] GainScale evaluate(double error_mps, double error_rate_mps2);

  [[nodiscard]] std::size_t rule_count() const;

 private:
  explicit FuzzyGainScheduler(std::unique_ptr<fl::Engine> engine);
  std::unique_ptr<fl::Engine> engine_;
};

}  // namespace sp::ctl
