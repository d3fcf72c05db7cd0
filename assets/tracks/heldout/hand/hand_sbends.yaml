# Hand-written: S-bends (45-degree left-right pairs of 12 m radius) on both straights, 10 m hairpins, a 3.0 m lane,
# a triangle off-centre, a lead car that stops in an S-bend.
name: hand_sbends
lane_width_m: 3.0
speed_limit_kph: 35
checkpoints: 8
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
segments:
  - straight: {length_m: 40.0}
  - arc: {radius_m: 12.0, angle_deg: 45.0}
  - arc: {radius_m: 12.0, angle_deg: -45.0}
  - straight: {length_m: 30.0}
  - arc: {radius_m: 10.0, angle_deg: 180.0}
  - straight: {length_m: 30.0}
  - arc: {radius_m: 12.0, angle_deg: 45.0}
  - arc: {radius_m: 12.0, angle_deg: -45.0}
  - straight: {length_m: 40.0}
  - arc: {radius_m: 10.0, angle_deg: 180.0}
features:
  - {type: lead_vehicle, probability: 0.6, start_gap_m: 25.0, speed_kph: [12.0, 20.0], stop_s_m: 48.0,
     stop_s: [2.0, 4.0], leave_s_m: 100.0}
  - {type: triangle, s_m: 140.0, lateral_m: -0.6, probability: 0.5, wait_s: [3.0, 6.0]}
  - {type: barrier, s_m: 180.0, stop_gap_m: 4.0, pivot_side: right, swing_time_s: 3.0, policy: random,
     close_probability: 0.6, closed_s: [3.0, 8.0], trigger_distance_m: 35.0}
  - {type: jersey_barriers, s_m: 5.0, length_m: 30.0, side: right, offset_m: 0.6}
  - {type: parking, s_m: 118.0, length_m: 25.0, side: left, offset_m: 1.0, depth_m: 6.0}
