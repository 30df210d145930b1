# Constant deck coefficients instead of an aero step, staggered scheme, bridge at rest.
modes: {from: bridge}
wind: {from: wind}
coefficients: {B_m: 12, D_m: 2.2, CD: 1.2, CL: -0.2, CM: 0.05, dCD_per_rad: 0, dCL_per_rad: 4.0, dCM_per_rad: 1.0}
deck_set: DECK
scheme: staggered
bridge_start: rest
lanes:
  - {name: a, deck_set: DECK, eccentricity_m: -0.5}
vehicles:
  - {vehicle: {from: van}, lane: a, speed_kmh: 80}
