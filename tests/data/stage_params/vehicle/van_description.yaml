# A 2-axle panel van (about 3.5 t gross), in the same 13-DOF topology as the truck preset.
name: van-2axle
lane_width_m: 3.5
source: >-
  ASSUMED values of the order of a 3.5 t high-roof panel van (wheelbase 3.665 m, track
  1.72 m, sprung mass 2600 kg). No published table of this vehicle was available when the
  preset was written: every value is an assumption, chosen so that body bounce, pitch and
  roll fall between 1 and 2.5 Hz and wheel hop above 10 Hz (`wvbi vehicle --preset van-2axle`
  prints them), the usual ranges for such vans. Replace with measured data for any
  quantitative study.
bodies:
  - name: body
    mass_kg: 2600
    position_m: [0, 0, 0.1]
    inertia_kg_m2: {roll: 1100, pitch: 6500, yaw: 7000}
    dofs: [heave, sway, roll, pitch, yaw]
wheels:
  - name: front-left
    mass_kg: 85
    x_m: 1.6
    y_m: 0.86
    dofs: [heave, sway]
    tyre: {k_vertical_n_per_m: 450.0e3, c_vertical_ns_per_m: 0.5e3, k_lateral_n_per_m: 150.0e3, c_lateral_ns_per_m: 0.5e3}
  - name: front-right
    mass_kg: 85
    x_m: 1.6
    y_m: -0.86
    dofs: [heave, sway]
    tyre: {k_vertical_n_per_m: 450.0e3, c_vertical_ns_per_m: 0.5e3, k_lateral_n_per_m: 150.0e3, c_lateral_ns_per_m: 0.5e3}
  - name: rear-left
    mass_kg: 110
    x_m: -2.065
    y_m: 0.86
    dofs: [heave, sway]
    tyre: {k_vertical_n_per_m: 450.0e3, c_vertical_ns_per_m: 0.5e3, k_lateral_n_per_m: 150.0e3, c_lateral_ns_per_m: 0.5e3}
  - name: rear-right
    mass_kg: 110
    x_m: -2.065
    y_m: -0.86
    dofs: [heave, sway]
    tyre: {k_vertical_n_per_m: 450.0e3, c_vertical_ns_per_m: 0.5e3, k_lateral_n_per_m: 150.0e3, c_lateral_ns_per_m: 0.5e3}
# Upper suspensions: vertical and lateral spring/dashpot pairs between the body and each wheel
# mass, acting through the attachment point at_m (vehicle axes, from the body centroid).
suspensions:
  - {name: front-left-vertical, between: [body, front-left], at_m: [1.6, 0.86, -0.4], direction: vertical, k_n_per_m: 60.0e3, c_ns_per_m: 5.0e3}
  - {name: front-left-lateral, between: [body, front-left], at_m: [1.6, 0.86, -0.4], direction: lateral, k_n_per_m: 100.0e3, c_ns_per_m: 2.0e3}
  - {name: front-right-vertical, between: [body, front-right], at_m: [1.6, -0.86, -0.4], direction: vertical, k_n_per_m: 60.0e3, c_ns_per_m: 5.0e3}
  - {name: front-right-lateral, between: [body, front-right], at_m: [1.6, -0.86, -0.4], direction: lateral, k_n_per_m: 100.0e3, c_ns_per_m: 2.0e3}
  - {name: rear-left-vertical, between: [body, rear-left], at_m: [-2.065, 0.86, -0.4], direction: vertical, k_n_per_m: 60.0e3, c_ns_per_m: 5.5e3}
  - {name: rear-left-lateral, between: [body, rear-left], at_m: [-2.065, 0.86, -0.4], direction: lateral, k_n_per_m: 100.0e3, c_ns_per_m: 2.0e3}
  - {name: rear-right-vertical, between: [body, rear-right], at_m: [-2.065, -0.86, -0.4], direction: vertical, k_n_per_m: 60.0e3, c_ns_per_m: 5.5e3}
  - {name: rear-right-lateral, between: [body, rear-right], at_m: [-2.065, -0.86, -0.4], direction: lateral, k_n_per_m: 100.0e3, c_ns_per_m: 2.0e3}
aerodynamics:
  area_m2: 5.0           # ASSUMED: frontal area of a high-roof panel van (about 2.0 m x 2.5 m)
  height_m: 1.1          # ASSUMED: centroid height above the road
  air_density_kg_m3: 1.225
  reference_point_m: [0, 0, 0]   # ASSUMED: the centroid
  model: eq2
  # ASSUMED placeholders (not literature values): the functional form of Eq. (2) is the one the
  # paper uses for large vans and rigid trucks; Baker's fitted sigma values are not reproduced
  # here.
  sigma: [2.2, 0.25, 0.15, 0.4, 0.3, 1.4]
  note: >-
    All aerodynamic parameters of this preset are assumptions of plausible magnitude for a
    high-roof panel van; none is taken from a publication.
