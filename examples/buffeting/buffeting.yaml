# Buffeting response of the three-span deck without vehicles (docs/buffeting.md):
#   cd examples/buffeting
#   wvbi modal ../deck/three_span_deck.inp --modes 30 --set DECK -o modes.h5
#   wvbi wind wind.yaml -o wind.h5
#   wvbi buffeting buffeting.yaml -o response.h5 --csv response
# The coefficients are example values for a box girder (not from a publication).
modes: {from: modes.h5}
wind: {from: wind.h5}
coefficients: {B_m: 12, D_m: 2.2, CD: 1.1, CL: -0.25, CM: 0.04, dCD_per_rad: 0.3,
               dCL_per_rad: 4.5, dCM_per_rad: 1.1}
deck_set: DECK
damping_ratio: 0.01
ramp_s: 10
monitor: {nodes: [21]}
