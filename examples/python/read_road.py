#!/usr/bin/python3
"""Reads a road profile (road.h5, docs/formats.md "Road profiles (HDF5)") with h5py alone,
prints the root-mean-square elevation of each wheel line and plots both lines along x.

  wvbi road examples/road/class_a.yaml -o road.h5
  examples/python/read_road.py road.h5 -o road.png
"""
import argparse

import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("road_h5")
ap.add_argument("-o", "--output", default="road.png")
a = ap.parse_args()

fig, ax = plt.subplots(figsize=(9, 3.5))
with h5py.File(a.road_h5, "r") as f:
    x, y, r = f["x"][:], f["y"][:], f["r"][:]          # r: 2 x M, SP z (+ up)
    print(f"samples {len(x)} x_m [{x[0]:.3f}, {x[-1]:.3f}]")
    for line in range(2):
        print(f"line {line} y_m {y[line]:.4f} rms_m {np.sqrt(np.mean(r[line] ** 2)):.9e}")
        ax.plot(x, 1e3 * r[line], lw=0.6, label=f"wheel line {line} (y = {y[line]:.2f} m)")
    ax.axvspan(f.attrs["deck_x_start_m"], f.attrs["deck_x_end_m"], color="0.9", label="deck")
ax.set_xlabel("x (m)")
ax.set_ylabel("elevation (mm)")
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(a.output, dpi=100)
print("wrote", a.output)
