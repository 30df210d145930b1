# One 13-DOF truck (paper Table 1) crossing the three-span deck at -64.4 km/h under a skew wind
# (beta = 45 deg), on a class-A road, with the accident-risk ratios of Eq. (28).
# 1 modal + 1 wind + 1 vehicle + 1 road + 1 vbi task, a few seconds on two cores.
#   wvbi run examples/vbi/crossing.yaml
# Keys of the vbi step: docs/vbi.md. The deck coefficients are this example's assumption (a
# generic box girder), not the paper's.
pipeline: crossing
seed: 2021
include: [../pipeline/wind-defaults.yaml]
steps:
  bridge:
    kind: modal
    model: ../deck/three_span_deck.inp
    fmax_hz: 5.0
  wind:
    kind: wind
    points: {from: bridge, set: DECK}
    beta_deg: 45
    record: 0
  truck:
    kind: vehicle
    preset: truck-13dof
  road:
    kind: road
    class: A
    n_min_cpm: 6.3e-4
    n_max_cpm: 20
    dn_cpm: 1.0e-4
    dx_m: 0.01
    deck_x_m: [0, 100]
    approach_m: [20, 20]
    wheel_lines: {centre_y_m: 0.73, half_spacing_m: 1.1, correlation: isotropic}
  crossing:
    kind: vbi
    modes: {from: bridge}
    wind: {from: wind}
    coefficients: {B_m: 12, D_m: 2.2, CD: 1.2, CL: -0.2, CM: 0.05, dCD_per_rad: 0, dCL_per_rad: 4.0, dCM_per_rad: 1.0}
    deck_set: DECK
    damping_ratio: 0.01
    dt_s: 0.01
    approach_length_m: 20
    lanes:
      - {name: upwind, deck_set: DECK, eccentricity_m: 0.73, road: {from: road}}
    vehicles:
      - {vehicle: {from: truck}, lane: upwind, speed_kmh: -64.4}
    monitor_nodes: [21]
