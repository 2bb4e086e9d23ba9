#!/usr/bin/env python3
# %% [markdown]
# # The design workflow on the LNG carrier (docs/design_workflow.md, from Python)
# zigzag -> identify a Nomoto model -> tune the propeller-adaptive PID (IMC) -> run the candidate
# autopilots -> evaluate and rank them. Q-Flex LNG carrier, full scale, 8 kn, 20 % UKC.
# Run from the project root:  .venv/bin/python python/examples/design_workflow.py
# %%
import ftsim

ship = ftsim.Ship.load("config/ships/qflex_lng")

# %% 1. Zigzag 20/20 in shallow water
zz = ftsim.zigzag(ship, speed_kn=8, rudder=20, heading=20, ukc=20)
print(zz)

# %% 2. Identify the first-order Nomoto model (thesis 3.3) from the record in memory
fit = ftsim.identify(zz, model="nomoto1", method="nls")
print(f"K = {fit['K_per_s']:.6f} 1/s, T = {fit['T_s']:.2f} s, RMSE {fit['rmse_deg_s']:.4f} deg/s")

# %% 3. Tune: IMC (thesis 5.3) with beta_c tuned on the 1/75 model, adaptive at the approach rps
n = zz.summary["rps"]
gains = ftsim.tune("imc", K=fit["K_per_s"], T=fit["T_s"], beta=1.5, scale=75, n=n)
print({k: round(gains[k], 4) for k in ("Kp", "Ki", "Kd", "Kpn", "Kin", "Kdn")})

# %% 4. Run the Panama transit (thesis 7.6) with the shipped autopilots, and rank them
names = ["panama_canal", "panama_canal_pmtc1", "panama_canal_fuzzytc"]
runs = [ftsim.run(f"config/scenarios/{s}.xml", ship=ship, duration=2000) for s in names]
for s, r in zip(names, runs):
    print(f"{s}: {r.summary['end_reason']} after {r.summary['sailed_time_s']:.0f} s")

# %% 5. Performance indexes (thesis 5.10.2) and the grey relational ranking (5.10.3)
table = ftsim.evaluate(runs, names=names)
print(table.round(4).to_string(index=False))
