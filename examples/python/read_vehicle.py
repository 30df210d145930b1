#!/usr/bin/python3
"""Reads a vehicle model (vehicle.h5, docs/formats.md "Vehicle (HDF5)") with h5py alone,
prints its mass, wheel loads and natural frequencies and plots the frequencies with the DOF
that dominates each mode.

  wvbi vehicle wvbi/vehicle/presets/truck-13dof.yaml -o truck.h5
  examples/python/read_vehicle.py truck.h5 -o truck.png
"""
import argparse

import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

ap = argparse.ArgumentParser()
ap.add_argument("vehicle_h5")
ap.add_argument("-o", "--output", default="vehicle.png")
a = ap.parse_args()

with h5py.File(a.vehicle_h5, "r") as f:
    mass = f["vehicle"].attrs["total_mass_kg"]
    loads = f["vehicle/wheels/static_load"][:]
    freq = f["modes/frequency_hz"][:]
    dominant = f["modes/dominant"].asstr()[:]
    print(f"name {f.attrs['name']}")
    print(f"total_mass_kg {mass:.6f}")
    print(f"static_wheel_loads_n {loads.sum():.6f} (m g = {mass * 9.81:.6f})")
    print(f"f1_hz {freq[0]:.6f}")
fig, ax = plt.subplots(figsize=(8, 4))
ax.bar(range(1, len(freq) + 1), freq)
for k, (fk, d) in enumerate(zip(freq, dominant)):
    ax.text(k + 1, fk, d, rotation=90, ha="center", va="bottom", fontsize=7)
ax.set_xlabel("mode")
ax.set_ylabel("frequency (Hz)")
fig.tight_layout()
fig.savefig(a.output, dpi=100)
print("wrote", a.output)
