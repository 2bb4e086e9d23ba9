<?xml version="1.0" encoding="UTF-8"?>
<!-- TRACKCONTROL through the Panama Canal (thesis 7.6, Table 7.5), adaptive PID (10), FULL SCALE.
     Ship: KVLCC2 full scale; canal: docs (218 m, 14.4 m deep, 3:2 slopes).
     Gains: IMC (thesis 5.20-5.22) from the Nomoto model identified on a 10/10 zigzag of that ship
     at 1.179 m/s (15.5 kn full scale) with ftsim's identify_nomoto: K = 0.349 1/s, T = 22.42 s
     (model scale, internal rudder convention). Ship: config/ships/kvlcc2_mmg (full scale). The adaptive coefficients Kpn, Kin, Kdn are Froude invariant, so the model-scale beta_c = 1 s values (beta_c = 6.8 s full scale) are used unchanged (beta_c full scale = sqrt(lambda) beta_c model, thesis 10.3).
     Field meanings: thesis appendix 10.2 and docs/autopilot.md. -->
<autopilot>
  <coeff name="type_auto" unit="-" type="string" value="TRACKCONTROL"/>
  <coeff name="vaarlengte" unit="-" type="real" value="27300" comment="baanafstand (m); the track is shorter (about 26.5 km): ends at the last waypoint"/>
  <coeff name="track" unit="-" type="string" value="../../tracks/panama_canal.xml"/>
  <coeff name="cLookAhead" unit="-" type="real" value="1.5"/>
  <coeff name="WaypointSelect" unit="-" type="real" value="0.5"/>
  <coeff name="AANTAL_ROEREN" unit="-" type="integer" value="1" comment="aantal ROEREN"/>
  <col name="nr_roer" type="integer" unit="-"/>
  <col name="roerstand" type="real" unit="graden" comment="roerhoek, positief naar BB"/>
  <col name="status" type="integer" unit="-" comment="0 defect, 1 halve werking, 2 normale werking"/>
  <row>1; 0; 2</row>
  <coeff name="ControllerType" unit="-" type="integer" value="10"/>
  <coeff name="Strategy" unit="-" type="integer" value="0"/>
  <coeff name="COURSECONTROL_P" unit="-" type="real" value="23.9600" comment="Kpn: Kp = Kpn n^0 (5.24)"/>
  <coeff name="COURSECONTROL_I" unit="1/s" type="real" value="0.080700" comment="Kin: Ki = Kin n (5.25)"/>
  <coeff name="COURSECONTROL_D" unit="s" type="real" value="666.613" comment="Kdn: Kd = Kdn / n (5.26)"/>
</autopilot>
