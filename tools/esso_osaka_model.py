#!/usr/bin/env python3
"""Write config/ships/esso_osaka_model/ship.xml: a 3-DOF MMG model (Yasukawa & Yoshimura 2015)
of the 3.0 m Esso Osaka model of FRT-DS-ESSO, with every coefficient from an empirical formula
for the particulars in ../shared/data/esso_osaka/README.md. docs/esso_osaka.md lists each formula
and its source; this script is the one place they are evaluated.

    python3 tools/esso_osaka_model.py            # (re)write the ship file
    python3 tools/esso_osaka_model.py --print    # the coefficients only
"""
import argparse
import math
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Particulars (model), ../shared/data/esso_osaka/README.md.
L, B, d, DP, AR = 3.0, 0.489, 0.201, 0.084, 0.0106
MASS, XG, CB = 244.6, 0.094, 0.830
A_TRANS, A_LAT = 0.135, 0.520
RHO = 1000.0  # fresh water (the pond); MASS / (CB L B d) = 999 kg/m3 agrees
# Windage: Blendermann (1994) type "tanker, loaded" (Fossen 2021, Table 10.1): CD_t, CD_l,AF at
# head (gamma < 90 deg) and stern (gamma > 90 deg) wind, cross-force parameter delta. The
# centroid of A_LAT is not in the README: S_L = 0 (the lateral area of a loaded tanker is mostly
# the freeboard strip over the whole length). L_oa is not in the README either: L_pp is used.
WIND_CDT, WIND_CDL_BOW, WIND_CDL_STERN, WIND_DELTA = 0.70, 0.90, 0.55, 0.40
WIND_SL = 0.0
WIND_STEP_DEG = 5
NU = 1.14e-6  # kinematic viscosity of fresh water at 15 C (ITTC 2011 fresh-water table)


def coefficients():
    c = {}
    k = 2 * d / L  # Kijima's aspect ratio 2d/L
    cbl = CB * B / L
    cdb = CB * d / B
    ddb = d * (1 - CB) / B
    m_nd = MASS / (0.5 * RHO * L * L * d)  # m' (Y&Y nondimensionalisation)
    c["m'"] = m_nd
    # Added masses: Clarke et al. (1983) strip-theory regressions, converted from 0.5 rho L^3 /
    # 0.5 rho L^5 to Y&Y's 0.5 rho L^2 d / 0.5 rho L^4 d (times L/d).
    c["my"] = math.pi * (d / L) * (1 + 0.16 * CB * B / d - 5.1 * (B / L) ** 2)
    c["Jz"] = math.pi * (d / L) * (1 / 12 + 0.017 * CB * B / d - 0.33 * B / L)
    # m_x: no regression in Clarke; the KVLCC2 ratio m'_x / m' = 0.022 / 0.293 of Y&Y (2015).
    c["mx"] = 0.022 / 0.293 * m_nd
    # Resistance: ITTC-57 friction line, form factor 1 + k = 1.30 (full hull), no wave part
    # (Fn < 0.1), wetted surface S = 1.7 L d + C_B L B (Mumford), at the records' typical 0.4 m/s.
    u_ref = 0.4
    re = u_ref * L / NU
    cf = 0.075 / (math.log10(re) - 2) ** 2
    S = 1.7 * L * d + CB * L * B
    c["R0"] = 1.30 * cf * S / (L * d)
    # Hull derivatives: Kijima et al. (1990), even keel. Linear terms as published; the |beta|beta
    # and |r|r terms of Kijima's second-order form are carried into Y&Y's cubic form by the
    # least-squares equivalent of |x| x ~ c x^3 over 0 <= x <= x_max (c = 7 / (6 x_max)), with
    # x_max = 0.4 for v' and 0.6 for r' (docs/esso_osaka.md). beta = -v' (Y&Y eq. 5).
    cv, cr = 7 / (6 * 0.4), 7 / (6 * 0.6)
    c["Xvv"] = 1.15 * cbl - 0.18
    c["Xvr"] = c["my"] - 1.91 * cbl + 0.08
    c["Xrr"] = (-0.0027 + 0.0076 * cdb) * L / d
    c["Xvvvv"] = -6.68 * cbl + 1.1
    c["Yv"] = -(0.5 * math.pi * k + 1.4 * cbl)
    c["Yr"] = m_nd + c["mx"] - 1.5 * cbl
    c["Yvvv"] = -(2.5 * ddb + 0.5) * cv
    c["Yvvr"] = 1.5 * cdb - 0.65
    c["Yvrr"] = -(5.95 * ddb)
    c["Yrrr"] = (0.343 * cdb - 0.07) * cr
    c["Nv"] = -k
    c["Nr"] = -0.54 * k + k * k
    c["Nvvv"] = -(-0.96 * ddb + 0.066) * cv
    c["Nvvr"] = -(57.5 * cbl**2 - 18.4 * cbl + 1.6)
    c["Nvrr"] = 0.5 * cdb - 0.05
    c["Nrrr"] = (0.5 * cbl - 0.09) * cr
    # Propeller: Taylor's wake w = 0.5 C_B - 0.05; thrust deduction t = 0.6 w (single screw,
    # Schoenherr-type); open water K_T(J) and the wake-change constants C1, C2: Y&Y's KVLCC2
    # values (no open-water data of the Esso Osaka model propeller are in the data set).
    c["w_P0"] = 0.5 * CB - 0.05
    c["t_P"] = 0.6 * c["w_P0"]
    # Rudder: Kijima et al. (1990): 1 - t_R = 0.28 C_B + 0.55, a_H = 0.627 C_B - 0.153,
    # x'_H = -0.45; Fujii's lift slope f_alpha = 6.13 L / (L + 2.25) of the aspect ratio
    # L = H_R^2 / A_R, span H_R = 0.76 d (the KVLCC2 ratio, no span in the data); epsilon, kappa,
    # l'_R, gamma_R: Y&Y's KVLCC2 values.
    c["H_R"] = 0.76 * d
    lam = c["H_R"] ** 2 / AR
    c["f_alpha"] = 6.13 * lam / (lam + 2.25)
    c["t_R"] = 1 - (0.28 * CB + 0.55)
    c["a_H"] = 0.627 * CB - 0.153
    c["x_H"] = -0.45
    c["S_wet"] = S
    c["Re"] = re
    return c


