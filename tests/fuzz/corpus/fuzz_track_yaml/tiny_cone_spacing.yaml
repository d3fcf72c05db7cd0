name: t
segments:
  - arc: {radius_m: 10, angle_deg: 360}
features:
  - {type: chicane, s_m: 1, length_m: 30, cone_spacing_m: 1e-20}
  - {type: grass, s_m: 1, length_m: 1e9}
