#!/usr/bin/env python3
"""Generate the MMG-style source ships of the Q-Flex LNG carrier, one per water depth.

Output: config/ships/qflex_lng_mmg/<name>/ship.xml for T/h = 0 (deep), 0.5, 0.741, 0.833, 0.909
(h/T = inf, 2.0, 1.35, 1.2, 1.1). `ftsim tabulate` then fits one tabular hull with one T/h column
per depth (tools/qflex_lng_tabulate.sh), and `ftsim calibrate` adjusts it to the recorded tests.

Every number below is either a particular of the ship (data/lng_particulars.csv, thesis Tables
6.3, 6.4, 6.7) or comes from a cited empirical method; none is tuned here (tuning is the
calibration's job, config/calibration/qflex_lng.xml). Sources:
 [P]    ../shared/data/lng_particulars.csv (thesis Tables 6.3/6.4/6.7), model 1/75, fresh water.
 [K90]  Kijima K, Nakiri Y, Tsutsui Y, Matsunaga M (1990) Prediction method of ship manoeuvrability
        in deep and shallow waters. MARSIM & ICSM 90, Tokyo: linear derivatives
        Y'_beta = pi/2 k + 1.4 C_B B/L, Y'_r = m' + m'_x - 1.5 C_B B/L, N'_beta = k,
        N'_r = -0.54 k + k^2, k = 2T/L  (Y'_v = -Y'_beta, N'_v = -N'_beta).
 [C83]  Clarke D, Gedling P, Hine G (1983) The application of manoeuvring criteria in hull design
        using linear theory. Trans RINA 125: added mass
        -Y'_vdot = pi (T/L)^2 [1 + 0.16 C_B B/T - 5.1 (B/L)^2],
        -N'_rdot = pi (T/L)^2 [1/12 + 0.017 C_B B/T - 0.33 B/L]  (on 1/2 rho L^3, L^5).
 [YY15] Yasukawa H, Yoshimura Y (2015) J Mar Sci Technol 20:37-52: KVLCC2 (a full-form hull,
        C_B 0.81) nonlinear hull coefficients, X'_vv.., m'_x/m', rudder interaction
        (t_R, a_H, x'_H, gamma_R, l'_R, epsilon, kappa) and wake change C_1, C_2, used unchanged.
 [A90]  Ankudinov V, Miller E, Jakobsen B, Daggett L (1990) Manoeuvring performance of tug/barge
        assemblies in restricted waterways. MARSIM 90: shallow-water factor
        K_0 = 1 + 0.0775/F^2 - 0.011/F^3 + 0.000068/F^5, F = h/T - 1, applied here to every
        sway/yaw hull coefficient (a simplification: one factor for all; the calibration
        then corrects each group per depth).
 [F83]  Fujii H, Tuda T (1961) Experimental researches on rudder performance (2), J Zosen Kiokai
        110: rudder normal-force gradient f_alpha = 6.13 Lambda / (Lambda + 2.25), Lambda = H_R^2/A_R.
 [OO75] Oosterveld MWC, van Oossanen P (1975) Further computer-analysed data of the Wageningen
        B-screw series, ISP 22: K_T(J, P/D, Ae/A0, Z) polynomial (39 terms, Re = 2e6), evaluated
        for Z = 5, P/D = 0.954, Ae/A0 = 0.964 and fitted by K_T = k0 + k1 J + k2 J^2 on J in [0, 0.9].
 [H84]  Holtrop J (1984) A statistical re-analysis of resistance and propulsion data, ISP 31:
        twin-screw w = 0.3095 C_B + 10 C_V C_B - 0.23 D/sqrt(BT), t = 0.325 C_B - 0.1885 D/sqrt(BT).
 [ITTC] ITTC-1957 friction line C_F = 0.075/(log10 Re - 2)^2; R'_0 = (1+k) C_F S / (L T) at the
        MODEL Reynolds number of 8 kn (the recorded tests are model tests and the simulation is
        Froude-scaled without friction correction, thesis 7.4.1); 1 + k = 1.25 (estimate for
        C_B 0.76), S = 1.025 L (C_B B + 1.7 T) (Denny-Mumford).
 [SB98] Schneekluth H, Bertram V (1998): C_WP = (1 + 2 C_B)/3; BM_L = 0.075 C_WP^2 L^2/(C_B T).
Positions (estimates, no drawing is public): propellers at x = -0.48 L (as [YY15]) and
y = +-0.22 B (twin-skeg shaft spacing estimate), shaft 0.6 D above the keel; rudders behind them at
the aft perpendicular x = -0.5 L, same y, mid-span 6.6 m below the waterline.
"""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
OUT = os.path.join(ROOT, "config", "ships", "qflex_lng_mmg")

