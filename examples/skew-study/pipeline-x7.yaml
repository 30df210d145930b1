# The skew-angle study with the wind forces on the deck multiplied by 7 (paper Sect. 6, Fig.
# 16b: larger deck displacements). Same angles, records and steps as pipeline.yaml; the modal
# basis, aero tables, truck, roads and winds are shared with it (same store, same task keys):
# only the crossings, the aggregate, the Fig. 14 buffeting runs and the report run again.
#   wvbi run examples/skew-study/pipeline-x7.yaml
pipeline: skew-study-x7
seed: 2021
include: [study-steps.yaml]
defaults:
  vbi: {force_scale: 7}
  buffeting: {force_scale: 7}    # the report's Fig. 14 shows the scaled deck (paper Fig. 17)
matrix:
  beta_deg: [20, 25, 30, 35, 40, 45, 50, 55, 60, 65, 70, 75, 80, 90, 105, 120, 135, 150, 160]
  record: {range: [0, 9]}
  speed_kmh: [-64.4]
