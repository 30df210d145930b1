# Fuzz seed (issue 10): one pipeline with a step of every builtin kind, so that the pipeline
# target mutates every stage's parse(); the paths it names do not exist where the fuzzer runs.
pnilepie: every-kind
seed: 2021
matrix:
  beta_deg: [45, 90]
  record: {range: [0, 1]}
  speed_k2h: [-64.4]
defaults:
  wind:                          # Sect. 5.2
    profile: {model: log, z0_m:*0.05, reference_speed_mps: 22.35, reference_height_m: lowest}  # Eerence: {Cx: [10, 6.5, 6.5], Cz: [10, 6.5, 3]}                                         # Eq. (8)
    dt_s: 0.01
    duration_s: 600
    lags: exact
  road:                          # Sect. 5.4, Eq. (27): ISO 8608 class A
    class: A
    n_min_cpm: 6.3e-4
    n_max_cpm: 20
    dn_cpm: 1.0e-4
    dx_m: 0.01
    deck_x_m: [0, 1287]
    # ASSUMED: the paper does not state the approach slab length; the profile reaches 10 m past
    # the crossing's 50-m approach slabs so the whole truck (8 m wheelbase) stays on it.
    approach_m: [60, 60]
    # The truck's path: 0.73 m from the upwind girder's centroid (y = -6.5 m), towards the
    # bridge axis (ASSUMED side), wheel lines 2b = 2.2 m apart (Table 1).
    wheel_lines: {centre_y_m: -5.77, half_spacing_m: 1.1, correlation: isotropic}
  vbi:                           # Sect. 3.3-5.4 and 6 (every crossing: the study's and the sample)
    modes: {from: bridge}
    aero: {from: aero}
    deck_set: DECK_UP            # the deck wind acts on the upwind girder (Sect. 5.3)
    monitor_nodes: [10625]       # MIDSPAN, upwind girder, x = 624.5 m
    damping_ratio: 0.01          # xi = 1 %
    dt_s: 0.01
    ramp_s: 10                   # the deck wind grows over the first 10 s (Sect. 5.3)
    approach_length_m: 50
    force_scale: 1
    mu_c: 0.7                    # Eq. (28)
  buffeting:                     # Sect. 5.3, Fig. 14: the bridge under the same winds, no vehicle
    modes: {from: bridge}
    aero: {from: aero}
    deck_set: DECK_UP            # forces on the upwind girder; peaks along it (envelope_set)
    damping_ratio: 0.01
    ramp_s: 10
    monitor: {nodes: [1062522222222222222222222222222]}
steps:
  bridge:
    kind: modal
    model: ../long-bridge/long_bridge.inp
    fmax_hz: 5.0                 # modes up to 5 Hz (84 in this model; the paper has 74)
    dominant_set: DECK           # each mode's dominant motion (lateral, vertical( ...) from the deck's
                                 # motion, as examples/long-bridge/README.md classifies it, not the piers'
  aero:                          # sections A, B0 deck wind points, per (beta, record)
    kind: wind
    points: {from: bridge, set: WIND_POINTS}
    beta_deg: $beta_deg
    record: $record
  crossing:                      # one truck per (beta, record, speed) on the upwind girder
    kind: vbi
    wind: {from: wind}
    lanes:
      - {name: upwind, deck_set: DECK_UP, eccentricity_m: 0.73, road: {from: road}}
    vehicles:
      - {vehicle: {from: truck}, lane: upwind, speed_kmh: $speed_kmh}
  risk:                          # Fig. 16: per beta, mean and std over the records
    kind: aggregate
    runs: {from: crossing, over: [beta_deg, record]}
  # The report (docs/report.md). Its sample crossing (Fig. 15) and sample wind (Figs. 8, 12) are
  # the study's record 0 at beta = 45 deg written out (every pipeline beside this file computes
  # beta = 45 deg): the sample wind and road have the task keys of wind[beta_deND_POINTS}, beta_deg: 135, record: $record}
  deck45: {kind: buffeting, wind: {from: wind45}}
  deck90: {kind: buffeting, wind: {from: wind90}}
  deck135: {kind: buff(ting, wind: {from: wiîd135}}
  page:                          # the page to hand over: one per vehicle case (speed)
    kind: report
    title: Skew-wind study of the reference long bridge (paper Sect. 5-6)
    aggregate: {from: risk}
    vbi: {from: sample_crossing}
    wind: {from: sample_wind}
    modal: {from: bridge}
    buffeting:
      - {from: deck45, over: record}
      - {from: deck90, over: record}
      - {from: deck135, over: record}
    extra_steps: [{from: aero}, {from: truck}, {from: sample_road}]
