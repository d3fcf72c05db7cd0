<?xml version="1.0" encoding="UTF-8"?>
<!-- speedpilot demo tree: one control tick per physics step (100 Hz).
     Stages are thin nodes over the one control loop (runtime/loop_nodes.h); the supervisor has
     the last word on every command (Supervise before the controllers, Actuate gates).
     who_drives: the system drives while engaged (an operator override releases only the axis
     the operator holds); a fault's soft disable and minimal-risk stop keep the controllers on
     the supervisor's forced profile and request the takeover; otherwise the operator drives
     (controllers released bumplessly, no axis enabled). -->
<root BTCPP_format="4" main_tree_to_execute="ControlTick">
  <BehaviorTree ID="ControlTick">
    <Sequence name="control_tick">
      <SenseVehicle name="sense"/>
      <SubTree ID="HealthChecks" name="health"/>
      <SubTree ID="Networks" name="networks_tick" net_speed="{net_speed_mps}" net_curvature="{net_curvature_1pm}"/>
      <Supervise name="supervisor" state="{supervisor_state}"/>
      <Fallback name="who_drives">
        <Sequence name="system_drives">
          <SystemEngaged name="engaged"/>
          <SpeedControl name="speed_controller" accel_mps2="{accel_cmd_mps2}"/>
          <LateralControl name="curvature_limiter" curvature_1pm="{curvature_cmd_1pm}"/>
        </Sequence>
        <Sequence name="minimal_risk_stop">
          <MinimalRiskActive name="fault_stop"/>
          <RequestTakeover name="takeover_request"/>
          <SpeedControl name="forced_profile" accel_mps2="{accel_cmd_mps2}"/>
          <LateralControl name="hold_lane" curvature_1pm="{curvature_cmd_1pm}"/>
        </Sequence>
        <OperatorDrives name="operator_drives"/>
      </Fallback>
      <Actuate name="actuate"/>
    </Sequence>
  </BehaviorTree>

  <!-- Health checks inform the HUD; acting on them is the supervisor's job (its watchdogs see
       the same inputs), so a failed check does not stop the tick. -->
  <BehaviorTree ID="HealthChecks">
    <ForceSuccess name="report_only">
      <Sequence name="healthy">
        <BusHealthy name="bus"/>
        <CameraHealthy name="camera"/>
      </Sequence>
    </ForceSuccess>
  </BehaviorTree>

  <!-- The networks run on a new camera frame; between frames their last outputs are held with
       their stamps (the supervisor's network watchdog checks the age). -->
  <BehaviorTree ID="Networks">
    <Fallback name="networks">
      <Sequence name="camera_tick">
        <CameraFrameReady name="new_frame"/>
        <RunSpeedNet name="speed_net" target_speed_mps="{net_speed}"/>
        <RunLateralNet name="lateral_net" curvature_1pm="{net_curvature}"/>
      </Sequence>
      <HoldNetOutputs name="hold_outputs"/>
    </Fallback>
  </BehaviorTree>

  <TreeNodesModel>
    <SubTree ID="ControlTick"/>
    <SubTree ID="HealthChecks"/>
    <SubTree ID="Networks">
      <output_port name="net_curvature"/>
      <output_port name="net_speed"/>
    </SubTree>
    <Condition ID="BusHealthy"/>
    <Condition ID="CameraHealthy"/>
    <Condition ID="CameraFrameReady"/>
    <Condition ID="SystemEngaged"/>
    <Condition ID="MinimalRiskActive"/>
    <Action ID="SenseVehicle"/>
    <Action ID="RunSpeedNet">
      <output_port name="target_speed_mps" type="double">speed policy output</output_port>
    </Action>
    <Action ID="RunLateralNet">
      <output_port name="curvature_1pm" type="double">lateral policy output</output_port>
    </Action>
    <Action ID="HoldNetOutputs"/>
    <Action ID="Supervise">
      <output_port name="state" type="std::string">supervisor state after this tick</output_port>
    </Action>
    <Action ID="SpeedControl">
      <output_port name="accel_mps2" type="double">proposed acceleration</output_port>
    </Action>
    <Action ID="LateralControl">
      <output_port name="curvature_1pm" type="double">proposed curvature</output_port>
    </Action>
    <Action ID="RequestTakeover"/>
    <Action ID="OperatorDrives"/>
    <Action ID="Actuate"/>
  </TreeNodesModel>
</root>
