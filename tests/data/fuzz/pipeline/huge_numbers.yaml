pipeline: n
seed: 1e308
steps:
  w:
    kind: wind
    points: [[1.7e308, 10], [0, 10]]
    dt_s: 1e-7
    duration_s: 1e9
    record: 9223372036854775807
