# Hand-written: a 1.2 km lap of long straights and gentle bends at 30 kph, a lead car that stops late in the lap.
name: hand_long_lap
lane_width_m: 3.6
speed_limit_kph: 30
checkpoints: 12
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
segments:
  - straight: {length_m: 300.0}
  - arc: {radius_m: 25.0, angle_deg: 90.0}
  - straight: {length_m: 150.0}
  - arc: {radius_m: 25.0, angle_deg: 90.0}
  - straight: {length_m: 300.0}
  - arc: {radius_m: 25.0, angle_deg: 90.0}
  - straight: {length_m: 150.0}
  - arc: {radius_m: 25.0, angle_deg: 90.0}
features:
  - {type: lead_vehicle, probability: 0.7, start_gap_m: 40.0, speed_kph: [14.0, 22.0], stop_s_m: 700.0,
     stop_s: [2.0, 5.0], leave_s_m: 800.0}
  - {type: chicane, s_m: 100.0, length_m: 44.0, shift_m: 3.0, ramp_m: 14.0, cone_spacing_m: 2.0}
  - {type: barrier, s_m: 900.0, stop_gap_m: 3.0, pivot_side: left, swing_time_s: 2.0, policy: random,
     close_probability: 0.5, closed_s: [3.0, 8.0], trigger_distance_m: 45.0}
  - {type: triangle, s_m: 1050.0, lateral_m: 0.0, probability: 0.5, wait_s: [3.0, 6.0]}
  - {type: jersey_barriers, s_m: 400.0, length_m: 40.0, side: right, offset_m: 0.5}
