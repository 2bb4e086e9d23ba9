#!/usr/bin/env python3
"""Writes config/calibration/qflex_lng.xml, the calibration spec of the Q-Flex LNG carrier, from
the recorded tank tests in config/calibration/recorded/ (Tables 6.8, 6.10 and 6.16 of the thesis):
every recorded case is a target. Run from the project root:

    python3 tools/qflex_calibration_spec.py

The parameters, weights and tolerances are set here (and explained in the spec's header comment);
tests/unit/test_calibration_spec.cpp checks that the spec's targets are exactly the recorded values.
"""
import csv
import os

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
REC = os.path.join(ROOT, "config", "calibration", "recorded")
OUT = os.path.join(ROOT, "config", "calibration", "qflex_lng.xml")

# UKC % -> the T/h columns the stage scales (100 % also takes the deep-water column).
STAGES = [(100, "2.0", "T/h=0 T/h=0.5"), (35, "1.35", "T/h=0.7407"),
          (20, "1.2", "T/h=0.8333"), (10, "1.1", "T/h=0.9091")]

# name, file, table, rows, lower, upper. The current factors of a stage start the fit.
PARAMETERS = [
    ("resistance", "hull.xml", "X_beta", "all", 0.3, 4),
    ("sway", "hull.xml", "Y_beta", "all", 0.1, 5),
    ("yaw_drift", "hull.xml", "N_beta", "all", 0.2, 5),
    ("yaw_damping", "hull.xml", "N_gamma", "all", 0.2, 5),
    ("rudder", "ship.xml", "C_N", "all", 0.3, 3),
    ("sway_yaw", "hull.xml", "Y_gamma", "all", 0.2, 5),
    ("yaw_coupling", "hull.xml", "N_chi", "all", 0.1, 5),
    # Amplitude dependence: the slope of N_gamma at small gamma (the 10/2.5 zigzags turn at about
    # half the yaw rate of the 20/5 ones), fading to 1 at |gamma| = 12 deg.
    ("yaw_damping_small", "hull.xml", "N_gamma", "taper:12", 0.2, 5),
    # Speed effect (issue 15 item 2): N_gamma and N_beta times a factor linear in Fn_h, 1 at
    # Fn_h = 0.1, free at Fn_h = 0.4 (clamped outside).
    ("yaw_damping_speed", "hull.xml", "N_gamma_speed_factor", "at:0.4", 0.3, 3),
    ("yaw_drift_speed", "hull.xml", "N_beta_speed_factor", "at:0.4", 0.3, 3),
]
# Initial values: the factors of the first fit on every recorded case (this session, without the
# speed-trend targets), so that the fit refines it; see the git history of config/ships/qflex_lng.
INITIAL = dict(
    resistance_100=0.863, sway_100=0.4194, yaw_drift_100=0.8624,
    yaw_damping_100=1.2325, rudder_100=0.5827, sway_yaw_100=0.4247,
    yaw_coupling_100=1.3829, yaw_damping_small_100=0.2, yaw_damping_speed_100=0.8301,
    yaw_drift_speed_100=1.0874, resistance_35=1.4915, sway_35=0.9067,
    yaw_drift_35=0.8891, yaw_damping_35=1.0729, rudder_35=0.5422,
    sway_yaw_35=1.2062, yaw_coupling_35=2.5424, yaw_damping_small_35=0.327,
    yaw_damping_speed_35=1.2783, yaw_drift_speed_35=1.2635, resistance_20=1.7342,
    sway_20=1.235, yaw_drift_20=0.5992, yaw_damping_20=1.188,
    rudder_20=0.4952, sway_yaw_20=1.4648, yaw_coupling_20=4.9996,
    yaw_damping_small_20=0.5818, yaw_damping_speed_20=0.884, yaw_drift_speed_20=1.4162,
    resistance_10=2.1472, sway_10=0.8189, yaw_drift_10=0.3148,
    yaw_damping_10=0.6611, rudder_10=0.5459, sway_yaw_10=0.4299,
    yaw_coupling_10=5, yaw_damping_small_10=0.6186, yaw_damping_speed_10=0.9763,
    yaw_drift_speed_10=1.2989,)