def windage(g):
    """Blendermann (1994) wind coefficients at the apparent wind angle g (rad, 0..pi, coming
    FROM, positive from starboard) in ftsim's body-axis signs (X forward, Y starboard, N bow to
    starboard; src/model/wind_component.cpp):
      C_X = -CD_l,AF cos g / D,  C_Y = -CD_t sin g / D,  C_N = (s_L / L - 0.18 (g - pi/2)) C_Y,
      D = 1 - delta/2 (1 - CD_l / CD_t) sin^2(2 g),  CD_l = CD_l,AF A_F / A_L
    (Fossen 2021, section 10.1, whose angle is positive from port: C_Y and C_N change
    sign). Forces X = q A_F C_X, Y = q A_L C_Y, N = q A_L L C_N with q = 1/2 rho_a V_a^2."""
    cdl_af = WIND_CDL_BOW if g <= 0.5 * math.pi else WIND_CDL_STERN
    cdl = cdl_af * A_TRANS / A_LAT
    den = 1 - 0.5 * WIND_DELTA * (1 - cdl / WIND_CDT) * math.sin(2 * g) ** 2
    cx = -cdl_af * math.cos(g) / den
    cy = -WIND_CDT * math.sin(g) / den
    cn = (WIND_SL / L - 0.18 * (g - 0.5 * math.pi)) * cy
    return cx, cy, cn


def windage_rows():
    rows = []
    for a in range(0, 181, WIND_STEP_DEG):
        cx, cy, cn = windage(math.radians(a))
        cx, cy, cn = (0.0 if abs(x) < 5e-6 else x for x in (cx, cy, cn))  # no "-0.00000"
        rows.append(f"      <row>{a}; {cx:.5f}; {cy:.5f}; {cn:.5f}</row>")
    return "\n".join(rows)


def fmt(x):
    return f"{x:.6g}"