# ---- particulars [P] (full scale = model x 75; fresh water as in the towing tank)
L, B, T = 309.1, 50.0, 12.0
VOL = 142129.0
RHO = 1000.0
CB = VOL / (L * B * T)
GM_T, KM = 9.06, 23.54
D_P = 7.600
A_R, H_R = 64.69, 10.40
SCALE = 75.0
KZZ = math.sqrt(310.0 / (0.337 * 1000.0)) * SCALE   # from model I_zz and mass [P]
KXX = math.sqrt(17.95 / (0.337 * 1000.0)) * SCALE

# Steering dead time of the free-running tank model: 0.8 s model scale. Identified from the recorded
# data themselves (tools/qflex_lng_steering_delay.py): the recorded 20/5 overshoots (Table 6.10)
# are larger than a first-order Nomoto model with the recorded K and T (Table 6.16, 8 kn, +20/5)
# and the 22.5 deg/s rudder rate gives (4.1/6.5 instead of 5.8/9.0 deg at h/T 2.0, and likewise at
# every depth); a single delay of 0.8 s before the rudder moves reconciles all eight overshoots
# (RMS 0.25 deg, against 1.5 deg without delay). Such a lag is typical of a free-running model's
# control loop (heading measurement, command transmission, servo dead band).
STEERING_DELAY_MODEL = 0.8

DEPTHS = [("deep", 0.0), ("hT2.0", 0.5), ("hT1.35", 1 / 1.35), ("hT1.2", 1 / 1.2), ("hT1.1", 1 / 1.1)]

# ---- Wageningen B-series K_T [OO75]: (C, s = J power, t = P/D power, u = Ae/A0 power, v = Z power)
KT_TERMS = [
    (0.00880496, 0, 0, 0, 0), (-0.204554, 1, 0, 0, 0), (0.166351, 0, 1, 0, 0),
    (0.158114, 0, 2, 0, 0), (-0.147581, 2, 0, 1, 0), (-0.481497, 1, 1, 1, 0),
    (0.415437, 0, 2, 1, 0), (0.0144043, 0, 0, 0, 1), (-0.0530054, 2, 0, 0, 1),
    (0.0143481, 0, 1, 0, 1), (0.0606826, 1, 1, 0, 1), (-0.0125894, 0, 0, 1, 1),
    (0.0109689, 1, 0, 1, 1), (-0.133698, 0, 3, 0, 0), (0.00638407, 0, 6, 0, 0),
    (-0.00132718, 2, 6, 0, 0), (0.168496, 3, 0, 1, 0), (-0.0507214, 0, 0, 2, 0),
    (0.0854559, 2, 0, 2, 0), (-0.0504475, 3, 0, 2, 0), (0.010465, 1, 6, 2, 0),
    (-0.00648272, 2, 6, 2, 0), (-0.00841728, 0, 3, 0, 1), (0.0168424, 1, 3, 0, 1),
    (-0.00102296, 3, 3, 0, 1), (-0.0317791, 0, 3, 1, 1), (0.018604, 1, 0, 2, 1),
    (-0.00410798, 0, 2, 2, 1), (-0.000606848, 0, 0, 0, 2), (-0.0049819, 1, 0, 0, 2),
    (0.0025983, 2, 0, 0, 2), (-0.000560528, 3, 0, 0, 2), (-0.00163652, 1, 2, 0, 2),
    (-0.000328787, 1, 6, 0, 2), (0.000116502, 2, 6, 0, 2), (0.000690904, 0, 0, 1, 2),
    (0.00421749, 0, 3, 1, 2), (0.0000565229, 3, 6, 1, 2), (-0.00146564, 0, 3, 2, 2)]


