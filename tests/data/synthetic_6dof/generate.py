#!/usr/bin/env python3
"""Writes ship.xml: a synthetic full 6-DOF tabular ship (every table group of the tabular model
non-zero) for the tests of docs/tabular_model.md. Not a real ship: smooth coefficient shapes with
the usual signs and sizes (L = 100 m, C_B 0.70), port/starboard symmetric, so that the mirror
invariants hold exactly. Run: python3 tests/data/synthetic_6dof/generate.py"""
import math, os

L, B, T, VOL, RHO = 100.0, 16.0, 6.0, 6720.0, 1025.0
DEPTHS = [0.0, 0.5]          # T/h columns
SHALLOW = [1.0, 1.6]         # factor on each coefficient at those depths


def angle_rows(f, step=10):
    return [(a, [f(math.radians(a)) * s for s in SHALLOW]) for a in range(-180, 181, step)]


def table(name, arg, rows, unit="deg"):
    cols = f'<col name="{arg}" unit="{unit}"/>' + ''.join(f'<col name="T/h={d:g}"/>' for d in DEPTHS)
    body = ''.join(f'<row>{a:g}; ' + '; '.join(f'{v:.8g}' for v in vals) + '</row>\n' for a, vals in rows)
    return f'  <table name="{name}">\n    {cols}\n{body}  </table>\n'


def table2(name, arg, arg2, f, step1=30, step2=30, unit2="deg"):
    """Two-argument table f(a1, a2) over the grid, a2 in degrees (eps) or plain (Fn_h)."""
    cols = (f'<col name="{arg}" unit="deg"/><col name="{arg2}" unit="{unit2}"/>' +
            ''.join(f'<col name="T/h={d:g}"/>' for d in DEPTHS))
    body = ''
    a2s = list(range(-180, 181, step2)) if unit2 == "deg" else [0.0, 0.1, 0.2, 0.3, 0.5]
    for a in range(-180, 181, step1):
        for b in a2s:
            x2 = math.radians(b) if unit2 == "deg" else b
            vals = [f(math.radians(a), x2) * s for s in SHALLOW]
            body += f'<row>{a:g}; {b:g}; ' + '; '.join(f'{v:.8g}' for v in vals) + '</row>\n'
    return f'  <table name="{name}">\n    {cols}\n{body}  </table>\n'


def coeffs(name, values):
    cols = '<col name="T/h"/>' + ''.join(f'<col name="{n}"/>' for n in values)
    rows = ''.join(f'<row>{d:g}; ' + '; '.join(f'{v * s:.8g}' for v in values.values()) + '</row>\n'
                   for d, s in zip(DEPTHS, SHALLOW))
    return f'  <table name="{name}">\n    {cols}\n{rows}  </table>\n'