def ship_xml(c):
    volume = MASS / RHO
    cwp = (1 + 2 * CB) / 3
    aw = cwp * L * B
    kg = 0.894 * d  # KVLCC2 KG / T (SIMMAN 2008: 18.6 / 20.8)
    gmt = 0.098 * B  # KVLCC2 GM_T / B (SIMMAN 2008: 5.71 / 58)
    bml = 0.075 * cwp**2 * L * L / (CB * d)
    h = c["H_R"]
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<!--
  Esso Osaka, 3.0 m free-running model of FRT-DS-ESSO (Osaka University, NAOE-5thLab), MMG
  standard method. GENERATED by tools/esso_osaka_model.py: edit the script, not this file.
  Every coefficient comes from an empirical formula for the particulars of
  ../shared/data/esso_osaka/README.md (no fit to the records); docs/esso_osaka.md gives each formula
  and its source, and the replay errors of this ship on every shipped record.

  Data: Wakita K. et al. (2022) J Mar Sci Technol, doi 10.1007/s00773-021-00867-1; Miyauchi Y. et al.
  (2022) J Mar Sci Technol, doi 10.1007/s00773-022-00889-3; licence CC BY-NC-SA 4.0.
  [YY15] Yasukawa H, Yoshimura Y (2015) J Mar Sci Technol 20:37-52 (the model, KVLCC2 values).
  [K90]  Kijima K, Katsuno T, Nakiri Y, Furukawa Y (1990) On the manoeuvring performance of a
         ship with the parameter of loading condition. J Soc Nav Archit Jpn 168:141-148.
  [C83]  Clarke D, Gedling P, Hine G (1983) The application of manoeuvring criteria in hull
         design using linear theory. Trans RINA 125:45-68 (added masses).
  [B94]  Blendermann W (1994) Parameter identification of wind loads on ships. J Wind Eng Ind
         Aerodyn 51:339-351; the type parameters as tabulated in Fossen T I (2021) Handbook of
         Marine Craft Hydrodynamics and Motion Control, 2nd ed., Wiley, section 10.1 (windage).
