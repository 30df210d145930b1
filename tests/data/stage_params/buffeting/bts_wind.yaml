# The buffeting response to a TurbSim .bts field placed on the deck (docs/interop.md).
modes: {from: bridge}
wind: {from: wind}
bts: {x_center_m: 50, beta_deg: 90, z_offset_m: 0, z_m: 12}
coefficients: {B_m: 20, D_m: 3, CD: 1.2, CL: -0.3, CM: 0.05, dCD_per_rad: 0.5, dCL_per_rad: 4.5, dCM_per_rad: 1.1}
deck_set: DECK
