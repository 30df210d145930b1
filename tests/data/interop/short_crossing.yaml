# Every stage's output in seconds, for the export tests (tests/workflows/test_export_cli.cpp) and
# the h5py examples (tests/workflows/test_python_examples.cpp): the three-span deck, a 45-degree
# wind, deck coefficients from a table, the buffeting response, one truck crossing on a coarse
# class-A road.
pipeline: short_crossing
seed: 16
steps:
  bridge:
    kind: modal
    model: ../../../examples/deck/three_span_deck.inp
    fmax_hz: 5.0
  wind:
    kind: wind
    points: {from: bridge, set: DECK}
    beta_deg: 45
    profile: {model: log, z0_m: 0.05, reference_speed_mps: 20, reference_height_m: lowest}
    dt_s: 0.05
    duration_s: 20
  aero:
    kind: aero
    alpha_s_deg: 0
    sections:
      - {name: A, B_m: 12.0, D_m: 2.2, csv: ../../../examples/aero/tables/section_A.csv}
    deck:
      - {section: A, x_m: [0.0, 100.0]}
  response:
    kind: buffeting
    modes: {from: bridge}
    wind: {from: wind}
    aero: {from: aero}
    deck_set: DECK
    damping_ratio: 0.01
    ramp_s: 5
    monitor: {nodes: [21]}
  truck:
    kind: vehicle
    preset: truck-13dof
  road:
    kind: road
    class: A
    n_min_cpm: 0.01
    n_max_cpm: 5
    dn_cpm: 0.005
    dx_m: 0.1
    deck_x_m: [0, 100]
    approach_m: [30, 30]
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
      - {vehicle: {from: truck}, lane: upwind, speed_kmh: 64.4}
    monitor_nodes: [21]
