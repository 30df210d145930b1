pipeline: anchors
seed: 1
defaults:
  wind: &w
    profile: {model: log, z0_m: 0.05, reference_speed_mps: 20, reference_height_m: lowest}
    dt_s: 0.5
    duration_s: 30
steps:
  w1:
    kind: wind
    points: [[0.0, 31.9], [619.5, 48.1]]
    beta_deg: 45
    profile: {model: log, z0_m: 0.05, reference_speed_mps: 20, reference_height_m: lowest}
  w2: {kind: wind, points: [[0, 10]], beta_deg: 90, record: 3}
