name: t
lane_width_m: 3
segments: [{straight: {length_m: 5e7}}, {arc: {radius_m: 1, angle_deg: 180}}, {straight: {length_m: 5e7}}, {arc: {radius_m: 1, angle_deg: 180}}]
