#!/usr/bin/env python3
"""Replay every shipped Esso Osaka record (../shared/data/esso_osaka: turning, random, berthing;
never the zigzag tests) through a ship with the current build, and print the error table of
docs/esso_osaka.md (markdown) or --csv.

    python3 tools/esso_replay_table.py [--ship config/ships/esso_osaka_model] [--ftsim build/ftsim]
                                       [--csv FILE] [--out DIR]
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.normpath(os.path.join(ROOT, "..", "shared", "data", "esso_osaka"))
MAPPING = os.path.join(ROOT, "config", "records", "esso_osaka", "replay_mapping.txt")
KEYS = ["rmse_u_m_s", "rmse_v_m_s", "rmse_r_deg_s", "rmse_heading_deg", "max_position_error_m",
        "end_position_error_m"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ship", default=os.path.join(ROOT, "config", "ships", "esso_osaka_model"))
    ap.add_argument("--ftsim", default=os.path.join(ROOT, "build", "ftsim"))
    ap.add_argument("--csv", help="also write the table as CSV here")
    ap.add_argument("--out", help="keep the replay folders under DIR (default: a temp folder)")
    a = ap.parse_args()
    records = []
    for group in ("turning", "random", "berthing"):
        records += sorted(glob.glob(os.path.join(DATA, group, "*.csv")))
    records = [r for r in records if "zigzag" not in os.path.basename(r).lower()]
    if not records:
        sys.exit(f"no records under {DATA}")
    out_root = a.out or tempfile.mkdtemp(prefix="esso_replay_")
    rows = []
    for rec in records:
        name = os.path.splitext(os.path.basename(rec))[0]
        out = os.path.join(out_root, name)
        p = subprocess.run([a.ftsim, "replay", "--ship", a.ship, "--record", rec, "--mapping",
                            MAPPING, "--out", out, "--json", "--no-plot"],
                           capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit(f"replay of {rec} failed ({p.returncode}): {p.stderr}")
        j = json.loads(p.stdout)
        rows.append((os.path.basename(os.path.dirname(rec)), name, j["to_s"] - j["from_s"], j))
    head = ["group", "record", "duration [s]", "RMSE u [m/s]", "RMSE v [m/s]", "RMSE r [deg/s]",
            "RMSE heading [deg]", "max pos. error [m]", "end pos. error [m]"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for g, n, dur, j in rows:
        vals = [f"{j[k]:.3f}" if k != "rmse_heading_deg" else f"{j[k]:.1f}" for k in KEYS]
        vals[4] = f"{j['max_position_error_m']:.1f}"
        vals[5] = f"{j['end_position_error_m']:.1f}"
        print(f"| {g} | {n} | {dur:.0f} | " + " | ".join(vals) + " |")
    if a.csv:
        with open(a.csv, "w") as f:
            f.write("group,record,duration_s," + ",".join(KEYS) + "\n")
            for g, n, dur, j in rows:
                f.write(f"{g},{n},{dur:.1f}," + ",".join(f"{j[k]:.6g}" for k in KEYS) + "\n")


if __name__ == "__main__":
    main()
