# The paper's skew-angle study (Sect. 6, Fig. 16a) on the reference long bridge: 19 angles from
# 20 to 160 deg x 10 records of 600-s wind at the 110 deck wind points, one 13-DOF truck at
# -64.4 km/h on the upwind girder (study-steps.yaml holds the steps and what is assumed).
# 1 modal + 1 aero + 1 vehicle + 10 roads + 190 winds + 190 crossings + 1 aggregate.
#   wvbi run examples/skew-study/pipeline.yaml
#   wvbi regress examples/skew-study/pipeline.yaml --baseline BASELINE.yaml --csv results/
# The paper does not list its 19 angles (only "from 20 to 160 deg"; its text names 45, 55, 90
# and 135). ASSUMED: every 5 deg from 20 to 80, then 90, 105, 120, 135, 150, 160 (dense where the
# paper finds the critical range).
pipeline: skew-study
seed: 2021
include: [study-steps.yaml]
matrix:
  beta_deg: [20, 25, 30, 35, 40, 45, 50, 55, 60, 65, 70, 75, 80, 90, 105, 120, 135, 150, 160]
  record: {range: [0, 9]}
  speed_kmh: [-64.4]
