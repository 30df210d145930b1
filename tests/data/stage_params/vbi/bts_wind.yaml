# A TurbSim .bts field placed on the deck drives the crossing (docs/interop.md).
modes: {from: bridge}
wind: {from: wind}
bts: {x_center_m: 50, beta_deg: 90, z_offset_m: 0, z_m: 12}
coefficients: {B_m: 12, D_m: 2.2, CD: 1.2, CL: -0.2, CM: 0.05, dCD_per_rad: 0, dCL_per_rad: 4.0, dCM_per_rad: 1.0}
deck_set: DECK
lanes:
  - {name: a, deck_set: DECK, eccentricity_m: -0.5}
vehicles:
  - {vehicle: {from: van}, lane: a, speed_kmh: 80}
