# G_d(n0) given directly instead of a class.
gd_n0_m3: 3.2e-5
dn_cpm: 1.0e-3
dx_m: 0.02
deck_x_m: [10, 300]
approach_m: [30, 10]
wheel_lines:
  half_spacing_m: 1.0
  correlation: independent
slope: false
