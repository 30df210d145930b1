# A preset with its aerodynamics replaced by a coefficient table (model table).
preset: truck-13dof
aerodynamics:
  area_m2: 10.5
  height_m: 1.0
  air_density_kg_m3: 1.2
  body: body
  reference_point_m: [0, 0, 0.2]
  model: table
  table:
    psi_deg: [0, 30, 60, 90]
    side: [0.0, 2.0, 4.0, 5.0]
    lift: [0.5, 0.7, 1.0, 1.2]
    drag: [0.6, 0.5, 0.3, 0.0]
    yaw: [0.0, 0.3, 0.2, 0.0]
    pitch: [0.0, 0.1, 0.1, 0.0]
    roll: [0.0, 1.0, 1.8, 2.0]
  note: test values
