# Hand-written: the replica's road with a feature every few tens of metres: 2 scheduled barriers, 2 triangles
# always present, a lead car every lap, two chicanes, a 20 kph zone.
name: hand_busy
lane_width_m: 4.0
speed_limit_kph: 40
checkpoints: 8
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
segments:
  - straight: {length_m: 90.0}
  - arc: {radius_m: 8.0, angle_deg: 180.0}
  - straight: {length_m: 90.0}
  - arc: {radius_m: 8.0, angle_deg: 180.0}
zones:
  - {from_m: 120.0, to_m: 150.0, limit_kph: 20}
features:
  - {type: chicane, s_m: 8.0, length_m: 36.0, shift_m: 2.5, ramp_m: 12.0, cone_spacing_m: 2.0}
  - {type: triangle, s_m: 70.0, lateral_m: 0.0, probability: 1.0, wait_s: [3.0, 6.0]}
  - {type: barrier, s_m: 85.0, stop_gap_m: 3.0, pivot_side: right, swing_time_s: 2.0, policy: schedule,
     schedule: [{close_at_s: 5.0, open_at_s: 20.0}, {close_at_s: 60.0, open_at_s: 75.0}, {close_at_s: 120.0, open_at_s: 130.0}]}
  - {type: chicane, s_m: 150.0, length_m: 36.0, shift_m: -2.5, ramp_m: 12.0, cone_spacing_m: 2.0}
  - {type: triangle, s_m: 195.0, lateral_m: 0.5, probability: 1.0, wait_s: [3.0, 6.0]}
  - {type: barrier, s_m: 130.0, stop_gap_m: 3.0, pivot_side: left, swing_time_s: 2.0, policy: random,
     close_probability: 0.8, closed_s: [3.0, 6.0], trigger_distance_m: 30.0}
  - {type: lead_vehicle, probability: 1.0, start_gap_m: 25.0, speed_kph: [12.0, 20.0], stop_s_m: 40.0,
     stop_s: [2.0, 4.0], leave_s_m: 60.0}
