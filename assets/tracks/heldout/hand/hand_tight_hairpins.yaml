# Hand-written: two 180-degree hairpins of 6 m radius (below every generated radius), 3.5 m lane.
name: hand_tight_hairpins
lane_width_m: 3.5
speed_limit_kph: 40
checkpoints: 8
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
segments:
  - straight: {length_m: 80.0}
  - arc: {radius_m: 6.0, angle_deg: 180.0}
  - straight: {length_m: 80.0}
  - arc: {radius_m: 6.0, angle_deg: 180.0}
features:
  - {type: chicane, s_m: 20.0, length_m: 40.0, shift_m: 2.5, ramp_m: 12.0, cone_spacing_m: 2.0}
  - {type: barrier, s_m: 150.0, stop_gap_m: 3.0, pivot_side: left, swing_time_s: 2.0, policy: random,
     close_probability: 0.7, closed_s: [3.0, 8.0], trigger_distance_m: 40.0}
  - {type: jersey_barriers, s_m: 110.0, length_m: 20.0, side: left, offset_m: 1.0}
