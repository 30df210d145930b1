# The skew-angle study, small: 3 angles x 2 records of 100-s wind records (just longer than the
# 78-s crossing), for CI (test_skew_study_small) and the README's main command. Everything else
# is the full study's (study-steps.yaml). About a minute on two cores.
#   wvbi run examples/skew-study/small.yaml
#   wvbi regress examples/skew-study/small.yaml --baseline examples/skew-study/small-baseline.yaml
pipeline: skew-study-small
seed: 2021
include: [study-steps.yaml]
defaults:
  wind: {duration_s: 100}
matrix:
  beta_deg: [45, 90, 135]
  record: {range: [0, 1]}
  speed_kmh: [-64.4]
