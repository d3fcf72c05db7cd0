# Replica of the paper's test track (George et al. 2018, Figure 1), driven counter-clockwise.
#
#          Turn #1          Barrier + stop sign         Jersey barriers
#         ╭──────────────────────┃──────────────────────────────╮
#  Grass  │                  Parking (infield)                   │  Turn #2
#         ╰──────────── cone chicane (road deviation) ───────────╯
#         |<──────────────────────── ~100 m ───────────────────>|
#
# The bottom straight runs east from the start/finish line (s = 0) through the cone chicane;
# Turn #2 is a 16 m-diameter hairpin; the top straight runs west past the jersey barriers and
# the barrier with its stop sign; Turn #1 closes the loop. Lap: 2 x 90 m + 2 x 25.1 m = 230.3 m.
name: paper_test_track
lane_width_m: 4.0
speed_limit_kph: 40
checkpoints: 8
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}

segments:
  - straight: {length_m: 90.0}             # s   0.0 -  90.0: chicane straight
  - arc: {radius_m: 8.0, angle_deg: 180.0}  # s  90.0 - 115.1: Turn #2
  - straight: {length_m: 90.0}             # s 115.1 - 205.1: barrier straight
  - arc: {radius_m: 8.0, angle_deg: 180.0}  # s 205.1 - 230.3: Turn #1

features:
  # Road deviation: the lane moves 3 m to the right (outside) around a closed section.
  - {type: chicane, s_m: 22.0, length_m: 42.0, shift_m: -3.0, ramp_m: 15.0, cone_spacing_m: 1.5}
  - {type: triangle, s_m: 78.0, lateral_m: 0.0, probability: 0.2, wait_s: [3.0, 8.0]}
  - {type: jersey_barriers, s_m: 125.0, length_m: 26.0, side: right, offset_m: 0.8}
  - type: barrier
    s_m: 172.0
    stop_gap_m: 3.0
    pivot_side: right
    swing_time_s: 2.0
    policy: random
    close_probability: 0.6
    closed_s: [3.0, 9.0]
    trigger_distance_m: 42.0
  - type: lead_vehicle
    probability: 0.2
    start_gap_m: 30.0
    speed_kph: [14.0, 24.0]
    stop_s_m: 150.0
    stop_s: [2.0, 5.0]
    leave_s_m: 200.0
  # Areas are drawn in this order: the infield grass first, the parking on top of it.
  - {type: grass, s_m: 5.0, length_m: 80.0, side: left, offset_m: 0.5, depth_m: 11.0}
  - {type: grass, s_m: 0.0, length_m: 90.0, side: right, offset_m: 3.8, depth_m: 6.0}
  - {type: parking, s_m: 135.0, length_m: 50.0, side: left, offset_m: 1.5, depth_m: 7.0}
