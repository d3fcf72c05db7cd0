# Hand-written: chicanes inside turns: one shifts 3 m to the outside of a 20 m left turn, one 2.5 m to the
# inside of another; a third ends 3.7 m before the start line (a chicane may not cross it).
name: hand_chicanes_in_turns
lane_width_m: 4.0
speed_limit_kph: 40
checkpoints: 8
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
segments:
  - straight: {length_m: 60.0}
  - arc: {radius_m: 20.0, angle_deg: 90.0}
  - straight: {length_m: 30.0}
  - arc: {radius_m: 20.0, angle_deg: 90.0}
  - straight: {length_m: 60.0}
  - arc: {radius_m: 20.0, angle_deg: 90.0}
  - straight: {length_m: 30.0}
  - arc: {radius_m: 20.0, angle_deg: 90.0}
features:
  - {type: chicane, s_m: 50.0, length_m: 50.0, shift_m: -3.0, ramp_m: 14.0, cone_spacing_m: 2.0}
  - {type: chicane, s_m: 210.0, length_m: 44.0, shift_m: 2.5, ramp_m: 12.0, cone_spacing_m: 2.0}
  - {type: chicane, s_m: 262.0, length_m: 40.0, shift_m: 2.5, ramp_m: 12.0, cone_spacing_m: 2.0}
  - {type: barrier, s_m: 170.0, stop_gap_m: 3.0, pivot_side: right, swing_time_s: 2.0, policy: random,
     close_probability: 0.5, closed_s: [3.0, 8.0], trigger_distance_m: 40.0}
