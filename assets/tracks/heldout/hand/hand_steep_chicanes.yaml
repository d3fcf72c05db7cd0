# Hand-written: a 4.5 m shift over 14 m ramps, then a 3.5 m shift over 10 m ramps 1 m after a turn, 4.5 m lane, 30 kph.
name: hand_steep_chicanes
lane_width_m: 4.5
speed_limit_kph: 30
checkpoints: 8
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
segments:
  - straight: {length_m: 100.0}
  - arc: {radius_m: 14.0, angle_deg: 90.0}
  - straight: {length_m: 30.0}
  - arc: {radius_m: 14.0, angle_deg: 90.0}
  - straight: {length_m: 100.0}
  - arc: {radius_m: 14.0, angle_deg: 90.0}
  - straight: {length_m: 30.0}
  - arc: {radius_m: 14.0, angle_deg: 90.0}
features:
  - {type: chicane, s_m: 20.0, length_m: 50.0, shift_m: -4.5, ramp_m: 14.0, cone_spacing_m: 1.5}
  - {type: chicane, s_m: 175.0, length_m: 40.0, shift_m: 3.5, ramp_m: 10.0, cone_spacing_m: 2.0}
  - {type: barrier, s_m: 240.0, stop_gap_m: 3.0, pivot_side: right, swing_time_s: 2.0, policy: random,
     close_probability: 0.5, closed_s: [3.0, 8.0], trigger_distance_m: 45.0}
  - {type: grass, s_m: 0.0, length_m: 100.0, side: left, offset_m: 1.0, depth_m: 8.0}
