<?xml version="1.0" encoding="UTF-8"?>
<!-- TRACKCONTROL through the Panama Canal (thesis 7.6, Table 7.5) with the propeller-adaptive PID
     (ControllerType 10) and the PI speed controller (thesis 5.9), FULL SCALE, Q-Flex LNG carrier
     (config/ships/qflex_lng) at 8 kn, h/T = 1.2 (14.4 m canal, 12.0 m draft).
     Gains and cLookAhead from the design chain of docs/design_workflow.md:
       ftsim zigzag --ship config/ships/qflex_lng --speed-kn 8 --ukc 20 --rudder 20 --heading 20
       ftsim identify (nomoto1, nls): K = 0.009489 1/s, T = 29.93 s
       IMC (5.20-5.22), beta_c = 1.5 s model scale -> 12.99 s full scale (10.3), adaptive
       coefficients at n = 0.9584 rps (Table 10.4): Kpn 13.44, Kin 0.2172 1/s, Kdn 176.9 s
       ftsim autotune config/scenarios/tank_folding_line.xml config/scenarios/panama_canal.xml
         --controller 10 --tune-guidance --max-evals 25 (from those gains and cLookAhead 1.0):
         Kpn 18.39, Kin 0.06746 1/s, Kdn 201.1 s, cLookAhead 0.816; weighted index -23.8 %.
     Before (the IMC gains of the recorded Table 6.16 model, 8.80 / 0.1235 / 117.4, cLookAhead 1.5)
     the maximum cross-track error of the transit was 39.3 m; with these it is 11.0 m. Most of
     that comes from the shorter look-ahead: with cLookAhead 1.5 the LOS guidance leaves the ship
     ~25 m off the track where the bank suction needs a steady heading offset, whatever the
     heading gains (docs/design_workflow.md).
     Speed controller: Zelfpropulsie alpha = u / n = 4.116 m/s / 0.9584 rps = 4.295 m (full
     scale, Table 6.8 Froude-scaled); Psnelheid = 1/alpha, Isnelheid = 1/(10 alpha) as in
     l7_track_straight_speed.xml; trigger band 0.05 m/s; rpm limiter [0.8, 1.2] x n_expected. -->
<autopilot>
  <coeff name="type_auto" unit="-" type="string" value="TRACKCONTROL"/>
  <coeff name="vaarlengte" unit="-" type="real" value="27000" comment="baanafstand (m): stop 350 m before WP41, where the canal section ends (track 27350 m)"/>
  <coeff name="track" unit="-" type="string" value="../../tracks/panama_canal.xml"/>
  <coeff name="cLookAhead" unit="-" type="real" value="0.816023"/>
  <coeff name="WaypointSelect" unit="-" type="real" value="0.5"/>
  <coeff name="AANTAL_THRUSTERS" unit="-" type="integer" value="2" comment="aantal THRUSTERS"/>
  <col name="nr" type="integer" unit="-"/>
  <col name="toeren" type="real" unit="omw/s" comment="schroeftoerental in omw/s"/>
  <row>1; 0.9584</row>
  <row>2; 0.9584</row>
  <coeff name="AANTAL_ROEREN" unit="-" type="integer" value="2" comment="aantal ROEREN"/>
  <col name="nr_roer" type="integer" unit="-"/>
  <col name="roerstand" type="real" unit="graden" comment="roerhoek, positief naar BB"/>
  <col name="status" type="integer" unit="-" comment="0 defect, 1 halve werking, 2 normale werking"/>
  <row>1; 0; 2</row>
  <row>2; 0; 2</row>
  <coeff name="ControllerType" unit="-" type="integer" value="10"/>
  <coeff name="Strategy" unit="-" type="integer" value="0"/>
  <coeff name="COURSECONTROL_P" unit="-" type="real" value="18.3881" comment="Kpn: Kp = Kpn (5.24)"/>
  <coeff name="COURSECONTROL_I" unit="1/s" type="real" value="0.067462" comment="Kin: Ki = Kin n (5.25)"/>
  <coeff name="COURSECONTROL_D" unit="s" type="real" value="201.112" comment="Kdn: Kd = Kdn / n (5.26)"/>
  <col name="auto_positie" type="real" unit="m" comment="positie op m waarop snelheid gewenst is"/>
  <col name="auto_snelheid" type="real" unit="kn" comment="gewenste snelheid op positie"/>
  <row>0; 8</row>
  <row>30000; 8</row>
  <coeff name="SpeedControl" unit="-" type="integer" value="1" comment="0: nee; 1: ja"/>
  <coeff name="Psnelheid" unit="-" type="real" value="0.2328"/>
  <coeff name="Isnelheid" unit="-" type="real" value="0.02328"/>
  <coeff name="Zelfpropulsie" unit="-" type="real" value="4.295" comment="waarde x rps = V in m/s"/>
  <coeff name="Vtrigger" unit="m/s" type="real" value="0.05"/>
  <coeff name="Nlimiter" unit="-" type="real" value="1.2"/>
  <coeff name="Nlimiterlow" unit="-" type="real" value="0.8"/>
</autopilot>
