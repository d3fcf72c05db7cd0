# Hand-written: hazards just past turns: a barrier 12 m after a turn's exit, a triangle inside a
# 90-degree turn, a lead car that stops 13 m after a turn; jersey barriers on the inside of a turn.
name: hand_hazards_after_turns
lane_width_m: 4.0
speed_limit_kph: 40
checkpoints: 8
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
segments:
  - straight: {length_m: 70.0}
  - arc: {radius_m: 12.0, angle_deg: 90.0}
  - straight: {length_m: 40.0}
  - arc: {radius_m: 12.0, angle_deg: 90.0}
  - straight: {length_m: 70.0}
  - arc: {radius_m: 12.0, angle_deg: 90.0}
  - straight: {length_m: 40.0}
  - arc: {radius_m: 12.0, angle_deg: 90.0}
features:
  - {type: barrier, s_m: 160.0, stop_gap_m: 3.0, pivot_side: right, swing_time_s: 2.0, policy: random,
     close_probability: 0.7, closed_s: [3.0, 8.0], trigger_distance_m: 25.0}
  - {type: triangle, s_m: 227.0, lateral_m: 0.0, probability: 0.6, wait_s: [3.0, 6.0]}
  - {type: lead_vehicle, probability: 0.6, start_gap_m: 30.0, speed_kph: [14.0, 24.0], stop_s_m: 90.0,
     stop_s: [2.0, 4.0], leave_s_m: 140.0}
  - {type: chicane, s_m: 15.0, length_m: 40.0, shift_m: 2.5, ramp_m: 12.0, cone_spacing_m: 2.0}
  - {type: jersey_barriers, s_m: 72.0, length_m: 14.0, side: left, offset_m: 0.8}
