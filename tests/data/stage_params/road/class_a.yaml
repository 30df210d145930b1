# The paper's class A road (Sect. 5.4) on a short deck; every default spelled out.
class: A
n0_cpm: 0.1
waviness: 2
n_min_cpm: 6.3e-4
n_max_cpm: 20
dn_cpm: 1.0e-3
dx_m: 0.01
deck_x_m: [0, 200]
approach_m: [20, 20]
wheel_lines:
  centre_y_m: 0.73
  half_spacing_m: 1.1
  correlation: isotropic
slope: true
seed: 7
record: 0
