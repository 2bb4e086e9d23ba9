<?xml version="1.0" encoding="UTF-8"?>
<!-- TRACKCONTROL through the Panama Canal (thesis 7.6, Table 7.5) with the propeller-adaptive PID
     (ControllerType 10) and the PI speed controller (thesis 5.9), FULL SCALE, Q-Flex LNG carrier
     (config/ships/qflex_lng) at 8 kn, h/T = 1.2 (14.4 m canal, 12.0 m draft).
     Gains and cLookAhead are what the design chain of docs/design_workflow.md writes (section
     "The shipped Panama autopilot" gives the commands; its output is this file byte for byte):
       ftsim zigzag --ship config/ships/qflex_lng --speed-kn 8 --ukc 20 --rudder 20 --heading 20
       ftsim identify (nomoto1, nls): K = 0.009489 1/s, T = 29.93 s
       IMC (5.20-5.22), beta_c = 1.5 s model scale -> 12.99 s full scale (10.3), adaptive
       coefficients at n = 0.9584 rps (Table 10.4): Kpn 13.44, Kin 0.2172 1/s, Kdn 176.9 s
       ftsim autotune config/scenarios/tank_folding_line.xml config/scenarios/panama_canal.xml
         --controller 10 --tune-guidance --max-evals 25 (from those gains and cLookAhead 1.0):
         Kpn 15.73, Kin 0.04484 1/s, Kdn 185.7 s, cLookAhead 0.862; weighted index -27.3 %.
     cLookAhead is the LOS guidance gain that thesis 10.2.2.4 says must be tuned for the ship and
     waterway (range 0.5-2.0); with the default 1.5 these heading gains give a maximum
     cross-track error of 36.4 m over the transit, with 0.862 12.0 m (docs/design_workflow.md).
     Speed controller: Zelfpropulsie alpha = u / n = 4.116 m/s / 0.9584 rps = 4.295 m (full
     scale, Table 6.8 Froude-scaled); Psnelheid = 1/alpha, Isnelheid = 1/(10 alpha) as in
     l7_track_straight_speed.xml; trigger band 0.05 m/s; rpm limiter [0.8, 1.2] x n_expected. -->
<autopilot>
  <coeff name="type_auto" unit="-" type="string" value="TRACKCONTROL"/>
  <coeff name="vaarlengte" unit="-" type="real" value="27000" comment="baanafstand (m): stop 350 m before WP41, where the canal section ends (track 27350 m)"/>
  <coeff name="track" unit="-" type="string" value="../../tracks/panama_canal.xml"/>
  <coeff name="cLookAhead" unit="-" type="real" value="0.862419"/>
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
  <coeff name="COURSECONTROL_P" unit="-" type="real" value="15.7339" comment="Kpn: Kp = Kpn (5.24)"/>
  <coeff name="COURSECONTROL_I" unit="1/s" type="real" value="0.0448434" comment="Kin: Ki = Kin n (5.25)"/>
  <coeff name="COURSECONTROL_D" unit="s" type="real" value="185.668" comment="Kdn: Kd = Kdn / n (5.26)"/>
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
