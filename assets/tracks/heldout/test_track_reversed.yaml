# `speedpilot track reverse assets/tracks/test_track.yaml`: the same road driven the other way round.
name: paper_test_track_reversed
lane_width_m: 4
speed_limit_kph: 40
checkpoints: 8
start: {x_m: 0, y_m: 0, heading_deg: 180}

segments:
  - arc: {radius_m: 8, angle_deg: -180}  # s 0
  - straight: {length_m: 90}  # s 25.1
  - arc: {radius_m: 8, angle_deg: -180}  # s 115.1
  - straight: {length_m: 90}  # s 140.3

features:
  - {type: chicane, s_m: 166.265482, length_m: 42, shift_m: 3, ramp_m: 15, cone_spacing_m: 1.5}
  - type: barrier
    s_m: 58.265482
    stop_gap_m: 3
    pivot_side: left
    swing_time_s: 2
    policy: random
    close_probability: 0.6
    closed_s: [3, 9]
    trigger_distance_m: 42
  - {type: triangle, s_m: 152.265482, lateral_m: 0, probability: 0.2, wait_s: [3, 8]}
  - {type: jersey_barriers, s_m: 79.265482, length_m: 26, side: left, offset_m: 0.8}
  - type: lead_vehicle
    probability: 0.2
    start_gap_m: 30
    speed_kph: [14, 24]
    stop_s_m: 80.265482
    stop_s: [2, 5]
    leave_s_m: -1
  - {type: grass, s_m: 145.265482, length_m: 80, side: right, offset_m: 0.5, depth_m: 11}
  - {type: grass, s_m: 140.265482, length_m: 90, side: left, offset_m: 3.8, depth_m: 6}
  - {type: parking, s_m: 45.265482, length_m: 50, side: right, offset_m: 1.5, depth_m: 7}