# Mirror (v, p, r -> -v, -p, -r): beta, gamma -> -beta, -gamma; chi -> chi + pi.
# X, Z, M even (cos, cos 2x, sin 2x in chi); Y, K, N odd (sin; sin, cos in chi).
hull = '<component type="tabular_hull">\n'
hull += table2("X_beta", "beta", "eps", lambda b, e: -0.018 * math.cos(b) * (1 + 0.2 * math.cos(e)))
hull += table("X_gamma", "gamma", angle_rows(lambda g: -0.01 * math.sin(g) ** 2))
hull += table("X_chi", "chi", angle_rows(lambda c: 0.004 * math.sin(2 * c)))
hull += table("Y_beta", "beta", angle_rows(lambda b: 0.30 * math.sin(b)))
hull += table2("Y_gamma", "gamma", "Fn_h", lambda g, f: 0.10 * math.sin(g) * (1 + 0.5 * f), unit2="-")
hull += table("Y_chi", "chi", angle_rows(lambda c: 0.02 * math.sin(c)))
hull += table("Z_beta", "beta", angle_rows(lambda b: 0.8 * (1 + math.cos(2 * b)) / 2))
hull += table("Z_gamma", "gamma", angle_rows(lambda g: 0.02 * math.sin(g) ** 2))
hull += table("Z_chi", "chi", angle_rows(lambda c: 0.005 * math.cos(2 * c)))
hull += table("K_beta", "beta", angle_rows(lambda b: -0.02 * math.sin(b)))
hull += table("K_gamma", "gamma", angle_rows(lambda g: 0.005 * math.sin(g)))
hull += table("K_chi", "chi", angle_rows(lambda c: 0.002 * math.cos(c)))
hull += table("M_beta", "beta", angle_rows(lambda b: -0.05 * (1 + math.cos(2 * b)) / 2))
hull += table("M_gamma", "gamma", angle_rows(lambda g: -0.004 * math.sin(g) ** 2))
hull += table("M_chi", "chi", angle_rows(lambda c: 0.001 * math.sin(2 * c)))
hull += table("N_beta", "beta", angle_rows(lambda b: 0.10 * math.sin(b)))
hull += table("N_gamma", "gamma", angle_rows(lambda g: -0.15 * math.sin(g)))
hull += table("N_chi", "chi", angle_rows(lambda c: -0.01 * math.sin(c)))
hull += ('  <table name="N_gamma_speed_factor">\n    <col name="Fn_h"/><col name="T/h=0"/><col name="T/h=0.5"/>\n'
         '<row>0; 1; 1</row>\n<row>0.2; 1; 1.1</row>\n<row>0.5; 1; 1.3</row>\n  </table>\n')
hull += coeffs("added_mass", {
    "X_udot": -0.00067, "Y_vdot": -0.0107, "Y_rdot": -0.0002, "Y_pdot": 1e-5, "N_vdot": -0.0002,
    "N_rdot": -0.0005, "N_pdot": 1e-6, "K_vdot": 1e-5, "K_pdot": -8e-6, "K_rdot": 1e-6,
    "Z_wdot": -0.0134, "Z_qdot": 1e-4, "M_wdot": 1e-4, "M_qdot": -0.00084, "X_qdot": 1e-5,
    "M_udot": 1e-5})
hull += coeffs("damping", {"K_p": -1e-5, "K_up": -2e-5, "Z_w": -0.034, "Z_q": -2e-5,
                           "M_w": -2e-5, "M_q": -0.0023})
hull += coeffs("retardation", {"Z_udot": 1e-3, "Z_vdot": 1e-3, "Z_rdot": 1e-4, "M_vdot": 1e-4,
                               "M_rdot": 1e-5})
tau = 5.0
ts = [0.5 * i for i in range(61)]
ks = [math.exp(-t / tau) / tau for t in ts]
integral = sum(0.5 * (ks[i] + ks[i - 1]) * (ts[i] - ts[i - 1]) for i in range(1, len(ts)))
hull += ('  <table name="retardation_kernel">\n    <col name="t" unit="s"/><col name="k" unit="1/s"/>\n' +
         ''.join(f'<row>{t:g}; {k / integral:.8g}</row>\n' for t, k in zip(ts, ks)) + '  </table>\n')
hull += '</component>\n'

prop = '<component type="tabular_propeller" propeller="1">\n'
prop += table("CT_star", "eps", angle_rows(lambda e: 0.16 * math.cos(e) - 0.2 * math.sin(e)))
prop += table("thrust_deduction", "eps", angle_rows(lambda e: 0.2))
prop += '  <coeff name="w" value="0.3"/>\n'
prop += '  <coeff name="K1" value="1.0"/>\n  <coeff name="K3" value="1.0"/>\n  <coeff name="K2" value="0.5"/>\n'
for dof, even, a in [("Y", False, 0.02), ("Z", True, 0.01), ("K", False, 0.002), ("M", True, 0.001),
                     ("N", False, 0.005)]:
    for ang in ("beta", "gamma"):
        if even:
            f = lambda x, e, a=a: a * math.cos(x) ** 2 * math.cos(e)
        else:
            f = lambda x, e, a=a: a * math.sin(x) * math.cos(e)
        prop += table2(f"{dof}_PT_{ang}", ang, "eps", f)
