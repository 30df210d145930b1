#!/usr/bin/python3
"""Reads the deck aerodynamic coefficients (aero.h5, docs/formats.md "Deck aerodynamic
coefficients (HDF5)") with h5py alone, prints each section's coefficients at its reference
angle alpha_s and plots C_D, C_L, C_M against the angle of attack (table points and fit).

  wvbi aero examples/aero/three_sections.yaml -o aero.h5
  examples/python/read_aero.py aero.h5 -o aero.png
"""
import argparse

import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

ap = argparse.ArgumentParser()
ap.add_argument("aero_h5")
ap.add_argument("-o", "--output", default="aero.png")
a = ap.parse_args()

fig, axes = plt.subplots(1, 3, figsize=(11, 3.5))
with h5py.File(a.aero_h5, "r") as f:
    print("section,B_m,D_m,angles,alpha_s_deg,CD,CL,CM,dCL_per_rad")
    for name in f["sections/names"].asstr()[:]:
        s = f["sections/" + name]
        at = s["at_alpha_s"].attrs          # what buffeting and vbi use for this section
        print(f"{name},{s.attrs['B_m']:.6g},{s.attrs['D_m']:.6g},{len(s['alpha_deg'])},"
              f"{s.attrs['alpha_s_deg']:.6g},{at['CD']:.6f},{at['CL']:.6f},{at['CM']:.6f},"
              f"{at['dCL_per_rad']:.6f}")
        for ax, c in zip(axes, ("CD", "CL", "CM")):
            ax.plot(s["alpha_deg"][:], s[c][:], "o", ms=3, label=f"{name} table")
            ax.plot(s["fit/alpha_deg"][:], s["fit/" + c][:], lw=1, label=f"{name} fit")
            ax.set_xlabel("angle of attack (deg)")
            ax.set_ylabel(c)
axes[0].legend(fontsize=7)
fig.tight_layout()
fig.savefig(a.output, dpi=100)
print("wrote", a.output)
