# The bridge's response to skew winds without vehicles (paper Sect. 5.3) on the three-span deck:
# the modal basis once, a wind field and a buffeting response per beta. 1 + 2 x 2 = 5 tasks.
#   wvbi run examples/pipeline/buffeting-study.yaml && wvbi status examples/pipeline/buffeting-study.yaml --paths
# Keys: docs/buffeting.md, docs/wind.md. The deck coefficients are example values (a box girder,
# not from a publication): replace them by `aero: {from: STEP}` with your CFD tables.
pipeline: buffeting-study
seed: 7
matrix:
  beta_deg: [45, 90]
steps:
  bridge:
    kind: modal
    model: ../deck/three_span_deck.inp
    modes: 20
  wind:
    kind: wind
    points: {from: bridge, set: DECK}
    beta_deg: $beta_deg
    profile: {model: log, z0_m: 0.05, reference_speed_mps: 20, reference_height_m: lowest}
    dt_s: 0.02
    duration_s: 60
  response:
    kind: buffeting
    modes: {from: bridge}
    wind: {from: wind}
    coefficients: {B_m: 12, D_m: 2.2, CD: 1.1, CL: -0.25, CM: 0.04, dCD_per_rad: 0.3,
                   dCL_per_rad: 4.5, dCM_per_rad: 1.1}
    deck_set: DECK
    damping_ratio: 0.01
    ramp_s: 5