def kt_bseries(J, pd=0.954, ae=0.964, z=5):
    return sum(c * J**s * pd**t * ae**u * z**v for c, s, t, u, v in KT_TERMS)


def quadratic_fit(xs, ys):
    # least squares y = a + b x + c x^2 (normal equations, 3x3)
    S = [[sum(x**(i + j) for x in xs) for j in range(3)] for i in range(3)]
    r = [sum(y * x**i for x, y in zip(xs, ys)) for i in range(3)]
    # Gaussian elimination
    for i in range(3):
        for k in range(i + 1, 3):
            f = S[k][i] / S[i][i]
            for j in range(3):
                S[k][j] -= f * S[i][j]
            r[k] -= f * r[i]
    x = [0.0] * 3
    for i in reversed(range(3)):
        x[i] = (r[i] - sum(S[i][j] * x[j] for j in range(i + 1, 3))) / S[i][i]
    return x


def ankudinov_k0(h_over_t):
    if not math.isfinite(h_over_t):
        return 1.0
    F = h_over_t - 1.0
    return 1.0 + 0.0775 / F**2 - 0.011 / F**3 + 0.000068 / F**5


def main():
    k = 2 * T / L
    bl = B / L
    m_prime = VOL / (0.5 * L * L * T)          # on 1/2 rho L^2 T
    mx = 0.022 / (312600 / (0.5 * 320.0**2 * 20.8)) * m_prime  # KVLCC2 ratio m'_x/m' [YY15]
    my = math.pi * (T / L) * (1 + 0.16 * CB * B / T - 5.1 * bl**2)          # [C83] on 1/2 rho L^2 T
    jz = math.pi * (T / L) * (1 / 12 + 0.017 * CB * B / T - 0.33 * bl)      # [C83] on 1/2 rho L^4 T
    yv = -(0.5 * math.pi * k + 1.4 * CB * bl)                                # [K90]
    yr = m_prime + mx - 1.5 * CB * bl                                        # [K90]
    nv = -k                                                                  # [K90]
    nr = -0.54 * k + k * k                                                   # [K90]
    # resistance [ITTC]: model scale, 8 kn
    v_m, l_m, nu_m = 0.4752, L / SCALE, 1.14e-6
    re = v_m * l_m / nu_m
    cf = 0.075 / (math.log10(re) - 2) ** 2
    S = 1.025 * L * (CB * B + 1.7 * T)
    r0 = 1.25 * cf * S / (L * T)
    cv = 1.25 * cf
    dsq = D_P / math.sqrt(B * T)
    w0 = 0.3095 * CB + 10 * cv * CB - 0.23 * dsq                             # [H84]
    tp = 0.325 * CB - 0.1885 * dsq                                           # [H84]
    js = [0.05 * i for i in range(19)]
    k0, k1, k2 = quadratic_fit(js, [kt_bseries(j) for j in js])
    lam = H_R**2 / A_R
    f_alpha = 6.13 * lam / (lam + 2.25)                                      # [F83]
    cwp = (1 + 2 * CB) / 3
    aw = cwp * L * B
    gm_l = 0.075 * cwp**2 * L**2 / (CB * T)  # BM_L ~ GM_L (KG-KB small against BM_L)
    kg = KM - GM_T

    nonlin = dict(Xvv=-0.040, Xvr=0.002, Xrr=0.011, Xvvvv=0.771, Yvvv=-1.607, Yvvr=0.379,
                  Yvrr=-0.391, Yrrr=0.008, Nvvv=-0.030, Nvvr=-0.294, Nvrr=0.055, Nrrr=-0.013)
    y_p, x_p, z_p = 0.22 * B, -0.48 * L, T - 0.6 * D_P
    x_r, z_r = -0.5 * L, 6.6
    summary = []
    for name, th in DEPTHS:
        h_over_t = math.inf if th == 0 else 1 / th
        f = ankudinov_k0(h_over_t)
        c = dict(R0=r0, Yv=yv * f, Yr=yr * f, Nv=nv * f, Nr=nr * f)
        for key, val in nonlin.items():
            c[key] = val * f if key[0] in "YN" else val
        summary.append((name, th, f))
        lines = []
        w = lines.append
        w('<?xml version="1.0" encoding="UTF-8"?>')
        w(f'<!-- Generated by tools/qflex_lng_generate.py (do not edit): Q-Flex LNG carrier, MMG-style '
          f'source for T/h = {th:.4g} ({"deep water" if th == 0 else "h/T = %.3g" % h_over_t}). '
          'Sources and formulas: see the script. -->')
        w(f'<ship name="Q-Flex LNG carrier (full scale 1:1 of the 1/75 FHR model)">')
        w('  <coeff name="provenance" type="string" value="Q-Flex LNG carrier from its particulars '
          '(thesis Tables 6.3, 6.4, 6.7) and empirical methods: Kijima et al. 1990 linear derivatives, '
          'Clarke et al. 1983 added mass, KVLCC2 nonlinear terms (Yasukawa and Yoshimura 2015), '
          'Ankudinov et al. 1990 shallow-water factor, Wageningen B-series K_T (Oosterveld and van '
          'Oossanen 1975), Holtrop 1984 twin-screw w and t, Fujii rudder lift gradient '
          '(tools/qflex_lng_generate.py); calibrated against the FHR tank tests by ftsim calibrate"/>')
        w('  <particulars>')
        w(f'    <coeff name="Lpp" unit="m" value="{L}" comment="[P]"/>')
        w(f'    <coeff name="B" unit="m" value="{B}" comment="[P]"/>')
        w(f'    <coeff name="T" unit="m" value="{T}" comment="[P] even keel"/>')
        w(f'    <coeff name="volume" unit="m3" value="{VOL}" comment="[P] (C_B {CB:.3f})"/>')
        w(f'    <coeff name="rho" unit="kg/m3" value="{RHO}" comment="fresh water as in the tank: the full-scale I_zz, I_xx of [P] are model x 75^5"/>')
        w('    <coeff name="xG" unit="m" value="0.0" comment="not published: assumed amidships"/>')
        w(f'    <coeff name="KG" unit="m" value="{kg:.3f}" comment="KM - GM [P]"/>')
        w(f'    <coeff name="kxx" unit="m" value="{KXX:.3f}" comment="from model I_xx and mass [P]"/>')
        w(f'    <coeff name="kyy" unit="m" value="{0.25 * L:.3f}" comment="0.25 L (usual estimate)"/>')
        w(f'    <coeff name="kzz" unit="m" value="{KZZ:.3f}" comment="from model I_zz and mass [P]"/>')
        w(f'    <coeff name="Aw" unit="m2" value="{aw:.1f}" comment="C_WP = (1+2C_B)/3 [SB98]"/>')
        w(f'    <coeff name="GM_T" unit="m" value="{GM_T}" comment="[P]"/>')
        w(f'    <coeff name="GM_L" unit="m" value="{gm_l:.1f}" comment="BM_L estimate [SB98]"/>')
        w('    <coeff name="scale" value="1.0"/>')
        w('  </particulars>')
        w('  <engine>')
        w('    <!-- Telegraph positions, thesis Table 6.7 (full scale rpm = model rpm / sqrt(75)). -->')
        w('    <table name="telegraph">')
        w('      <col name="position" unit="-"/><col name="rpm_full" unit="rpm"/><col name="rpm_model" unit="rpm"/><col name="fraction" unit="-"/>')
        for pos, rf, rm, fr in [("1", 91, 788, 1.00), ("2", 47.5, 411, 0.52), ("3", 37.5, 325, 0.41),
                                ("4", 27.5, 238, 0.30), ("5", 23, 199, 0.25)]:
            w(f'      <row>{pos}; {rf}; {rm}; {fr}</row>')
        w('    </table>')
        w('    <coeff name="telegraph_names" type="string" value="1 full, 2 harbour full, 3 half, 4 slow, 5 dead slow"/>')
        w('  </engine>')
        for i, side in [(1, -1), (2, 1)]:
            w(f'  <rudder id="{i}">')
            w(f'    <coeff name="x" unit="m" value="{x_r:.2f}" comment="aft perpendicular (estimate)"/>')
            w(f'    <coeff name="y" unit="m" value="{side * y_p:.2f}" comment="behind propeller {i} (estimate)"/>')
            w(f'    <coeff name="z" unit="m" value="{z_r}" comment="mid-span below the waterline (estimate)"/>')
            w(f'    <coeff name="area" unit="m2" value="{A_R}" comment="[P] each"/>')
            w(f'    <coeff name="span" unit="m" value="{H_R}" comment="[P]"/>')
            w('    <coeff name="max_angle" unit="deg" value="35.0" comment="thesis 6.2.2.2"/>')
            w('    <coeff name="max_rate" unit="deg/s" value="2.598" comment="22.5 deg/s model / sqrt(75) (thesis 6.2.2.2)"/>')
            w(f'    <coeff name="delay" unit="s" value="{STEERING_DELAY_MODEL * math.sqrt(SCALE):.3f}" comment="steering dead time: {STEERING_DELAY_MODEL} s model scale, see STEERING_DELAY_MODEL"/>')
            w('  </rudder>')
        for i, side, hand in [(1, -1, "right"), (2, 1, "left")]:
            w(f'  <propeller id="{i}">')
            w(f'    <coeff name="x" unit="m" value="{x_p:.2f}" comment="-0.48 L (estimate, as [YY15])"/>')
            w(f'    <coeff name="y" unit="m" value="{side * y_p:.2f}" comment="+-0.22 B (estimate)"/>')
            w(f'    <coeff name="z" unit="m" value="{z_p:.2f}" comment="shaft 0.6 D above the keel (estimate)"/>')
            w(f'    <coeff name="diameter" unit="m" value="{D_P}" comment="[P]"/>')
            w('    <coeff name="max_rps" unit="rps" value="2.0" comment="search bound of the self-propulsion solver, NOT the engine limit: telegraph full ahead is 91 rpm = 1.517 rps (Table 6.7, engine section)"/>')
            w(f'    <coeff name="handedness" type="string" value="{hand}" comment="[P] inward turning"/>')
            w('  </propeller>')
        w(f'  <!-- Hull: R0 [ITTC], Yv Yr Nv Nr [K90], nonlinear [YY15], x K_0 = {f:.4f} [A90]; mx [YY15] ratio, my Jz [C83]. -->')
        w('  <component type="mmg_hull">')
        for key in ["R0", "Xvv", "Xvr", "Xrr", "Xvvvv", "Yv", "Yr", "Yvvv", "Yvvr", "Yvrr", "Yrrr",
                    "Nv", "Nr", "Nvvv", "Nvvr", "Nvrr", "Nrrr"]:
            w(f'    <coeff name="{key}" value="{c[key]:.6g}"/>')
        w(f'    <coeff name="mx" value="{mx:.6g}"/>')
        w(f'    <coeff name="my" value="{my:.6g}"/>')
        w(f'    <coeff name="Jz" value="{jz:.6g}"/>')
        w(f'    <coeff name="z_H" unit="m" value="{0.5 * T}" comment="side force at half draft (roll lever, estimate)"/>')
        w('  </component>')
        for i in (1, 2):
            w(f'  <component type="mmg_propeller" propeller="{i}">')
            w(f'    <coeff name="t_P" value="{tp:.4f}" comment="[H84] twin screw"/>')
            w(f'    <coeff name="w_P0" value="{w0:.4f}" comment="[H84] twin screw, C_V at model scale"/>')
            w(f'    <coeff name="k0" value="{k0:.5f}" comment="[OO75] B5-96 P/D 0.954 quadratic fit"/>')
            w(f'    <coeff name="k1" value="{k1:.5f}"/>')
            w(f'    <coeff name="k2" value="{k2:.5f}"/>')
            w('    <coeff name="C1" value="2.0" comment="[YY15]"/>')
            w('    <coeff name="C2_pos" value="1.6" comment="[YY15]"/>')
            w('    <coeff name="C2_neg" value="1.1" comment="[YY15]"/>')
            w('  </component>')
        for i in (1, 2):
            w(f'  <component type="mmg_rudder" rudder="{i}" propeller="{i}">')
            w('    <coeff name="t_R" value="0.387" comment="[YY15]"/>')
            w('    <coeff name="a_H" value="0.312" comment="[YY15] (per rudder)"/>')
            w('    <coeff name="x_H" value="-0.464" comment="[YY15]"/>')
            w('    <coeff name="gamma_R_pos" value="0.640" comment="[YY15]"/>')
            w('    <coeff name="gamma_R_neg" value="0.395" comment="[YY15]"/>')
            w('    <coeff name="l_R" value="-0.710" comment="[YY15]"/>')
            w('    <coeff name="epsilon" value="1.09" comment="[YY15]"/>')
            w('    <coeff name="kappa" value="0.50" comment="[YY15]"/>')
            w(f'    <coeff name="f_alpha" value="{f_alpha:.4f}" comment="[F83] Lambda = {lam:.3f}"/>')
            w('  </component>')
        w('  <component type="hydrostatics">')
        w('    <!-- engineering estimates as for KVLCC2 (docs/kvlcc2.md) -->')
        for key, val in [("heave_added_mass", 1.0), ("roll_added_inertia", 0.20),
                         ("pitch_added_inertia", 1.0), ("heave_damping", 0.20),
                         ("roll_damping", 0.05), ("pitch_damping", 0.20)]:
            w(f'    <coeff name="{key}" value="{val}"/>')
        w('  </component>')
        w("  <!-- Squat (thesis 3.66-3.67): Tuck sinkage C_s = 1.46 with Huuska's channel factor; no trim term.")
        w('       The tabular hull of this ship has no Z/M Tuck tables, so squat comes from this component. -->')
        w('  <component type="squat">')
        w('    <coeff name="c_sinkage" type="real" value="1.46"/>')
        w('    <coeff name="c_trim" type="real" value="0"/>')
        w('    <coeff name="channel_factor" type="string" value="true"/>')
        w('    <coeff name="restoring" type="string" value="false"/>')
        w('  </component>')
        w('  <!-- Bank suction and yaw moment (docs/bank_model.md): coefficients fitted to the open ship-bank')
        w('       data of Lataire, Vantorre and Eloot (2009), a container-ship model; not validated for this')
        w('       hull. Zero in open water (no bank in the environment). -->')
        w('  <component type="bank">')
        w('    <coeff name="a_y0" value="0.0285524"/> <coeff name="a_y1" value="-0.00323597"/>')
        w('    <coeff name="a_yT" value="0.0126678"/>')
        w('    <coeff name="a_n0" value="0.0424887"/> <coeff name="a_n1" value="-0.0972324"/>')
        w('    <coeff name="a_nT" value="0.00104253"/>')
        w('  </component>')
        w('</ship>')
        d = os.path.join(OUT, name)
        os.makedirs(d, exist_ok=True)
        with open(os.path.join(d, "ship.xml"), "w") as fh:
            fh.write("\n".join(lines) + "\n")
    print(f"C_B {CB:.4f}  k {k:.4f}  m' {m_prime:.4f}  m'x {mx:.4f}  m'y {my:.4f}  J'z {jz:.5f}")
    print(f"Y'v {yv:.4f}  Y'r {yr:.4f}  N'v {nv:.4f}  N'r {nr:.4f}  R'0 {r0:.5f} (Re {re:.3g}, C_F {cf:.5f})")
    print(f"w {w0:.4f}  t {tp:.4f}  K_T = {k0:.4f} + {k1:.4f} J + {k2:.4f} J^2  f_alpha {f_alpha:.4f}")
    print("K_T(B-series) J=0,0.4,0.8:", [round(kt_bseries(j), 4) for j in (0, 0.4, 0.8)])
    for name, th, f in summary:
        print(f"  {name:7s} T/h {th:.4f}  K_0 {f:.4f}")


if __name__ == "__main__":
    sys.exit(main())
