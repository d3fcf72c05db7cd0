#include "app/faults/run_trace.h"

#include <cstdio>
#include <ostream>
#include <string>

namespace sp::app {
namespace {

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

void write_run_trace_header(std::ostream& out) {
  out << "t_s,injected,arc_m,lateral_m,heading_err_rad,speed_mps,state,curvature_1pm,lateral_source,"
         "tracking_offset_m,sustained_offset_m,conflict,conflict_s_m,horizon_m,corridor_end_m,checked_corridor_obstacles,"
         "cap_mps,cap_binding,faults,net_curvature_1pm,fallback_curvature_1pm\n";
}

void write_run_trace_row(std::ostream& out, const rt::SimRun& run, bool injected) {
  const sim::GroundTruth g = run.session().ground_truth();
  const sup::SupervisorDecision& d = run.loop().outputs().decision;
  const sup::SupervisorInput& in = run.loop().inputs().supervisor;
  out << fixed(g.t_s, 2) << ',' << injected << ',' << fixed(g.ego_s_m, 2) << ',' << fixed(g.lateral_m, 3) << ','
      << fixed(g.heading_error_rad, 3) << ',' << fixed(g.ego.speed_mps, 2) << ',' << sup::state_name(d.state) << ','
      << fixed(d.target_curvature_1pm, 4) << ',' << sup::lateral_source_name(d.lateral_source) << ','
      << fixed(d.tracking_offset_m, 3) << ',' << fixed(d.sustained_offset_m, 3) << ','
      << sup::path_conflict_name(d.path.conflict) << ','
      << fixed(d.path.conflict_s_m, 2) << ',' << fixed(d.path.horizon_m, 2) << ',' << fixed(d.path.corridor_end_m, 2)
      << ',' << d.path.corridor_checked << d.path.obstacles_checked << ',' << fixed(d.caps.effective_mps, 2) << ','
      << sup::cap_source_name(d.caps.binding) << ',' << d.faults.names() << ','
      << fixed(in.nets.curvature_1pm, 4) << ',' << fixed(in.fallback_curvature_1pm, 4) << '\n';
}

}  // namespace sp::app
