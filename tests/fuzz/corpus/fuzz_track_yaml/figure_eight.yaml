name: t
segments:
  - straight: {length_m: 20}
  - arc: {radius_m: 10, angle_deg: 270}
  - straight: {length_m: 20}
  - arc: {radius_m: 10, angle_deg: -270}
