name: t
name: u
segments: [{arc: {radius_m: 10, angle_deg: 360}}]
