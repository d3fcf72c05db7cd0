# Hand-written: 40 m radius sweepers (generated radii stop at 25 m), a 50 kph limit, two barriers, a lead car every lap.
name: hand_sweepers
lane_width_m: 4.0
speed_limit_kph: 50
checkpoints: 8
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
segments:
  - straight: {length_m: 120.0}
  - arc: {radius_m: 40.0, angle_deg: 180.0}
  - straight: {length_m: 120.0}
  - arc: {radius_m: 40.0, angle_deg: 180.0}
features:
  - {type: lead_vehicle, probability: 1.0, start_gap_m: 30.0, speed_kph: [15.0, 30.0], stop_s_m: 100.0,
     stop_s: [2.0, 4.0], leave_s_m: 180.0}
  - {type: chicane, s_m: 380.0, length_m: 44.0, shift_m: -3.0, ramp_m: 14.0, cone_spacing_m: 2.0}
  - {type: barrier, s_m: 300.0, stop_gap_m: 3.0, pivot_side: right, swing_time_s: 2.0, policy: random,
     close_probability: 0.5, closed_s: [3.0, 8.0], trigger_distance_m: 45.0}
  - {type: barrier, s_m: 60.0, stop_gap_m: 3.0, pivot_side: left, swing_time_s: 2.0, policy: random,
     close_probability: 0.5, closed_s: [3.0, 8.0], trigger_distance_m: 45.0}
  - {type: grass, s_m: 0.0, length_m: 120.0, side: right, offset_m: 0.5, depth_m: 10.0}
