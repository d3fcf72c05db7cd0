// The behavior-tree nodes of the control loop: thin wrappers over ControlLoop's stages, so the
// tree (assets/trees/demo.xml) decides the order and who drives, and the logic stays in the
// libraries. Ports publish each stage's main output on the blackboard for the HUD and Groot2.
//
//   Conditions: BusHealthy, CameraHealthy, CameraFrameReady,
//               SystemEngaged (Engaged or Overriding), MinimalRiskActive (SoftDisabling or
//               MinimalRiskStop)
//   Actions:    SenseVehicle, RunSpeedNet(out target_speed_mps), RunLateralNet(out curvature_1pm),
//               HoldNetOutputs, Supervise(out state), SpeedControl(out accel_mps2),
//               LateralControl(out curvature_1pm), RequestTakeover, OperatorDrives (controllers
//               released, no axis enabled), Actuate
// Every action answers SUCCESS (a stage never fails the tick: bad values are faults the
// supervisor sees); conditions answer SUCCESS or FAILURE.
#pragma once

#include "bt/factory.h"

namespace sp::rt {

class ControlLoop;

/// Registers every node above with `loop` as their target (loop must outlive the trees).
void register_loop_nodes(bt::BehaviorTreeFactory& factory, ControlLoop& loop);

/// Registers the same node IDs and ports with no-op bodies: what `tree check` and the
/// TreeNodesModel need without building a loop.
void register_loop_node_models(bt::BehaviorTreeFactory& factory);

}  // namespace sp::rt
