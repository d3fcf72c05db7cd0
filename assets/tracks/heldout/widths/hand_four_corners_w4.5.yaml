# assets/tracks/heldout/hand_four_corners.yaml with only its name and lane_width_m changed (README.md here).
# Hand-written: a rounded rectangle driven clockwise, four 90-degree corners of 10 m radius,
# a chicane shifting right (to the inside), a barrier, jersey barriers, a lead vehicle.
# The issue's third case, written by hand in the documented schema (docs/track_format.md), not
# generated: no model or bound was made on it.
name: four_corners_w4.5
lane_width_m: 4.5
speed_limit_kph: 40
checkpoints: 8
start: {x_m: 0.0, y_m: 0.0, heading_deg: 90.0}
segments:
  - straight: {length_m: 70.0}
  - arc: {radius_m: 10.0, angle_deg: -90.0}
  - straight: {length_m: 45.0}
  - arc: {radius_m: 10.0, angle_deg: -90.0}
  - straight: {length_m: 70.0}
  - arc: {radius_m: 10.0, angle_deg: -90.0}
  - straight: {length_m: 45.0}
  - arc: {radius_m: 10.0, angle_deg: -90.0}
features:
  - {type: chicane, s_m: 15.0, length_m: 40.0, shift_m: -2.5, ramp_m: 12.0, cone_spacing_m: 2.0}
  - {type: jersey_barriers, s_m: 95.0, length_m: 20.0, side: left, offset_m: 1.0}
  - {type: barrier, s_m: 170.0, stop_gap_m: 3.0, pivot_side: right, swing_time_s: 2.0, policy: random,
     close_probability: 0.5, closed_s: [3.0, 10.0], trigger_distance_m: 40.0}
  - {type: triangle, s_m: 240.0, lateral_m: 0.0, probability: 0.3, wait_s: [3.0, 8.0]}
  - {type: lead_vehicle, probability: 0.3, start_gap_m: 25.0, speed_kph: [12.0, 22.0], stop_s_m: 150.0,
     stop_s: [2.0, 4.0], leave_s_m: 165.0}
  - {type: grass, s_m: 0.0, length_m: 70.0, side: left, offset_m: 0.5, depth_m: 10.0}