# The oscillating part: amplitudes of the even dofs only (an odd dof's oscillation would break the
# port/starboard mirror of a single centreline propeller).
prop += '  <table name="propeller_oscillation">\n    <col name="eps" unit="deg"/><col name="omega" unit="rad/s"/><col name="Z_PTA"/><col name="M_PTA"/><col name="phi_Z" unit="deg"/><col name="phi_M" unit="deg"/>\n'
for e in range(-180, 181, 90):
    prop += f'<row>{e}; 2.0; 0.01; 0.002; 0; 90</row>\n'
prop += '  </table>\n'
prop += coeffs("induced_added_mass", {"Y_vdot_n": -1e-4, "Y_rdot_n": -1e-5, "K_vdot_n": 1e-7,
                                      "K_rdot_n": 1e-8, "N_vdot_n": -1e-5, "N_rdot_n": -1e-6})
prop += '</component>\n'

rud = '<component type="tabular_rudder" rudder="1" propeller="1">\n'
rud += table("C_N", "alpha", angle_rows(lambda a: 2.5 * math.sin(a), step=5))
rud += table("C_D", "alpha", angle_rows(lambda a: 0.02 + 0.5 * math.sin(a) ** 2, step=5))
for n, v in [("a_H", 0.3), ("x_H", -0.45), ("z_H", 4.0), ("z_HX", 4.5), ("epsilon", 1.1),
             ("kappa", 0.5), ("gamma_R_plus", 0.5), ("gamma_R_minus", 0.5), ("l_R", -0.71)]:
    rud += f'  <coeff name="{n}" value="{v}"/>\n'
rud += '</component>\n'

ship = f'''<?xml version="1.0"?>
<!-- GENERATED by tests/data/synthetic_6dof/generate.py: a synthetic full 6-DOF tabular ship
     (not a real ship) with every table group of docs/tabular_model.md non-zero. -->
<ship name="synthetic_6dof">
  <coeff name="provenance" type="string" value="synthetic test ship (tests/data/synthetic_6dof/generate.py), not a real ship"/>
  <particulars>
    <coeff name="Lpp" unit="m" value="{L}"/> <coeff name="B" unit="m" value="{B}"/>
    <coeff name="T" unit="m" value="{T}"/> <coeff name="volume" unit="m3" value="{VOL}"/>
    <coeff name="rho" unit="kg/m3" value="{RHO}"/> <coeff name="xG" unit="m" value="0"/>
    <coeff name="KG" unit="m" value="6.5"/> <coeff name="kxx" unit="m" value="5.44"/>
    <coeff name="kyy" unit="m" value="25"/> <coeff name="kzz" unit="m" value="25"/>
    <coeff name="Aw" unit="m2" value="1280"/> <coeff name="GM_T" unit="m" value="1.5"/>
    <coeff name="GM_L" unit="m" value="150"/>
  </particulars>
  <rudder id="1">
    <coeff name="x" unit="m" value="-50"/> <coeff name="z" unit="m" value="4"/>
    <coeff name="area" unit="m2" value="12"/> <coeff name="span" unit="m" value="5"/>
    <coeff name="max_angle" unit="deg" value="35"/> <coeff name="max_rate" unit="deg/s" value="2.5"/>
  </rudder>
  <propeller id="1">
    <coeff name="x" unit="m" value="-48"/> <coeff name="z" unit="m" value="3.5"/>
    <coeff name="diameter" unit="m" value="4"/> <coeff name="max_rps" unit="rps" value="3"/>
  </propeller>
{hull}{prop}{rud}  <!-- Restoring only: the heave/roll/pitch added mass and damping come from the hull tables
       (Z_wdot, K_pdot, M_qdot, Z_w, K_p, M_q), so none is given here (one place decides). -->
  <component type="hydrostatics"/>
</ship>
'''
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "ship.xml"), "w") as f:
    f.write(ship)
