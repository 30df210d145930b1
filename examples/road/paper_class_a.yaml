# Road roughness of the paper's example (Sect. 5.4): ISO 8608 class A, 6.3e-4 to 20 cycles/m,
# dn = 1e-4 cycles/m, every 0.01 m, two wheel lines 2b = 2.2 m apart (Table 1, b = 1.1 m) on
# the vehicle path 0.73 m from the deck centreline. Deck and approach lengths: this example's
# own choice (a 1,300 m deck with 50 m approach slabs), not values from the paper.
road:
  class: A
  waviness: 2
  n_min_cpm: 6.3e-4
  n_max_cpm: 20
  dn_cpm: 1.0e-4
  dx_m: 0.01
  deck_x_m: [0, 1300]
  approach_m: [50, 50]
  wheel_lines:
    centre_y_m: 0.73
    half_spacing_m: 1.1
    correlation: isotropic
  seed: 2024
  record: 0
