<?xml version="1.0"?>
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
  <coeff name="algorithm" type="string" value="LN_BOBYQ*"/>
  <coeff name="max_evaluations" value="240"/>
  <coeff name="rel_tolerance" value="0.0005"/>
  <coeff name="prior_weight" value="0.01"/>
  <coeff name="zigzag_executes" value="4"/>
  <speed_factor file="hull.xml" table="N_gamma" Fn_h="0.1 0.4"/>
  <speed_factor file="hull.xml" table="N_beta" Fn_h="0.1 0.4"/>
  <stage name="UKC 100 % (h/T 2.0)" ukc="100">
    <table name="parameters">
      <col name="name" type="string"/><col name="file" type="string"/><col name="table" type="string"/><col name="columns" type="string"/><col name="rows" type="string"/><col name="lower"/><col name="upper"/><col name="initial"/>
      <row>resistance_100; hull.xml; X_beta; T/h=0 T/h=0.5; all; 0.3; 4; 0.863</row>
      <row>sway_100; hull.xml; Y_beta; T/h=0 T/h=0.5; all; 0.1; 5; 0.4194</row>
      <row>yaw_drift_100; hull.xml; N_beta; T/h=0 T/h=0.5; all; 0.2; 5; 0.8624</row>
      <row>yaw_damping_100; hull.xml; N_gamma; T/h=0 T/h=0.5; all; 0.2; 5; 1.232</row>
      <row>rudder_100; ship.xml; C_N; T/h=0 T/h=0.5; all; 0.3; 3; 0.5827</row>
      <row>sway_yaw_100; hull.xml; Y_gamma; T/h=0 T/h=0.5; all; 0.2; 5; 0.4247</row>
      <row>yaw_coupling_100; hull.xml; N_chi; T/h=0 T/h=0.5; all; 0.1; 5; 1.383</row>
      <row>yaw_damping_small_100; hull.xml; N_gamma; T/h=0 T/h=0.5; taper:12; 0.2; 5; 0.22</row>
      <row>yaw_damping_speed_100; hull.xml; N_gamma_speed_factor; T/h=0 T/h=0.5; at:0.4; 0.3; 3; 0.8301</row>
      <row>yaw_drift_speed_100; hull.xml; N_beta_speed_factor; T/h=0 T/h=0.5; at:0.4; 0.3; 3; 1.087</row>
    </table>
    <table name="targets">
      <col name="kind" type="string"/><col name="speed" unit="kn"/><col name="ref_speed" unit="kn"/><col name="zigzag" type="string"/><col name="value"/><col name="weight"/><col name="tolerance"/><col name="tolerance_type" type="string"/>
      <row>self_propulsion; 4; 0; -; 3.2833; 1; 0.05; relative</row>
      <row>self_propulsion; 6; 0; -; 4.9250; 1; 0.05; relative</row>
      <row>self_propulsion; 8; 0; -; 6.5667; 1; 0.05; relative</row>
      <row>self_propulsion; 11; 0; -; 9.0357; 1; 0.05; relative</row>
      <row>self_propulsion; 13; 0; -; 10.6774; 1; 0.05; relative</row>
      <row>self_propulsion; 16; 0; -; 13.1333; 1; 0.05; relative</row>
      <row>overshoot1; 8; 0; +20/5; 5.8; 2; 0.75; absolute</row>
      <row>overshoot2; 8; 0; +20/5; 9.0; 2; 0.75; absolute</row>
      <row>nomoto_K; 4; 0; +20/5; 0.0607; 1; 0.1; relative</row>
      <row>nomoto_T; 4; 0; +20/5; 17.2803; 1; 0.1; relative</row>
      <row>nomoto_K; 4; 0; -20/5; 0.0623; 1; 0.1; relative</row>
      <row>nomoto_T; 4; 0; -20/5; 16.1676; 1; 0.1; relative</row>
      <row>nomoto_K; 4; 0; +10/2.5; 0.106; 0.5; 0.15; relative</row>
      <row>nomoto_T; 4; 0; +10/2.5; 28.8879; 0.5; 0.15; relative</row>
      <row>nomoto_K; 4; 0; -10/2.5; 0.1295; 0.5; 0.15; relative</row>
      <row>nomoto_T; 4; 0; -10/2.5; 37.6782; 0.5; 0.15; relative</row>
      <row>nomoto_K; 6; 0; +20/5; 0.0977; 1; 0.1; relative</row>
      <row>nomoto_T; 6; 0; +20/5; 11.0229; 1; 0.1; relative</row>
      <row>nomoto_K; 6; 0; -20/5; 0.0952; 1; 0.1; relative</row>
      <row>nomoto_T; 6; 0; -20/5; 11.0037; 1; 0.1; relative</row>
      <row>nomoto_K; 6; 0; +10/2.5; 0.1851; 0.5; 0.15; relative</row>
      <row>nomoto_T; 6; 0; +10/2.5; 22.774; 0.5; 0.15; relative</row>
      <row>nomoto_K; 6; 0; -10/2.5; 0.1368; 0.5; 0.15; relative</row>
      <row>nomoto_T; 6; 0; -10/2.5; 17.4565; 0.5; 0.15; relative</row>
      <row>nomoto_K; 8; 0; +20/5; 0.1378; 1; 0.1; relative</row>
      <row>nomoto_T; 8; 0; +20/5; 8.904; 1; 0.1; relative</row>
      <row>nomoto_K; 8; 0; -20/5; 0.138; 1; 0.1; relative</row>
      <row>nomoto_T; 8; 0; -20/5; 8.8458; 1; 0.1; relative</row>
      <row>nomoto_K; 8; 0; +10/2.5; 0.2415; 0.5; 0.15; relative</row>
      <row>nomoto_T; 8; 0; +10/2.5; 17.3859; 0.5; 0.15; relative</row>
      <row>nomoto_K; 8; 0; -10/2.5; 0.2128; 0.5; 0.15; relative</row>
      <row>nomoto_T; 8; 0; -10/2.5; 14.3581; 0.5; 0.15; relative</row>
      <row>nomoto_K_ratio; 8; 4; +20/5; 1.1351; 2; 0.05; absolute</row>
      <row>nomoto_T_ratio; 8; 4; +20/5; 1.0305; 2; 0.05; absolute</row>
      <row>nomoto_K_ratio; 8; 4; -20/5; 1.1075; 2; 0.05; absolute</row>
      <row>nomoto_T_ratio; 8; 4; -20/5; 1.0943; 2; 0.05; absolute</row>
    </table>
  </stage>
  <stage name="UKC 35 % (h/T 1.35)" ukc="35">
    <table name="parameters">
      <col name="name" type="string"/><col name="file" type="string"/><col name="table" type="string"/><col name="columns" type="string"/><col name="rows" type="string"/><col name="lower"/><col name="upper"/><col name="initial"/>
      <row>resistance_35; hull.xml; X_beta; T/h=0.7407; all; 0.3; 4; 1.492</row>
      <row>sway_35; hull.xml; Y_beta; T/h=0.7407; all; 0.1; 5; 0.9067</row>
      <row>yaw_drift_35; hull.xml; N_beta; T/h=0.7407; all; 0.2; 5; 0.8891</row>
      <row>yaw_damping_35; hull.xml; N_gamma; T/h=0.7407; all; 0.2; 5; 1.073</row>
      <row>rudder_35; ship.xml; C_N; T/h=0.7407; all; 0.3; 3; 0.5422</row>
      <row>sway_yaw_35; hull.xml; Y_gamma; T/h=0.7407; all; 0.2; 5; 1.206</row>
      <row>yaw_coupling_35; hull.xml; N_chi; T/h=0.7407; all; 0.1; 5; 2.542</row>
      <row>yaw_damping_small_35; hull.xml; N_gamma; T/h=0.7407; taper:12; 0.2; 5; 0.327</row>
      <row>yaw_damping_speed_35; hull.xml; N_gamma_speed_factor; T/h=0.7407; at:0.4; 0.3; 3; 1.278</row>
      <row>yaw_drift_speed_35; hull.xml; N_beta_speed_factor; T/h=0.7407; at:0.4; 0.3; 3; 1.264</row>
    </table>
    <table name="targets">
      <col name="kind" type="string"/><col name="speed" unit="kn"/><col name="ref_speed" unit="kn"/><col name="zigzag" type="string"/><col name="value"/><col name="weight"/><col name="tolerance"/><col name="tolerance_type" type="string"/>
      <row>self_propulsion; 4; 0; -; 3.9400; 1; 0.05; relative</row>
      <row>self_propulsion; 6; 0; -; 5.8969; 1; 0.05; relative</row>
      <row>self_propulsion; 8; 0; -; 7.8669; 1; 0.05; relative</row>
      <row>self_propulsion; 11; 0; -; 10.8219; 1; 0.05; relative</row>
      <row>self_propulsion; 13; 0; -; 13.1333; 1; 0.05; relative</row>
      <row>overshoot1; 8; 0; +20/5; 4.5; 2; 0.75; absolute</row>
      <row>overshoot2; 8; 0; +20/5; 6.5; 2; 0.75; absolute</row>
      <row>nomoto_K; 4; 0; +20/5; 0.055; 1; 0.1; relative</row>
      <row>nomoto_T; 4; 0; +20/5; 10.3774; 1; 0.1; relative</row>
      <row>nomoto_K; 4; 0; -20/5; 0.0543; 1; 0.1; relative</row>
      <row>nomoto_T; 4; 0; -20/5; 10.2219; 1; 0.1; relative</row>
      <row>nomoto_K; 4; 0; +10/2.5; 0.0885; 0.5; 0.15; relative</row>
      <row>nomoto_T; 4; 0; +10/2.5; 19.4615; 0.5; 0.15; relative</row>
      <row>nomoto_K; 4; 0; -10/2.5; 0.1019; 0.5; 0.15; relative</row>
      <row>nomoto_T; 4; 0; -10/2.5; 24.4253; 0.5; 0.15; relative</row>
      <row>nomoto_K; 6; 0; +20/5; 0.0819; 1; 0.1; relative</row>
      <row>nomoto_T; 6; 0; +20/5; 6.9676; 1; 0.1; relative</row>
      <row>nomoto_K; 6; 0; -20/5; 0.0846; 1; 0.1; relative</row>
      <row>nomoto_T; 6; 0; -20/5; 6.9494; 1; 0.1; relative</row>
      <row>nomoto_K; 6; 0; +10/2.5; 0.1073; 0.5; 0.15; relative</row>
      <row>nomoto_T; 6; 0; +10/2.5; 10.2005; 0.5; 0.15; relative</row>
      <row>nomoto_K; 6; 0; -10/2.5; 0.1091; 0.5; 0.15; relative</row>
      <row>nomoto_T; 6; 0; -10/2.5; 10.6785; 0.5; 0.15; relative</row>
      <row>nomoto_K; 8; 0; +20/5; 0.113; 1; 0.1; relative</row>
      <row>nomoto_T; 8; 0; +20/5; 5.3875; 1; 0.1; relative</row>
      <row>nomoto_K; 8; 0; -20/5; 0.1163; 1; 0.1; relative</row>
      <row>nomoto_T; 8; 0; -20/5; 5.362; 1; 0.1; relative</row>
      <row>nomoto_K; 8; 0; +10/2.5; 0.1412; 0.5; 0.15; relative</row>
      <row>nomoto_T; 8; 0; +10/2.5; 7.5504; 0.5; 0.15; relative</row>
      <row>nomoto_K; 8; 0; -10/2.5; 0.1277; 0.5; 0.15; relative</row>
      <row>nomoto_T; 8; 0; -10/2.5; 6.401; 0.5; 0.15; relative</row>
      <row>nomoto_K_ratio; 8; 4; +20/5; 1.0273; 2; 0.05; absolute</row>
      <row>nomoto_T_ratio; 8; 4; +20/5; 1.0383; 2; 0.05; absolute</row>
      <row>nomoto_K_ratio; 8; 4; -20/5; 1.0709; 2; 0.05; absolute</row>
      <row>nomoto_T_ratio; 8; 4; -20/5; 1.0491; 2; 0.05; absolute</row>
    </table>
  </stage>
  <stage name="UKC 20 % (h/T 1.2)" ukc="20">
    <table name="parameters">
      <col name="name" type="string"/><col name="file" type="string"/><col name="table" type="string"/><col name="columns" type="string"/><col name="rows" type="string"/><col name="lower"/><col name="upper"/><col name="initial"/>
      <row>resistance_20; hull.xml; X_beta; T/h=0.8333; all; 0.3; 4; 1.734</row>
      <row>sway_20; hull.xml; Y_beta; T/h=0.8333; all; 0.1; 5; 1.235</row>
      <row>yaw_drift_20; hull.xml; N_beta; T/h=0.8333; all; 0.2; 5; 0.5992</row>
      <row>yaw_damping_20; hull.xml; N_gamma; T/h=0.8333; all; 0.2; 5; 1.188</row>
      <row>rudder_20; ship.xml; C_N; T/h=0.8333; all; 0.3; 3; 0.4952</row>
      <row>sway_yaw_20; hull.xml; Y_gamma; T/h=0.8333; all; 0.2; 5; 1.465</row>
      <row>yaw_coupling_20; hull.xml; N_chi; T/h=0.8333; all; 0.1; 5; 4.545</row>
      <row>yaw_damping_small_20; hull.xml; N_gamma; T/h=0.8333; taper:12; 0.2; 5; 0.5818</row>
      <row>yaw_damping_speed_20; hull.xml; N_gamma_speed_factor; T/h=0.8333; at:0.4; 0.3; 3; 0.884</row>
      <row>yaw_drift_speed_20; hull.xml; N_beta_speed_factor; T/h=0.8333; at:0.4; 0.3; 3; 1.416</row>
    </table>
    <table name="targets">
      <col name="kind" type="string"/><col name="speed" unit="kn"/><col name="ref_speed" unit="kn"/><col name="zigzag" type="string"/><col name="value"/><col name="weight"/><col name="tolerance"/><col name="tolerance_type" type="string"/>
      <row>self_propulsion; 4; 0; -; 4.1501; 1; 0.05; relative</row>
      <row>self_propulsion; 6; 0; -; 6.2252; 1; 0.05; relative</row>
      <row>self_propulsion; 8; 0; -; 8.3003; 1; 0.05; relative</row>
      <row>self_propulsion; 11; 0; -; 11.4260; 1; 0.05; relative</row>
      <row>overshoot1; 8; 0; +20/5; 3.6; 2; 0.75; absolute</row>
      <row>overshoot2; 8; 0; +20/5; 4.4; 2; 0.75; absolute</row>
      <row>nomoto_K; 4; 0; +20/5; 0.0359; 1; 0.1; relative</row>
      <row>nomoto_T; 4; 0; +20/5; 6.2822; 1; 0.1; relative</row>
      <row>nomoto_K; 4; 0; -20/5; 0.0356; 1; 0.1; relative</row>
      <row>nomoto_T; 4; 0; -20/5; 6.3107; 1; 0.1; relative</row>
      <row>nomoto_K; 4; 0; +10/2.5; 0.0461; 0.5; 0.15; relative</row>
      <row>nomoto_T; 4; 0; +10/2.5; 8.4759; 0.5; 0.15; relative</row>
      <row>nomoto_K; 4; 0; -10/2.5; 0.0497; 0.5; 0.15; relative</row>
      <row>nomoto_T; 4; 0; -10/2.5; 8.885; 0.5; 0.15; relative</row>
      <row>nomoto_K; 6; 0; +20/5; 0.0593; 1; 0.1; relative</row>
      <row>nomoto_T; 6; 0; +20/5; 4.4984; 1; 0.1; relative</row>
      <row>nomoto_K; 6; 0; -20/5; 0.0569; 1; 0.1; relative</row>
      <row>nomoto_T; 6; 0; -20/5; 4.3758; 1; 0.1; relative</row>
      <row>nomoto_K; 6; 0; +10/2.5; 0.0656; 0.5; 0.15; relative</row>
      <row>nomoto_T; 6; 0; +10/2.5; 5.4578; 0.5; 0.15; relative</row>
      <row>nomoto_K; 6; 0; -10/2.5; 0.0744; 0.5; 0.15; relative</row>
      <row>nomoto_T; 6; 0; -10/2.5; 5.4332; 0.5; 0.15; relative</row>
      <row>nomoto_K; 8; 0; +20/5; 0.0813; 1; 0.1; relative</row>
      <row>nomoto_T; 8; 0; +20/5; 3.255; 1; 0.1; relative</row>
      <row>nomoto_K; 8; 0; -20/5; 0.0828; 1; 0.1; relative</row>
      <row>nomoto_T; 8; 0; -20/5; 3.289; 1; 0.1; relative</row>
      <row>nomoto_K; 8; 0; +10/2.5; 0.0979; 0.5; 0.15; relative</row>
      <row>nomoto_T; 8; 0; +10/2.5; 4.2762; 0.5; 0.15; relative</row>
      <row>nomoto_K; 8; 0; -10/2.5; 0.0942; 0.5; 0.15; relative</row>
      <row>nomoto_T; 8; 0; -10/2.5; 4.0729; 0.5; 0.15; relative</row>
      <row>nomoto_K_ratio; 8; 4; +20/5; 1.1323; 2; 0.05; absolute</row>
      <row>nomoto_T_ratio; 8; 4; +20/5; 1.0363; 2; 0.05; absolute</row>
      <row>nomoto_K_ratio; 8; 4; -20/5; 1.1629; 2; 0.05; absolute</row>
      <row>nomoto_T_ratio; 8; 4; -20/5; 1.0424; 2; 0.05; absolute</row>
    </table>
  </stage>
  <stage name="UKC 10 % (h/T 1.1)" ukc="10">
    <table name="parameters">
      <col name="name" type="string"/><col name="file" type="string"/><col name="table" type="string"/><col name="columns" type="string"/><col name="rows" type="string"/><col name="lower"/><col name="upper"/><col name="initial"/>
      <row>resistance_10; hull.xml; X_beta; T/h=0.9091; all; 0.3; 4; 2.147</row>
      <row>sway_10; hull.xml; Y_beta; T/h=0.9091; all; 0.1; 5; 0.8189</row>
      <row>yaw_drift_10; hull.xml; N_beta; T/h=0.9091; all; 0.2; 5; 0.3148</row>
      <row>yaw_damping_10; hull.xml; N_gamma; T/h=0.9091; all; 0.2; 5; 0.6611</row>
      <row>rudder_10; ship.xml; C_N; T/h=0.9091; all; 0.3; 3; 0.5459</row>
      <row>sway_yaw_10; hull.xml; Y_gamma; T/h=0.9091; all; 0.2; 5; 0.4299</row>
      <row>yaw_coupling_10; hull.xml; N_chi; T/h=0.9091; all; 0.1; 5; 4.545</row>
      <row>yaw_damping_small_10; hull.xml; N_gamma; T/h=0.9091; taper:12; 0.2; 5; 0.6186</row>
      <row>yaw_damping_speed_10; hull.xml; N_gamma_speed_factor; T/h=0.9091; at:0.4; 0.3; 3; 0.9763</row>
      <row>yaw_drift_speed_10; hull.xml; N_beta_speed_factor; T/h=0.9091; at:0.4; 0.3; 3; 1.299</row>
    </table>
    <table name="targets">
      <col name="kind" type="string"/><col name="speed" unit="kn"/><col name="ref_speed" unit="kn"/><col name="zigzag" type="string"/><col name="value"/><col name="weight"/><col name="tolerance"/><col name="tolerance_type" type="string"/>
      <row>self_propulsion; 4; 0; -; 4.492; 1; 0.05; relative</row>
      <row>self_propulsion; 6; 0; -; 6.737; 1; 0.05; relative</row>
      <row>self_propulsion; 8; 0; -; 8.983; 1; 0.05; relative</row>
      <row>overshoot1; 8; 0; +20/5; 2.8; 2; 0.75; absolute</row>
      <row>overshoot2; 8; 0; +20/5; 3.0; 2; 0.75; absolute</row>
      <row>nomoto_K; 4; 0; +20/5; 0.0317; 1; 0.1; relative</row>
      <row>nomoto_T; 4; 0; +20/5; 4.6467; 1; 0.1; relative</row>
      <row>nomoto_K; 4; 0; -20/5; 0.0345; 1; 0.1; relative</row>
      <row>nomoto_T; 4; 0; -20/5; 4.594; 1; 0.1; relative</row>
      <row>nomoto_K; 4; 0; +10/2.5; 0.0361; 0.5; 0.15; relative</row>
      <row>nomoto_T; 4; 0; +10/2.5; 5.0267; 0.5; 0.15; relative</row>
      <row>nomoto_K; 4; 0; -10/2.5; 0.0421; 0.5; 0.15; relative</row>
      <row>nomoto_T; 4; 0; -10/2.5; 6.2803; 0.5; 0.15; relative</row>
      <row>nomoto_K; 6; 0; +20/5; 0.0463; 1; 0.1; relative</row>
      <row>nomoto_T; 6; 0; +20/5; 3.1574; 1; 0.1; relative</row>
      <row>nomoto_K; 6; 0; -20/5; 0.0513; 1; 0.1; relative</row>
      <row>nomoto_T; 6; 0; -20/5; 2.7946; 1; 0.1; relative</row>
      <row>nomoto_K; 6; 0; +10/2.5; 0.0639; 0.5; 0.15; relative</row>
      <row>nomoto_T; 6; 0; +10/2.5; 4.6449; 0.5; 0.15; relative</row>
      <row>nomoto_K; 6; 0; -10/2.5; 0.0681; 0.5; 0.15; relative</row>
      <row>nomoto_T; 6; 0; -10/2.5; 4.5999; 0.5; 0.15; relative</row>
      <row>nomoto_K; 8; 0; +20/5; 0.068; 1; 0.1; relative</row>
      <row>nomoto_T; 8; 0; +20/5; 2.5821; 1; 0.1; relative</row>
      <row>nomoto_K; 8; 0; -20/5; 0.072; 1; 0.1; relative</row>
      <row>nomoto_T; 8; 0; -20/5; 2.2735; 1; 0.1; relative</row>
      <row>nomoto_K; 8; 0; +10/2.5; 0.0797; 0.5; 0.15; relative</row>
      <row>nomoto_T; 8; 0; +10/2.5; 3.3311; 0.5; 0.15; relative</row>
      <row>nomoto_K; 8; 0; -10/2.5; 0.0796; 0.5; 0.15; relative</row>
      <row>nomoto_T; 8; 0; -10/2.5; 3.317; 0.5; 0.15; relative</row>
      <row>nomoto_K_ratio; 8; 4; +20/5; 1.0726; 2; 0.05; absolute</row>
      <row>nomoto_T_ratio; 8; 4; +20/5; 1.1114; 2; 0.05; absolute</row>
      <row>nomoto_K_ratio; 8; 4; -20/5; 1.0435; 2; 0.05; absolute</row>
      <row>nomoto_T_ratio; 8; 4; -20/5; 0.9898; 2; 0.05; absolute</row>
    </table>
  </stage>
</calibration>
