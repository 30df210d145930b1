# The paper's 13-DOF truck (bundled preset) checked against a 3.65-m lane:
#   wvbi vehicle examples/vehicle/truck-in-lane.yaml -o truck.h5 --csv truck
preset: truck-13dof
lane_width_m: 3.65