SPEED_FACTORS = [("hull.xml", "N_gamma", "0.1 0.4"), ("hull.xml", "N_beta", "0.1 0.4")]

# Weights and tolerances (issue 15 item 3): overshoots +-0.75 deg, K and T of the 20/5 zigzags
# +-10 %, of the 10/2.5 zigzags +-15 %, self-propulsion rates +-5 %.
W_RPS, TOL_RPS = 1, 0.05
W_OS, TOL_OS = 2, 0.75
W_2005, TOL_2005 = 1, 0.10
W_1025, TOL_1025 = 0.5, 0.15
# Speed trend (issue 15 item 2, thesis 6.7): K'(8 kn) / K'(4 kn) and T'(8 kn) / T'(4 kn) of each
# 20/5 zigzag (K' = K L/U, T' = T U/L), derived from the recorded K and T, +-0.05.
W_TREND, TOL_TREND = 2, 0.05


def rows(name):
    with open(os.path.join(REC, name)) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def main():
    sp, os_, nom = rows("lng_self_propulsion.csv"), rows("lng_zigzag_overshoots.csv"), rows(
        "lng_zigzag_nomoto.csv")
    head = """<?xml version="1.0"?>
<!-- Calibration of the Q-Flex LNG carrier against the FHR tank tests (thesis chapter 6). Written by
       python3 tools/qflex_calibration_spec.py   (do not edit by hand)
     and run with
       build/ftsim calibrate config/calibration/qflex_lng.xml
     which writes config/ships/qflex_lng byte for byte (tools/check_calibration.sh, CTest
     CalibrationReproducible).
     Targets: EVERY recorded case (MODEL scale 1/75, config/calibration/recorded/): Table 6.8
     self-propulsion rates (rps +-5 %), Table 6.10 20/5 overshoots at 8 kn (+-0.75 deg, weight 2),
     Table 6.16 Nomoto K and T of the +20/5, -20/5 (+-10 %, weight 1), +10/2.5 and -10/2.5 zigzags
     (+-15 %, weight 0.5) at 4, 6 and 8 kn; and the speed trend of the nondimensional K' = K L/U
     and T' = T U/L of each 20/5 zigzag, K'(8 kn)/K'(4 kn) and T'(8 kn)/T'(4 kn) from the recorded
     values (+-0.05, weight 2; thesis 6.7). ref_speed 0: not a ratio target.
     Parameters per depth (the T/h column(s) of that UKC; the deep-water column T/h=0 takes the
     factors of h/T = 2.0): scale factors on table groups of the base (uncalibrated) ship
     config/ships/qflex_lng_base: resistance X_beta, sway Y_beta, Munk/yaw-drift N_beta, yaw
     damping N_gamma, rudder normal force C_N, sway force in yaw Y_gamma, drift-yaw coupling
     N_chi; the small-angle slope of N_gamma (rows taper:12, the amplitude dependence the 10/2.5
     tests show); and two speed factors linear in the depth Froude number (N_gamma and N_beta, 1 at
     Fn_h = 0.1, fitted at Fn_h = 0.4), so that K' = K L/U and T' = T U/L can change with speed as
     Table 6.16 shows. The optimiser works in ln(factor) with a weak prior (prior_weight) towards
     the base ship, which picks one point in the directions the targets cannot separate (the report's
     identifiability section). The steering dead time (0.8 s model scale) is not fitted: it comes
     from the recorded data (tools/qflex_lng_steering_delay.py) and is part of the base ship. -->
<calibration name="Q-Flex LNG carrier vs FHR tank tests (Tables 6.8, 6.10, 6.16, every case)">
  <coeff name="base_ship" type="string" value="../ships/qflex_lng_base"/>
  <coeff name="output_ship" type="string" value="../ships/qflex_lng"/>
  <coeff name="report" type="string" value="../ships/qflex_lng/calibration_report.md"/>
  <coeff name="scale" value="75" comment="model scale of the recorded data (Froude scaling)"/>
  <coeff name="algorithm" type="string" value="LN_BOBYQA"/>
  <coeff name="max_evaluations" value="240"/>
  <coeff name="rel_tolerance" value="0.0005"/>
  <coeff name="prior_weight" value="0.01"/>
  <coeff name="zigzag_executes" value="4"/>
"""
    out = [head]
    for f, t, fn in SPEED_FACTORS:
        out.append(f'  <speed_factor file="{f}" table="{t}" Fn_h="{fn}"/>\n')
    for ukc, ht, cols in STAGES:
        out.append(f'  <stage name="UKC {ukc} % (h/T {ht})" ukc="{ukc}">\n')
        out.append('    <table name="parameters">\n      <col name="name" type="string"/><col name="file" type="string"/><col name="table" type="string"/><col name="columns" type="string"/><col name="rows" type="string"/><col name="lower"/><col name="upper"/><col name="initial"/>\n')
        for name, file, table, sel, lo, hi in PARAMETERS:
            # (kept 10 % inside the bounds: the optimiser's first steps need room on both sides)
            init = min(max(INITIAL.get(f"{name}_{ukc}", 1), 1.1 * lo), hi / 1.1)
            init = float(f"{init:.4g}")
            out.append(f"      <row>{name}_{ukc}; {file}; {table}; {cols}; {sel}; {lo}; {hi}; {init}</row>\n")
        out.append("    </table>\n")
        out.append('    <table name="targets">\n      <col name="kind" type="string"/><col name="speed" unit="kn"/><col name="ref_speed" unit="kn"/><col name="zigzag" type="string"/><col name="value"/><col name="weight"/><col name="tolerance"/><col name="tolerance_type" type="string"/>\n')
        for r in sp:
            if int(r["ukc_pct"]) == ukc:
                out.append(f"      <row>self_propulsion; {r['speed_kn_full']}; 0; -; {r['rps_model']}; {W_RPS}; {TOL_RPS}; relative</row>\n")
        for r in os_:
            if int(r["ukc_pct"]) == ukc:
                z = "+" + r["manoeuvre"]
                out.append(f"      <row>overshoot1; {r['speed_kn_full']}; 0; {z}; {r['first_overshoot_deg']}; {W_OS}; {TOL_OS}; absolute</row>\n")
                out.append(f"      <row>overshoot2; {r['speed_kn_full']}; 0; {z}; {r['second_overshoot_deg']}; {W_OS}; {TOL_OS}; absolute</row>\n")
        for r in nom:
            if int(r["ukc_pct"]) != ukc:
                continue
            small = "10/2.5" in r["manoeuvre"]
            w, tol = (W_1025, TOL_1025) if small else (W_2005, TOL_2005)
            for kind, col in (("nomoto_K", "K_model_per_s"), ("nomoto_T", "T_model_s")):
                out.append(f"      <row>{kind}; {r['speed_kn_full']}; 0; {r['manoeuvre']}; {r[col]}; {w}; {tol}; relative</row>\n")
        by = {(r["speed_kn_full"], r["manoeuvre"]): r for r in nom if int(r["ukc_pct"]) == ukc}
        for m in ("+20/5", "-20/5"):
            hi, lo = by[("8", m)], by[("4", m)]
            k_ratio = float(hi["K_model_per_s"]) / float(lo["K_model_per_s"]) * 4 / 8
            t_ratio = float(hi["T_model_s"]) / float(lo["T_model_s"]) * 8 / 4
            out.append(f"      <row>nomoto_K_ratio; 8; 4; {m}; {k_ratio:.4f}; {W_TREND}; {TOL_TREND}; absolute</row>\n")
            out.append(f"      <row>nomoto_T_ratio; 8; 4; {m}; {t_ratio:.4f}; {W_TREND}; {TOL_TREND}; absolute</row>\n")
        out.append("    </table>\n  </stage>\n")
    out.append("</calibration>\n")
    with open(OUT, "w") as f:
        f.write("".join(out))
    print("wrote", os.path.relpath(OUT, ROOT))


if __name__ == "__main__":
    main()
