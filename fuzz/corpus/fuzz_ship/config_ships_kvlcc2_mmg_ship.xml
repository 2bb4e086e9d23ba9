<?xml version="1.0" encoding="UTF-8"?>
<!--
  KVLCC2 (KRISO 300k VLCC, second variant), full scale, MMG standard method.

  Sources
  [YY15]   Yasukawa H, Yoshimura Y (2015) Introduction of MMG standard method for ship manoeuvring
           predictions. J Mar Sci Technol 20:37-52, doi:10.1007/s00773-014-0293-y.
           Principal particulars (full scale and the L = 7 m model, scale 1/45.714)
           and the hydrodynamic coefficients of the KVLCC2 L7 model (their KVLCC2 coefficient tables); all
           nondimensional, so they are used unchanged at full scale (Froude scaling, no
           friction correction, as in docs/conventions.md).
  [SIMMAN] SIMMAN 2008 workshop, KVLCC2 geometry and conditions (MOERI/KRISO data):
           KG 18.6 m, GM_T 5.71 m, k_xx = 0.40 B, rudder rate 2.34 deg/s at full scale.
  [SB98]   Schneekluth H, Bertram V (1998) Ship design for efficiency and economy, 2nd ed.:
           waterplane coefficient estimate C_WP = (1 + 2 C_B) / 3 (no published KVLCC2 A_w).
  Decisions on values that differ between open implementations: see docs/kvlcc2.md and the
  comments next to each value below.
