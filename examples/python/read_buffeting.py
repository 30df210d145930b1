#!/usr/bin/python3
"""Reads a buffeting response (response.h5, docs/formats.md "Buffeting response (HDF5)") with
h5py alone, prints the standard deviation of the deck motion at each monitor node and plots the
peak envelope of p (lateral) and h (vertical) along the deck (paper Fig. 14).

  wvbi buffeting examples/buffeting/buffeting.yaml -o response.h5
  examples/python/read_buffeting.py response.h5 -o response.png
"""
import argparse

import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

ap = argparse.ArgumentParser()
ap.add_argument("response_h5")
ap.add_argument("-o", "--output", default="response.png")
a = ap.parse_args()

with h5py.File(a.response_h5, "r") as f:
    t0 = f.attrs["statistics_from_s"]
    keep = f["t"][:] >= t0                              # the statistics window
    print("node,x_m,std_p_m,std_h_m,std_alpha_rad")
    for k, node in enumerate(f["monitor/node_id"][:]):
        p, h, al = (f[f"monitor/displacement/{d}"][k][keep] for d in ("p", "h", "alpha"))
        print(f"{node},{f['monitor/x'][k]:.3f},{p.std():.9e},{h.std():.9e},{al.std():.9e}")
    x = f["envelope/x"][:]
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(x, 1e3 * f["envelope/p/peak"][:], label="peak p (lateral)")
    ax.plot(x, 1e3 * f["envelope/h/peak"][:], label="peak h (vertical)")
ax.set_xlabel("x along the deck (m)")
ax.set_ylabel("peak displacement (mm)")
ax.legend()
fig.tight_layout()
fig.savefig(a.output, dpi=100)
print("wrote", a.output)
