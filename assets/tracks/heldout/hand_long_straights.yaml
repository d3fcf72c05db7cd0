# Hand-written: 110 m straights joined by 12 m radius half turns, chicane shifting left,
# barrier on the back straight, a lead vehicle that stops before it, a triangle.
# The issue's second failing case, written by hand in the documented schema (docs/track_format.md),
# not generated: no model or bound was made on it.
name: long_straights
lane_width_m: 4.0
speed_limit_kph: 40
checkpoints: 8
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
segments:
  - straight: {length_m: 110.0}
  - arc: {radius_m: 12.0, angle_deg: 180.0}
  - straight: {length_m: 110.0}
  - arc: {radius_m: 12.0, angle_deg: 180.0}
features:
  - {type: chicane, s_m: 30.0, length_m: 40.0, shift_m: 3.0, ramp_m: 12.0, cone_spacing_m: 1.5}
  - {type: triangle, s_m: 95.0, lateral_m: 0.5, probability: 0.3, wait_s: [3.0, 8.0]}
  - {type: jersey_barriers, s_m: 160.0, length_m: 24.0, side: left, offset_m: 0.8}
  - {type: barrier, s_m: 215.0, stop_gap_m: 3.0, pivot_side: left, swing_time_s: 2.0, policy: random,
     close_probability: 0.6, closed_s: [3.0, 9.0], trigger_distance_m: 42.0}
  - {type: lead_vehicle, probability: 0.3, start_gap_m: 30.0, speed_kph: [14.0, 24.0], stop_s_m: 190.0,
     stop_s: [2.0, 5.0], leave_s_m: 205.0}
  - {type: grass, s_m: 0.0, length_m: 110.0, side: right, offset_m: 0.6, depth_m: 8.0}
  - {type: parking, s_m: 150.0, length_m: 40.0, side: right, offset_m: 1.5, depth_m: 7.0}
