# A crossing whose inputs are pipeline steps ({from: STEP}): parsing needs no files.
modes: {from: bridge}
wind: {from: wind}
deck_wind: true
vehicle_wind: true
aero: {from: aero}
deck_set: DECK
air_density_kg_m3: 1.225
force_scale: 1
ramp_s: 2
self_excited: true
damping_ratio: 0.01
dt_s: 0.01
scheme: coupled
end_time_s: 30
approach_length_m: 20
bridge_start: static
mu_c: 0.7
lanes:
  - {name: upwind, deck_set: DECK_UP, eccentricity_m: 0.73, road: {from: road}}
vehicles:
  - {vehicle: {from: truck}, lane: upwind, speed_kmh: -64.4, entry_time_s: 0.5}
monitor_nodes: [21, 22]