-->
<ship name="Esso Osaka (MMG, 3.0 m model, empirical)">
  <coeff name="provenance" type="string"
         value="Esso Osaka 3.0 m model of the FRT-DS-ESSO free-running tests (Wakita et al. 2022; Miyauchi et al. 2022; CC BY-NC-SA 4.0). MMG model of Yasukawa and Yoshimura (2015); hull derivatives from Kijima et al. (1990), added masses from Clarke et al. (1983), resistance from ITTC-57, propeller open water and wake/flow-straightening constants borrowed from Y&amp;Y's KVLCC2, windage of Blendermann (1994) for a loaded tanker (docs/esso_osaka.md, tools/esso_osaka_model.py). Not fitted to the records."/>

  <particulars>
    <coeff name="accept_implausible" type="string" value="max_rate" comment="a replay rig, not a steering gear: the gear must not limit the recorded rudder angle (docs/replay.md), so the rate is far above any real gear's"/>
    <coeff name="Lpp" unit="m" type="real" value="{fmt(L)}" comment="data README"/>
    <coeff name="B" unit="m" type="real" value="{fmt(B)}" comment="data README"/>
    <coeff name="T" unit="m" type="real" value="{fmt(d)}" comment="data README, even keel"/>
    <coeff name="volume" unit="m3" type="real" value="{fmt(volume)}" comment="mass 244.6 kg / rho (C_B L B d = 0.2447 m3 with C_B 0.830)"/>
    <coeff name="rho" unit="kg/m3" type="real" value="{fmt(RHO)}" comment="fresh water (pond)"/>
    <coeff name="xG" unit="m" type="real" value="{fmt(XG)}" comment="data README, forward of midship"/>
    <coeff name="KG" unit="m" type="real" value="{fmt(kg)}" comment="estimate: KVLCC2 KG/T = 0.894 (SIMMAN 2008); sets only the small roll"/>
    <coeff name="kxx" unit="m" type="real" value="{fmt(0.40 * B)}" comment="estimate 0.40 B"/>
    <coeff name="kyy" unit="m" type="real" value="{fmt(0.25 * L)}" comment="estimate 0.25 L"/>
    <coeff name="kzz" unit="m" type="real" value="{fmt(0.25 * L)}" comment="[YY15] usual k_zz = 0.25 L"/>
    <coeff name="Aw" unit="m2" type="real" value="{fmt(aw)}" comment="C_WP = (1 + 2 C_B)/3 (Schneekluth and Bertram 1998)"/>
    <coeff name="GM_T" unit="m" type="real" value="{fmt(gmt)}" comment="estimate: KVLCC2 GM_T/B = 0.098 (SIMMAN 2008)"/>
    <coeff name="GM_L" unit="m" type="real" value="{fmt(bml)}" comment="BM_L = 0.075 C_WP^2 L^2/(C_B T) (Murray-type); sets only the pitch period"/>
    <coeff name="scale" type="real" value="1"/>
  </particulars>

  <!-- Rudder: A_R from the README; span 0.76 T (KVLCC2 ratio, assumption); x_R = -0.5 L [YY15].
       The records move the rudder up to 410 deg/s between samples (a 35 deg step within one
       0.1 s sample): the gear rate is set so that a replay applies the recorded angle. -->
  <rudder id="1">
    <coeff name="x" unit="m" type="real" value="{fmt(-0.5 * L)}"/>
    <coeff name="y" unit="m" type="real" value="0"/>
    <coeff name="z" unit="m" type="real" value="{fmt(d - h / 2)}"/>
    <coeff name="area" unit="m2" type="real" value="{fmt(AR)}"/>
    <coeff name="span" unit="m" type="real" value="{fmt(h)}"/>
    <coeff name="max_angle" unit="deg" type="real" value="40.0" comment="the records reach -39.8 deg"/>
    <coeff name="max_rate" unit="deg/s" type="real" value="600.0" comment="above the records' fastest change"/>
  </rudder>

  <!-- Propeller: D_P from the README, x_P = -0.48 L [YY15]; right-handed (assumption). The
       records run -20 .. 20 rps (berthing astern). No engine rate limit (the record's rate is
       applied). -->
  <propeller id="1">
    <coeff name="x" unit="m" type="real" value="{fmt(-0.48 * L)}"/>
    <coeff name="y" unit="m" type="real" value="0"/>
    <coeff name="z" unit="m" type="real" value="0"/>
    <coeff name="diameter" unit="m" type="real" value="{fmt(DP)}"/>
    <coeff name="max_rps" unit="rps" type="real" value="25"/>
    <coeff name="handedness" type="string" value="right"/>
  </propeller>

  <!-- Hull [K90] (derivatives), [C83] (m_y, J_z), ITTC-57 (R_0); nondimensional as in [YY15]. -->
  <component type="mmg_hull">
    <coeff name="R0" type="real" value="{fmt(c['R0'])}" comment="ITTC-57 C_F at Re {c['Re']:.3g}, 1+k = 1.30, S = {c['S_wet']:.3f} m2"/>
    <coeff name="Xvv" type="real" value="{fmt(c['Xvv'])}"/>
    <coeff name="Xvr" type="real" value="{fmt(c['Xvr'])}"/>
    <coeff name="Xrr" type="real" value="{fmt(c['Xrr'])}"/>
    <coeff name="Xvvvv" type="real" value="{fmt(c['Xvvvv'])}"/>
    <coeff name="Yv" type="real" value="{fmt(c['Yv'])}"/>
    <coeff name="Yr" type="real" value="{fmt(c['Yr'])}"/>
    <coeff name="Yvvv" type="real" value="{fmt(c['Yvvv'])}" comment="K90 Y_bb |b|b as a cubic (x_max 0.4)"/>
    <coeff name="Yvvr" type="real" value="{fmt(c['Yvvr'])}"/>
    <coeff name="Yvrr" type="real" value="{fmt(c['Yvrr'])}"/>
    <coeff name="Yrrr" type="real" value="{fmt(c['Yrrr'])}" comment="K90 Y_rr |r|r as a cubic (x_max 0.6)"/>
    <coeff name="Nv" type="real" value="{fmt(c['Nv'])}"/>
    <coeff name="Nr" type="real" value="{fmt(c['Nr'])}"/>
    <coeff name="Nvvv" type="real" value="{fmt(c['Nvvv'])}" comment="K90 N_bb |b|b as a cubic (x_max 0.4)"/>
    <coeff name="Nvvr" type="real" value="{fmt(c['Nvvr'])}"/>
    <coeff name="Nvrr" type="real" value="{fmt(c['Nvrr'])}"/>
    <coeff name="Nrrr" type="real" value="{fmt(c['Nrrr'])}" comment="K90 N_rr |r|r as a cubic (x_max 0.6)"/>
    <coeff name="mx" type="real" value="{fmt(c['mx'])}"/>
    <coeff name="my" type="real" value="{fmt(c['my'])}"/>
    <coeff name="Jz" type="real" value="{fmt(c['Jz'])}"/>
    <coeff name="z_H" unit="m" type="real" value="{fmt(d / 2)}" comment="half draft (heel in turns only)"/>
  </component>

  <component type="mmg_propeller" propeller="1">
    <coeff name="t_P" type="real" value="{fmt(c['t_P'])}" comment="0.6 w_P0"/>
    <coeff name="w_P0" type="real" value="{fmt(c['w_P0'])}" comment="Taylor: 0.5 C_B - 0.05"/>
    <coeff name="k0" type="real" value="0.2931" comment="[YY15] KVLCC2"/>
    <coeff name="k1" type="real" value="-0.2753" comment="[YY15] KVLCC2"/>
    <coeff name="k2" type="real" value="-0.1385" comment="[YY15] KVLCC2"/>
    <coeff name="C1" type="real" value="2.0" comment="[YY15] KVLCC2"/>
    <coeff name="C2_pos" type="real" value="1.6" comment="[YY15] KVLCC2"/>
    <coeff name="C2_neg" type="real" value="1.1" comment="[YY15] KVLCC2"/>
  </component>

  <component type="mmg_rudder" rudder="1" propeller="1">
    <coeff name="t_R" type="real" value="{fmt(c['t_R'])}" comment="K90: 1 - t_R = 0.28 C_B + 0.55"/>
    <coeff name="a_H" type="real" value="{fmt(c['a_H'])}" comment="K90: 0.627 C_B - 0.153"/>
    <coeff name="x_H" type="real" value="{fmt(c['x_H'])}" comment="K90"/>
    <coeff name="gamma_R_pos" type="real" value="0.640" comment="[YY15] KVLCC2"/>
    <coeff name="gamma_R_neg" type="real" value="0.395" comment="[YY15] KVLCC2"/>
    <coeff name="l_R" type="real" value="-0.710" comment="[YY15] KVLCC2"/>
    <coeff name="epsilon" type="real" value="1.09" comment="[YY15] KVLCC2"/>
    <coeff name="kappa" type="real" value="0.50" comment="[YY15] KVLCC2"/>
    <coeff name="f_alpha" type="real" value="{fmt(c['f_alpha'])}" comment="Fujii: 6.13 L/(L + 2.25)"/>
  </component>

  <!-- Wind [B94], type "tanker, loaded": CD_t {WIND_CDT}, CD_l,AF {WIND_CDL_BOW} (head) / {WIND_CDL_STERN} (stern),
       delta {WIND_DELTA}; projected areas A_F {A_TRANS} m2, A_L {A_LAT} m2 from the data README; centroid of A_L at
       midship (s_L = {fmt(WIND_SL)} m, not in the README); L_oa not in the README, L_pp used. The replay feeds the
       records' true wind; the component forms the apparent wind with the ship's velocity (at the
       measured velocity it is the records' measured relative wind). Angle 0 = head wind, positive
       from starboard; rows every {WIND_STEP_DEG} deg (linear between: within 0.002 of the formula). -->
  <component type="wind">
    <coeff name="frontal_area" unit="m2" type="real" value="{fmt(A_TRANS)}" comment="data README (transverse projected area)"/>
    <coeff name="lateral_area" unit="m2" type="real" value="{fmt(A_LAT)}" comment="data README (lateral projected area)"/>
    <coeff name="length" unit="m" type="real" value="{fmt(L)}" comment="L_pp (no L_oa in the README)"/>
    <table name="windage">
      <col name="angle" unit="deg"/> <col name="cx"/> <col name="cy"/> <col name="cn"/>
{windage_rows()}
    </table>
  </component>

  <!-- Heave, roll, pitch: engineering estimates as for config/ships/kvlcc2_mmg. -->
  <component type="hydrostatics">
    <coeff name="heave_added_mass" type="real" value="1.0"/>
    <coeff name="roll_added_inertia" type="real" value="0.20"/>
    <coeff name="pitch_added_inertia" type="real" value="1.0"/>
    <coeff name="heave_damping" type="real" value="0.20"/>
    <coeff name="roll_damping" type="real" value="0.05"/>
    <coeff name="pitch_damping" type="real" value="0.20"/>
  </component>
</ship>
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--print", action="store_true", help="print the coefficients only")
    a = ap.parse_args()
    c = coefficients()
    if a.print:
        for k, v in c.items():
            print(f"{k:8s} {v:.6g}")
        return
    out = os.path.join(ROOT, "config", "ships", "esso_osaka_model", "ship.xml")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out, "w") as f:
        f.write(ship_xml(c))
    print("wrote", os.path.relpath(out, ROOT))


if __name__ == "__main__":
    main()
