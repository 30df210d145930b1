#!/usr/bin/python3
"""Reads a vbi run (run.h5, docs/formats.md "VBI run (HDF5)") with h5py alone, prints each
vehicle's peak risk ratios of Eq. (28) on the deck and plots them along the vehicle's path.

  wvbi run examples/vbi/crossing.yaml    # then the crossing step's output (wvbi status --paths)
  examples/python/read_vbi.py run.h5 -o risk.png
"""
import argparse

import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

ap = argparse.ArgumentParser()
ap.add_argument("run_h5")
ap.add_argument("-o", "--output", default="risk.png")
a = ap.parse_args()

fig, ax = plt.subplots(figsize=(8, 4))
with h5py.File(a.run_h5, "r") as f:
    print("vehicle,name,eta_o_peak,eta_s_peak,eta_y_peak,lift_off")
    for i in range(int(f.attrs["num_vehicles"])):
        v = f[f"vehicles/{i}"]
        on = v["on_deck"][:] == 1                       # peaks are taken on the deck
        peaks = [v[e][:][on].max() for e in ("eta_o", "eta_s", "eta_y")]
        print(f"{i},{v.attrs['name']},{peaks[0]:.9e},{peaks[1]:.9e},{peaks[2]:.9e},{v.attrs['lift_off']}")
        for e in ("eta_o", "eta_s", "eta_y"):
            ax.plot(v["x_ref_m"][:], v[e][:], lw=0.8, label=f"{v.attrs['name']} {e}")
ax.axhline(1.0, color="k", lw=0.5)
ax.set_xlabel("x of the vehicle (m)")
ax.set_ylabel("risk ratio (Eq. 28)")
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(a.output, dpi=100)
print("wrote", a.output)
