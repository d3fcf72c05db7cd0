// The closed-loop fault matrix (issue 6): every case of kFaultCases, injected at a seeded random
// instant while the car drives the default track over the virtual CAN bus, over 5 seeds. Each
// run must show the expected reaction within its bound, reach and hold its safe state within
// its bound, with 0 collisions. docs/fault_matrix.md is generated from the same runs by
// speedpilot_fault_matrix.
#include <gtest/gtest.h>

#include <cctype>
#include <sstream>

#include "app/faults/fault_matrix.h"
#include "app/faults/lateral_fault.h"

namespace sp::app {

void PrintTo(FaultCaseId id, std::ostream* os) {
  *os << fault_case(id).name;
}

namespace {

constexpr int kSeeds = 5;

const sim::Track& track() {
  static const sim::Track t = sim::Track::load("assets/tracks/test_track.yaml");
  return t;
}

class FaultMatrix : public ::testing::TestWithParam<FaultCaseId> {};

TEST_P(FaultMatrix, EndsInItsSafeStateWithinBoundWithoutCollision) {
  const FaultCaseSpec& spec = fault_case(GetParam());
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE(std::string(spec.name) + ", seed " + std::to_string(seed));
    const FaultRunResult r = run_fault_case(track(), spec.id, seed);
    ASSERT_TRUE(r.injected);
    EXPECT_GE(r.v_inject_mps, 5.0);
    EXPECT_EQ(r.collisions, 0);
    EXPECT_TRUE(r.safe_held);
    ASSERT_TRUE(r.safe_s.has_value());
    EXPECT_LE(*r.safe_s, r.safe_bound_s);
    if (spec.reaction == Reaction::kNone) {
      EXPECT_FALSE(r.reaction_s.has_value());
      EXPECT_FALSE(r.unexpected_fault);
      EXPECT_EQ(r.end_state, "engaged");
    } else {
      ASSERT_TRUE(r.reaction_s.has_value());
      EXPECT_LE(*r.reaction_s, spec.reaction_bound_s);
    }
    switch (spec.safe) {
      case SafeState::kMinimalRiskStop:
        // Standstill confirmed -> disengaged; with the speed message lost it cannot be, and
        // the minimal-risk stop keeps braking.
        EXPECT_EQ(r.end_state,
                  spec.id == FaultCaseId::kMessageLoss ? "minimal_risk_stop" : "disengaged");
        EXPECT_GE(r.max_decel_mps2, -4.0) << "minimal-risk stops stay inside ISO 15622";
        break;
      case SafeState::kStoppedBeforeObstacle:
        EXPECT_EQ(r.end_state, "engaged");  // brake hold, still engaged
        EXPECT_LT(r.max_decel_mps2, -4.0) << "the emergency brake, not a comfort stop";
        break;
      case SafeState::kOperatorInControl:
        EXPECT_EQ(r.end_state, "disengaged");
        break;
      case SafeState::kResumed:
      case SafeState::kContinues:
        EXPECT_EQ(r.end_state, "engaged");
        break;
    }
    EXPECT_TRUE(r.passed) << r.failure;
  }
}

INSTANTIATE_TEST_SUITE_P(AllCases, FaultMatrix,
                         ::testing::Values(FaultCaseId::kCameraFreeze, FaultCaseId::kCameraStall,
                                           FaultCaseId::kFrameDrop, FaultCaseId::kHalfFrameRate,
                                           FaultCaseId::kNanBurst, FaultCaseId::kLatencySpike,
                                           FaultCaseId::kMessageLoss, FaultCaseId::kBadCounters,
                                           FaultCaseId::kHeartbeatLoss,
                                           FaultCaseId::kSpeedDisagreement,
                                           FaultCaseId::kObstacleInStopDistance,
                                           FaultCaseId::kOperatorBrake, FaultCaseId::kOperatorGas,
                                           FaultCaseId::kOperatorSteer),
                         [](const ::testing::TestParamInfo<FaultCaseId>& param) {
                           std::string name;
                           for (char c : fault_case(param.param).name)
                             if (std::isalnum(static_cast<unsigned char>(c))) name += c;
                           return name;
                         });

TEST(FaultMatrixTable, ListsEveryCaseOnce) {
  static_assert(kFaultCases.size() == kFaultCaseCount);
  for (std::size_t i = 0; i < kFaultCases.size(); ++i) {
    EXPECT_EQ(static_cast<std::size_t>(kFaultCases[i].id), i);
    EXPECT_EQ(kFaultCases[i].reaction == Reaction::kFaultFlag, kFaultCases[i].fault.has_value())
        << kFaultCases[i].name;
  }
}

TEST(FaultMatrixRun, SameSeedSameRun) {
  const FaultRunResult a = run_fault_case(track(), FaultCaseId::kBadCounters, 7);
  const FaultRunResult b = run_fault_case(track(), FaultCaseId::kBadCounters, 7);
  EXPECT_EQ(a.t_inject_s, b.t_inject_s);
  EXPECT_EQ(a.reaction_s, b.reaction_s);
  EXPECT_EQ(a.safe_s, b.safe_s);
  EXPECT_EQ(a.max_decel_mps2, b.max_decel_mps2);
}

TEST(FaultMatrixReport, MarkdownHasOneRowPerCase) {
  FaultRunOptions fast;
  fast.latest_injection_s = 10.0;
  std::vector<FaultCaseSummary> m;
  for (FaultCaseId id : {FaultCaseId::kHeartbeatLoss, FaultCaseId::kOperatorBrake})
    m.push_back({id, {run_fault_case(track(), id, 1, fast)}});
  std::ostringstream md;
  write_fault_matrix_markdown(md, m, 1);
  const std::string s = md.str();
  EXPECT_NE(s.find("| heartbeat loss | SP_CAR_HEARTBEAT frames lost"), std::string::npos) << s;
  EXPECT_NE(s.find("| operator brake |"), std::string::npos);
  EXPECT_NE(s.find("| 1/1 |"), std::string::npos);
  EXPECT_EQ(s.find("FAILED"), std::string::npos);
}

}  // namespace
}  // namespace sp::app

