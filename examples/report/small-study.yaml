# A small study on the three-span deck for the report's integration test: the modal basis once,
# a wind field, a buffeting response and a crossing per (beta, record), one road, the risk
# aggregate over the crossings, and the report over all of them (buffeting gathered over beta and
# record; one sample crossing and its wind, the same tasks as crossing[beta_deg=45,record=0] and
# wind[beta_deg=45,record=0]). The reference long bridge's study with its report:
# examples/skew-study/.
pipeline: report-small
seed: 2021
include: [../pipeline/wind-defaults.yaml]
defaults:
  wind:
    duration_s: 40
  vbi:                     # every crossing: the swept ones and the sample
    modes: {from: bridge}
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
matrix:
  beta_deg: [45, 90]
  record: [0, 1]
steps:
  bridge:
    kind: modal
    model: ../deck/three_span_deck.inp
    fmax_hz: 5.0
  wind:
    kind: wind
    points: {from: bridge, set: DECK}
    beta_deg: $beta_deg
    record: $record
  sample_wind:
    kind: wind
    points: {from: bridge, set: DECK}
    beta_deg: 45
    record: 0
  response:
    kind: buffeting
    modes: {from: bridge}
    wind: {from: wind}
    coefficients: {B_m: 12, D_m: 2.2, CD: 1.1, CL: -0.25, CM: 0.04, dCD_per_rad: 0.3,
                   dCL_per_rad: 4.5, dCM_per_rad: 1.1}
    deck_set: DECK
    damping_ratio: 0.01
    ramp_s: 5
  truck:
    kind: vehicle
    preset: truck-13dof
  road:
    kind: road
    class: A
    record: 0
    n_min_cpm: 6.3e-4
    n_max_cpm: 20
    dn_cpm: 1.0e-4
    dx_m: 0.01
    deck_x_m: [0, 100]
    approach_m: [30, 30]          # the 20-m approach slabs plus the truck's 8-m wheelbase
    wheel_lines: {centre_y_m: 0.73, half_spacing_m: 1.1, correlation: isotropic}
  crossing:
    kind: vbi
    wind: {from: wind}
  sample_crossing:
    kind: vbi
    wind: {from: sample_wind}
  risk:
    kind: aggregate
    runs: {from: crossing, over: [beta_deg, record]}
  page:
    kind: report
    title: Small skew-wind study (three-span deck)
    aggregate: {from: risk}
    vbi: {from: sample_crossing}
    wind: {from: sample_wind}
    modal: {from: bridge}
    buffeting: {from: response, over: [beta_deg, record]}
    extra_steps: [{from: truck}, {from: road}]
