<?xml version="1.0" encoding="UTF-8"?>
<!-- TRACKCONTROL on the straight tank line with the PI speed controller (thesis 5.9): 1.179 m/s, slowing to 1.0 m/s from 10 m to 40 m.
     Ship: config/ships/kvlcc2_mmg_l7 (KVLCC2 L7 model, 1/45.714, L = 7 m), deep water.
     Gains: IMC (thesis 5.20-5.22) from the Nomoto model identified on a 10/10 zigzag of that ship
     at 1.179 m/s (15.5 kn full scale) with ftsim's identify_nomoto: K = 0.349 1/s, T = 22.42 s
     (model scale, internal rudder convention). beta_c = 3 s: Kp 3.228, Ki 0.1061 1/s, Kd 18.18 s.
     Field meanings: thesis appendix 10.2 and docs/autopilot.md. -->
<autopilot>
  <coeff name="type_auto" unit="-" type="string" value="TRACKCONTROL" comment="Kies het type autopilot"/>
  <coeff name="vaarlengte" unit="-" type="real" value="58" comment="baanafstand (m) for VOLG_BAAN/TRACKCONTROL"/>
  <coeff name="track" unit="-" type="string" value="../../tracks/straight_line.xml" comment="the alg track (ftsim field; relative to this file)"/>
  <coeff name="cLookAhead" unit="-" type="real" value="1.3" comment="L_A = sqrt((|dy| + c L)^2 - dy^2), thesis 4.15"/>
  <coeff name="WaypointSelect" unit="-" type="real" value="0.25" comment="R_k = omega L; 0.25 for the short tank segments"/>
  <coeff name="AANTAL_ROEREN" unit="-" type="integer" value="1" comment="aantal ROEREN"/>
  <col name="nr_roer" type="integer" unit="-"/>
  <col name="roerstand" type="real" unit="graden" comment="roerhoek, positief naar BB"/>
  <col name="status" type="integer" unit="-" comment="0 defect, 1 halve werking, 2 normale werking"/>
  <row>1; 0; 2</row>
  <coeff name="ControllerType" unit="-" type="integer" value="0"/>
  <coeff name="Strategy" unit="-" type="integer" value="0"/>
  <coeff name="COURSECONTROL_P" unit="-" type="real" value="3.228" comment="proportionele roeractie"/>
  <coeff name="COURSECONTROL_I" unit="1/s" type="real" value="0.1061" comment="roeractie t.g.v. een cumulatieve afwijking"/>
  <coeff name="COURSECONTROL_D" unit="s" type="real" value="18.18" comment="roeractie t.g.v. een afwijkende giersnelheid"/>
  <col name="nr" type="integer" unit="-"/>
  <col name="auto_positie" type="real" unit="m" comment="positie op m waarop snelheid gewenst is"/>
  <col name="auto_snelheid" type="real" unit="m/s" comment="gewenste snelheid in m/s op positie"/>
  <row>1; 10; 1.179</row>
  <row>2; 40; 1.0</row>
  <coeff name="SpeedControl" unit="-" type="integer" value="1" comment="0: nee; 1: ja"/>
  <coeff name="Psnelheid" unit="-" type="real" value="10.0373" comment="1/alpha (5.59)"/>
  <coeff name="Isnelheid" unit="-" type="real" value="1.0037" comment="1/(10 alpha)"/>
  <coeff name="Zelfpropulsie" unit="-" type="real" value="0.09963" comment="waarde x rps = V in m/s: 1.179 m/s at 11.834 rps (steady_approach)"/>
  <coeff name="Vtrigger" unit="m/s" type="real" value="0.01"/>
  <coeff name="Nlimiter" unit="-" type="real" value="1.1"/>
  <coeff name="Nlimiterlow" unit="-" type="real" value="0.9"/>
</autopilot>
