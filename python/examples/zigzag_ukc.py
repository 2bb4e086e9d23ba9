#!/usr/bin/env python3
# %% [markdown]
# # Zigzag of the Q-Flex LNG carrier at four under-keel clearances
# The 20/5 zigzag at 8 kn (thesis 7.3) in water of 100 %, 50 %, 35 % and 20 % UKC
# (h = T (1 + UKC/100)): in shallower water this ship overshoots less
# (first overshoot 6.07 deg at 100 % UKC, 3.92 deg at 20 %, as printed below) and its period is
# shorter. Needs matplotlib (pip install "ftsim-ship[plot]"). Run from the project root:
#     .venv/bin/python python/examples/zigzag_ukc.py      -> out/python/zigzag_ukc.png
# %%
import os

import matplotlib

matplotlib.use("Agg")  # a file, no window (delete this line in a notebook)
import matplotlib.pyplot as plt
import pandas as pd

import ftsim

ship = ftsim.Ship.load("config/ships/qflex_lng")
ukcs = [100, 50, 35, 20]
runs = {u: ftsim.zigzag(ship, speed_kn=8, rudder=20, heading=5, ukc=u) for u in ukcs}

# %% The KPIs side by side (the keys of summary.json)
keys = ["first_overshoot_deg", "second_overshoot_deg", "period_s"]
kpis = pd.DataFrame({f"UKC {u} %": {k: r.kpis[k] for k in keys} for u, r in runs.items()}).T
print(kpis.astype(float).round(2))

# %% Heading change and rudder against time
fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(9, 6))
for u, r in runs.items():
    t = r.trajectory
    ax1.plot(t["time"], t["heading_change"], label=f"UKC {u} %")
    ax2.plot(t["time"], t["rudder1"], label=f"UKC {u} %")
units = runs[ukcs[0]].trajectory.attrs["units"]
ax1.set_ylabel(f"heading change [{units['heading_change']}]")
ax2.set_ylabel(f"rudder [{units['rudder1']}]")
ax2.set_xlabel(f"time [{units['time']}]")
ax1.legend()
ax1.set_title(f"{ship.name}: 20/5 zigzag at 8 kn")
os.makedirs("out/python", exist_ok=True)
fig.savefig("out/python/zigzag_ukc.png", dpi=100)
print("wrote out/python/zigzag_ukc.png")
