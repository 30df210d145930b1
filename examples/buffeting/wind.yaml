# Wind at the deck nodes of the three-span deck (run from this directory after
# `wvbi modal ../deck/three_span_deck.inp --modes 30 --set DECK -o modes.h5`).
points: {from: modes.h5, set: DECK}
beta_deg: 60
profile: {model: log, z0_m: 0.05, reference_speed_mps: 25, reference_height_m: lowest}
dt_s: 0.01
duration_s: 120
seed: 3