-->
<ship name="KVLCC2 (MMG, full scale)">
  <coeff name="provenance" type="string"
         value="KVLCC2 full scale. MMG coefficients: Yasukawa and Yoshimura (2015) J Mar Sci Technol 20:37-52, KVLCC2 tables (KVLCC2 L7 model, used unchanged by Froude similarity). KG, GM_T, k_xx, rudder rate: SIMMAN 2008 KVLCC2 data. A_w from C_WP = (1+2C_B)/3 (Schneekluth and Bertram 1998), GM_L from a Murray-type estimate; heave/roll/pitch added mass and damping are engineering estimates (docs/kvlcc2.md)."/>

  <particulars>
    <coeff name="Lpp" unit="m" type="real" value="320.0" comment="[YY15] particulars"/>
    <coeff name="B" unit="m" type="real" value="58.0" comment="[YY15] particulars"/>
    <coeff name="T" unit="m" type="real" value="20.8" comment="[YY15] particulars, even keel"/>
    <coeff name="volume" unit="m3" type="real" value="312600" comment="[YY15] particulars (C_B 0.810)"/>
    <coeff name="rho" unit="kg/m3" type="real" value="1025.0" comment="sea water; the model file uses the same density so both are exactly Froude-similar"/>
    <coeff name="xG" unit="m" type="real" value="11.2" comment="[YY15] particulars, forward of midship (x'_G = 0.035)"/>
    <coeff name="KG" unit="m" type="real" value="18.6" comment="[SIMMAN]; zG = T - KG below the waterline (2.2 m at full scale)"/>
    <coeff name="kxx" unit="m" type="real" value="23.2" comment="[SIMMAN] k_xx = 0.40 B"/>
    <coeff name="kyy" unit="m" type="real" value="80.0" comment="0.25 L (usual value; [SIMMAN] k_yy/L = 0.25)"/>
    <coeff name="kzz" unit="m" type="real" value="80.0" comment="[YY15] k_zz = 0.25 L"/>
    <coeff name="Aw" unit="m2" type="real" value="16205" comment="estimate: C_WP = (1 + 2*0.810)/3 = 0.8733 [SB98]; A_w = C_WP L B"/>
    <coeff name="GM_T" unit="m" type="real" value="5.71" comment="[SIMMAN]"/>
    <coeff name="GM_L" unit="m" type="real" value="347" comment="estimate: BM_L = 0.075 C_WP^2 L^2 / (C_B T) (Murray-type), sets only the pitch period"/>
    <coeff name="scale" type="real" value="1.0"/>
  </particulars>

  <!-- Rudder: A_R, H_R [YY15] particulars; x_R = -0.5 L [YY15] (x'_R = -0.5); z_R at mid-span with
       the rudder's lower edge at the keel (assumption; only sets the small roll moment);
       35 deg max; 2.34 deg/s [SIMMAN] = 15.8 deg/s at model scale / sqrt(45.714). -->
  <rudder id="1">
    <coeff name="x" unit="m" type="real" value="-160.0"/>
    <coeff name="y" unit="m" type="real" value="0.0"/>
    <coeff name="z" unit="m" type="real" value="12.9" comment="T - H_R/2 (assumption; 12.9 m at full scale)"/>
    <coeff name="area" unit="m2" type="real" value="112.5"/>
    <coeff name="span" unit="m" type="real" value="15.8"/>
    <coeff name="max_angle" unit="deg" type="real" value="35.0"/>
    <coeff name="max_rate" unit="deg/s" type="real" value="2.34"/>
  </rudder>

  <!-- Propeller: D_P [YY15] particulars; x_P = x'_P L with x'_P = -0.48 [YY15] (open code
       often uses -0.50 = the rudder stock position; we keep Y&Y's value). Right-handed [SIMMAN].
       max_rps is NOT a published engine limit: an upper bound for the self-propulsion search
       (about 1.4 x the 15.5 kn self-propulsion rate). -->
  <propeller id="1">
    <coeff name="x" unit="m" type="real" value="-153.6"/>
    <coeff name="y" unit="m" type="real" value="0.0"/>
    <coeff name="z" unit="m" type="real" value="0.0" comment="thrust taken at the waterplane: no pitch moment (Y&amp;Y is 3-DOF)"/>
    <coeff name="diameter" unit="m" type="real" value="9.86"/>
    <coeff name="max_rps" unit="rps" type="real" value="2.5"/>
    <coeff name="handedness" type="string" value="right"/>
  </propeller>

  <!-- Hull, [YY15] KVLCC2 coefficients (KVLCC2, nondimensionalised by 0.5 rho L d U^2 and 0.5 rho L^2 d U^2,
       v' = v_m / U, r' = r L / U; X'_0 = -R'_0). Added masses [YY15]. -->
  <component type="mmg_hull">
    <coeff name="R0" type="real" value="0.022"/>
    <coeff name="Xvv" type="real" value="-0.040"/>
    <coeff name="Xvr" type="real" value="0.002"/>
    <coeff name="Xrr" type="real" value="0.011"/>
    <coeff name="Xvvvv" type="real" value="0.771"/>
    <coeff name="Yv" type="real" value="-0.315"/>
    <coeff name="Yr" type="real" value="0.083"/>
    <coeff name="Yvvv" type="real" value="-1.607"/>
    <coeff name="Yvvr" type="real" value="0.379"/>
    <coeff name="Yvrr" type="real" value="-0.391"/>
    <coeff name="Yrrr" type="real" value="0.008"/>
    <coeff name="Nv" type="real" value="-0.137"/>
    <coeff name="Nr" type="real" value="-0.049"/>
    <coeff name="Nvvv" type="real" value="-0.030"/>
    <coeff name="Nvvr" type="real" value="-0.294"/>
    <coeff name="Nvrr" type="real" value="0.055"/>
    <coeff name="Nrrr" type="real" value="-0.013"/>
    <coeff name="mx" type="real" value="0.022"/>
    <coeff name="my" type="real" value="0.223"/>
    <coeff name="Jz" type="real" value="0.011"/>
    <coeff name="z_H" unit="m" type="real" value="10.4" comment="not in Y&amp;Y (3-DOF): hull side force taken at half draft, for the heel in turns"/>
  </component>

  <!-- Propeller, [YY15] KVLCC2 coefficients. w_P0 = 0.40 (some open code uses 0.35, an "assumed" value);
       k2 = -0.1385 (open code also has -0.1359); wake formula: Y&Y eq. (16),
       (1 - w_P) = (1 - w_P0) [1 + (1 - exp(-C1 |beta_P|)) (C2 - 1)]. -->
  <component type="mmg_propeller" propeller="1">
    <coeff name="t_P" type="real" value="0.220"/>
    <coeff name="w_P0" type="real" value="0.40"/>
    <coeff name="k0" type="real" value="0.2931"/>
    <coeff name="k1" type="real" value="-0.2753"/>
    <coeff name="k2" type="real" value="-0.1385"/>
    <coeff name="C1" type="real" value="2.0"/>
    <coeff name="C2_pos" type="real" value="1.6" comment="beta_P &gt; 0"/>
    <coeff name="C2_neg" type="real" value="1.1" comment="beta_P &lt; 0"/>
  </component>

  <!-- Rudder, [YY15] KVLCC2 coefficients. t_R = 0.387 (so 1 - t_R = 0.613); N_R lever is dimensional:
       x_R + a_H x_H = -0.5 L + 0.312 (-0.464 L) with x_R from the rudder position above;
       gamma_R = 0.640 for beta_R > 0 and 0.395 for beta_R < 0 (beta_R > 0 in starboard
       turns); eta = D_P / H_R = 0.624 is computed from the propeller and rudder sizes. -->
  <component type="mmg_rudder" rudder="1" propeller="1">
    <coeff name="t_R" type="real" value="0.387"/>
    <coeff name="a_H" type="real" value="0.312"/>
    <coeff name="x_H" type="real" value="-0.464"/>
    <coeff name="gamma_R_pos" type="real" value="0.640" comment="beta_R &gt; 0"/>
    <coeff name="gamma_R_neg" type="real" value="0.395" comment="beta_R &lt; 0"/>
    <coeff name="l_R" type="real" value="-0.710"/>
    <coeff name="epsilon" type="real" value="1.09"/>
    <coeff name="kappa" type="real" value="0.50"/>
    <coeff name="f_alpha" type="real" value="2.747"/>
  </component>

  <!-- Heave, roll, pitch (thesis 3.54-3.56) with added mass / damping as engineering
       estimates: no KVLCC2 values are given in [YY15]. Fractions of the rigid-body values
       about the origin and of critical damping. -->
  <component type="hydrostatics">
    <coeff name="heave_added_mass" type="real" value="1.0"/>
    <coeff name="roll_added_inertia" type="real" value="0.20"/>
    <coeff name="pitch_added_inertia" type="real" value="1.0"/>
    <coeff name="heave_damping" type="real" value="0.20"/>
    <coeff name="roll_damping" type="real" value="0.05"/>
    <coeff name="pitch_damping" type="real" value="0.20"/>
  </component>
  <!-- Squat in shallow water (thesis 3.66-3.67: Tuck parameter): heave force and pitch moment whose
       equilibrium with the hydrostatics gives Tuck's sinkage s = C_s (volume / L^2) Fr_h^2 /
       sqrt(1 - Fr_h^2), C_s = 1.46 (Tuck 1966 as quoted in PIANC 2014 / Briggs 2006); no trim term
       (the Y&Y data set has none); Huuska's channel factor in canals. See docs/environment.md. -->
  <component type="squat">
    <coeff name="c_sinkage" type="real" value="1.46"/>
    <coeff name="c_trim" type="real" value="0"/>
    <coeff name="channel_factor" type="string" value="true"/>
    <coeff name="restoring" type="string" value="false"/>
  </component>
</ship>
