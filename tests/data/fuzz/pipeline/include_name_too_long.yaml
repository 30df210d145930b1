pipeline: fuzz-seed
seed: 7
include: 'ind-defaults.yaml
matrix:
  beta_deg: [30ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ, 90]
  record: {range: [0, 2]}
  zip_a: [1, 2]
defaults:
  wind: {dur0, dt_s: 0.25}
steps:
  bridge:
    kind: modal
    model: deck.inp
    fmax_hz: 5.0
  wind:
    kind: wind
    points: {from: bridge, set: DECK}
    beta_deg: $beta_deg
    record: $record
