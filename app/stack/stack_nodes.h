// The behavior-tree nodes of the driving stack: thin wrappers over DrivingStack's stages, so the
// tree (assets/trees/demo.xml) decides the order and the branches, and the logic stays in the
// libraries. Ports publish each stage's main output on the blackboard for the HUD and Groot2.
//
//   Conditions: BusHealthy, CameraHealthy, CameraFrameReady, SystemInControl, OperatorOverride
//   Actions:    SenseVehicle, RunSpeedNet(out target_speed_mps), RunLateralNet(out curvature_1pm),
//               HoldNetOutputs, Supervise(out state), SpeedControl(out accel_mps2),
//               LateralControl(out curvature_1pm), OperatorDrives, Actuate
// Every action answers SUCCESS (a stage never fails the tick: bad values are faults the
// supervisor sees); conditions answer SUCCESS or FAILURE.
#pragma once

#include "bt/factory.h"

namespace sp::app {

class DrivingStack;

/// Registers every node above with `stack` as their target (stack must outlive the trees).
void register_stack_nodes(bt::BehaviorTreeFactory& factory, DrivingStack& stack);

/// Registers the same node IDs and ports with no-op bodies: what `tree check` and the
/// TreeNodesModel need without building a stack.
void register_stack_node_models(bt::BehaviorTreeFactory& factory);

}  // namespace sp::app
