pipeline: r
seed: 1
matrix:
  i: {range: [9223372036854775800, 9223372036854775807]}
  j: {range: [0, 1e400]}
steps:
  w: {kind: wind, record: $i}
