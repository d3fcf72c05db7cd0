name: oval
lane_width_m: 4.0
speed_limit_kph: 40
checkpoints: 8
start: {x_m: 1.5, y_m: -2.0, heading_deg: 30}
segments:
  - straight: {length_m: 60.0}
  - arc: {radius_m: 8.0, angle_deg: 180}
  - straight: {length_m: 60.0}
  - arc: {radius_m: 8.0, angle_deg: 180}
zones:
  - {from_m: 10, to_m: 40, limit_kph: 20}
features:
  - {type: chicane, s_m: 5, length_m: 40, shift_m: 3, ramp_m: 12, cone_spacing_m: 2}
  - type: barrier
    s_m: 100
    policy: schedule
    schedule:
      - {close_at_s: 1, open_at_s: 5}
  - {type: triangle, s_m: 130, lateral_m: 0.5, probability: 1, wait_s: [1, 2]}
  - {type: jersey_barriers, s_m: 80, length_m: 30, side: left, offset_m: 1}
  - {type: lead_vehicle, probability: 1, start_gap_m: 20, speed_kph: [10, 20], stop_s_m: 50, leave_s_m: 140}
  - {type: grass, s_m: 0, length_m: 60, side: left, offset_m: 0.5, depth_m: 10}
  - {type: parking, s_m: 70, length_m: 20, side: right, offset_m: 1, depth_m: 5}
