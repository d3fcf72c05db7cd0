name: t
checkpoints: 2000000000
segments:
  - arc: {radius_m: 10, angle_deg: 360}
