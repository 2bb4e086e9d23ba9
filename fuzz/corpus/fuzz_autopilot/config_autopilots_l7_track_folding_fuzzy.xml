<?xml version="1.0" encoding="UTF-8"?>
<!-- TRACKCONTROL on the folding line of thesis 7.4.2, fuzzy controller (30).
     Ship: config/ships/kvlcc2_mmg_l7 (KVLCC2 L7 model, 1/45.714, L = 7 m), deep water.
     Gains: IMC (thesis 5.20-5.22) from the Nomoto model identified on a 10/10 zigzag of that ship
     at 1.179 m/s (15.5 kn full scale) with ftsim's identify_nomoto: K = 0.349 1/s, T = 22.42 s
     (model scale, internal rudder convention). Fuzzy scalings tuned on the folding line (sweep in tests): MaxMainError 0.05 rad, MaxDerivedError 0.034 rad/s, cLookAhead 1.3, WaypointSelect 0.25.
     Field meanings: thesis appendix 10.2 and docs/autopilot.md. -->
<autopilot>
  <coeff name="type_auto" unit="-" type="string" value="TRACKCONTROL" comment="Kies het type autopilot"/>
  <coeff name="vaarlengte" unit="-" type="real" value="58" comment="baanafstand (m) for VOLG_BAAN/TRACKCONTROL"/>
  <coeff name="track" unit="-" type="string" value="../../tracks/folding_line.xml" comment="the alg track (ftsim field; relative to this file)"/>
  <coeff name="cLookAhead" unit="-" type="real" value="1.3" comment="L_A = sqrt((|dy| + c L)^2 - dy^2), thesis 4.15"/>
  <coeff name="WaypointSelect" unit="-" type="real" value="0.25" comment="R_k = omega L; 0.25 for the short tank segments"/>
  <coeff name="AANTAL_ROEREN" unit="-" type="integer" value="1" comment="aantal ROEREN"/>
  <col name="nr_roer" type="integer" unit="-"/>
  <col name="roerstand" type="real" unit="graden" comment="roerhoek, positief naar BB"/>
  <col name="status" type="integer" unit="-" comment="0 defect, 1 halve werking, 2 normale werking"/>
  <row>1; 0; 2</row>
  <coeff name="ControllerType" unit="-" type="integer" value="30"/>
  <coeff name="Strategy" unit="-" type="integer" value="0"/>
  <coeff name="FuzzyMembership" unit="-" type="integer" value="1"/>
  <coeff name="MaxMainError" unit="rad" type="real" value="0.05"/>
  <coeff name="MaxDerivedError" unit="rad/s" type="real" value="0.034"/>
</autopilot>
