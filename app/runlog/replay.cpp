#include "app/runlog/replay.h"

#include <cstdio>
#include <memory>

#include "runtime/control_core.h"
#include "controllers/speed_config_io.h"

namespace sp::runlog {

namespace {

std::string fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

struct Comparer {
  const LoggedTick& logged;
  std::vector<ReplayDifference> diffs;
  void num(const char* field, double want, double got) {
    if (!same(want, got)) diffs.push_back({logged.inputs.tick, logged.line, field, fmt(want), fmt(got)});
  }
  void text(const char* field, const std::string& want, const std::string& got) {
    if (want != got) diffs.push_back({logged.inputs.tick, logged.line, field, want, got});
  }
};

std::string events_text(const sup::SupervisorDecision& d) {
  std::string s;
  for (const sup::Event& e : d.events) s += std::string(sup::event_kind_name(e.kind)) + "(" + e.detail + ");";
  return s;
}

}  // namespace

ReplayReport replay(const RunLog& log, const rt::LoopConfig& config, std::size_t max_reported) {
  const auto fresh_core = [&] {
    return std::make_unique<rt::ControlCore>(config.supervisor, ctl::make_speed_controller(log.header.controller_file),
                                             config.curvature);
  };
  std::unique_ptr<rt::ControlCore> core = fresh_core();
  ReplayReport report;
  for (const LoggedTick& t : log.ticks) {
    if (t.inputs.tick == 0 && report.ticks > 0) core = fresh_core();  // a new episode (endurance: one per lap)
    const rt::TickOutputs& got = core->step(t.inputs);
    const rt::TickOutputs& want = t.outputs;
    Comparer c{t, {}};
    c.text("state", std::string(sup::state_name(want.decision.state)), std::string(sup::state_name(got.decision.state)));
    c.num("target_speed_mps", want.decision.target_speed_mps, got.decision.target_speed_mps);
    c.num("target_curvature_1pm", want.decision.target_curvature_1pm, got.decision.target_curvature_1pm);
    c.text("lateral_source", sup::lateral_source_name(want.decision.lateral_source),
           sup::lateral_source_name(got.decision.lateral_source));
    c.num("cap_mps", want.decision.caps.effective_mps, got.decision.caps.effective_mps);
    c.num("accel_min_mps2", want.decision.accel.min_mps2, got.decision.accel.min_mps2);
    c.num("accel_max_mps2", want.decision.accel.max_mps2, got.decision.accel.max_mps2);
    c.text("forced_accel", want.decision.forced_accel_mps2 ? fmt(*want.decision.forced_accel_mps2) : "none",
           got.decision.forced_accel_mps2 ? fmt(*got.decision.forced_accel_mps2) : "none");
    c.text("events", events_text(want.decision), events_text(got.decision));
    c.num("proposed.accel_mps2", want.proposed.accel_mps2, got.proposed.accel_mps2);
    c.num("proposed.curvature_1pm", want.proposed.curvature_1pm, got.proposed.curvature_1pm);
    c.num("gated.accel_mps2", want.gated.accel_mps2, got.gated.accel_mps2);
    c.num("gated.curvature_1pm", want.gated.curvature_1pm, got.gated.curvature_1pm);
    c.text("enabled", std::string(want.accel_enabled ? "A" : "-") + (want.steer_enabled ? "S" : "-"),
           std::string(got.accel_enabled ? "A" : "-") + (got.steer_enabled ? "S" : "-"));
    ++report.ticks;
    if (c.diffs.empty()) continue;
    ++report.differing_ticks;
    for (auto& d : c.diffs) {
      if (report.first.size() < max_reported) report.first.push_back(std::move(d));
    }
  }
  return report;
}

}  // namespace sp::runlog