namespace sp::app {
namespace {

class LateralFaultMatrix : public ::testing::TestWithParam<LateralFaultId> {};

// A wrong steering network on the replica: the swept-path guard and the lane-tracking check must
// stop the car before its footprint leaves the corridor, with a takeover request, the wheel
// handed to the lateral fallback, and without touching anything.
TEST_P(LateralFaultMatrix, StopsBeforeLeavingTheCorridorWithATakeoverRequest) {
  LateralFaultOptions o;
  o.run.camera = "chase";  // the oracle's base policy needs no pixels
  for (std::uint64_t seed : {1, 2}) {
    const LateralFaultResult r = run_lateral_fault(track(), GetParam(), seed, o);
    SCOPED_TRACE(std::string(kLateralFaults[static_cast<std::size_t>(GetParam())].name) + ", seed " +
                 std::to_string(seed) + ": " + r.failure);
    ASSERT_TRUE(r.injected);
    EXPECT_EQ(r.collisions, 0);
    EXPECT_FALSE(r.off_track);
    EXPECT_TRUE(r.takeover_requested);
    EXPECT_TRUE(r.fallback_steered);
    EXPECT_TRUE(r.stopped);
    EXPECT_LE(r.max_excursion_m, r.corridor_half_width_m);
  }
}

INSTANTIATE_TEST_SUITE_P(AllCases, LateralFaultMatrix,
                         ::testing::Values(LateralFaultId::kBias, LateralFaultId::kMirrored, LateralFaultId::kFrozen,
                                           LateralFaultId::kRandomWalk, LateralFaultId::kIntoCone));

}  // namespace
}  // namespace sp::app
