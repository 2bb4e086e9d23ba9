<?xml version="1.0" encoding="UTF-8"?>
<!-- TRACKCONTROL on the folding line, adaptive PID (10).
     Ship: config/ships/kvlcc2_mmg_l7 (KVLCC2 L7 model, 1/45.714, L = 7 m), deep water.
     Gains: IMC (thesis 5.20-5.22) from the Nomoto model identified on a 10/10 zigzag of that ship
     at 1.179 m/s (15.5 kn full scale) with ftsim's identify_nomoto: K = 0.349 1/s, T = 22.42 s
     (model scale, internal rudder convention). beta_c = 1 s (Kp 23.96, Ki 0.955 1/s, Kd 56.33 s at n = 11.834 rps), cLookAhead 1.0.
     Field meanings: thesis appendix 10.2 and docs/autopilot.md. -->
<autopilot>
  <coeff name="type_auto" unit="-" type="string" value="TRACKCONTROL" comment="Kies het type autopilot"/>
  <coeff name="vaarlengte" unit="-" type="real" value="58" comment="baanafstand (m) for VOLG_BAAN/TRACKCONTROL"/>
  <coeff name="track" unit="-" type="string" value="../../tracks/folding_line.xml" comment="the alg track (ftsim field; relative to this file)"/>
  <coeff name="cLookAhead" unit="-" type="real" value="1.0" comment="L_A = sqrt((|dy| + c L)^2 - dy^2), thesis 4.15"/>
  <coeff name="WaypointSelect" unit="-" type="real" value="0.25" comment="R_k = omega L; 0.25 for the short tank segments"/>
  <coeff name="AANTAL_ROEREN" unit="-" type="integer" value="1" comment="aantal ROEREN"/>
  <col name="nr_roer" type="integer" unit="-"/>
  <col name="roerstand" type="real" unit="graden" comment="roerhoek, positief naar BB"/>
  <col name="status" type="integer" unit="-" comment="0 defect, 1 halve werking, 2 normale werking"/>
  <row>1; 0; 2</row>
  <coeff name="ControllerType" unit="-" type="integer" value="10"/>
  <coeff name="Strategy" unit="-" type="integer" value="0"/>
  <coeff name="COURSECONTROL_P" unit="-" type="real" value="23.9600" comment="Kpn: Kp = Kpn n^0 (5.24)"/>
  <coeff name="COURSECONTROL_I" unit="1/s" type="real" value="0.080700" comment="Kin: Ki = Kin n (5.25)"/>
  <coeff name="COURSECONTROL_D" unit="s" type="real" value="666.609" comment="Kdn: Kd = Kdn / n (5.26)"/>
</autopilot>
