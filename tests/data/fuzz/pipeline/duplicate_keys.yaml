pipeline: dup
seed: 1
seed: 2
steps:
  w: {kind: wind, dt_s: 0.1, dt_s: 0.2}
