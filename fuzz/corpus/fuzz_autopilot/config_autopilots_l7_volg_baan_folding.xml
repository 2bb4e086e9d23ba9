<?xml version="1.0" encoding="UTF-8"?>
<!-- VOLG_BAAN (prescience model based track controller, thesis 7.2.1) on the folding line.
     Ship: config/ships/kvlcc2_mmg_l7 (KVLCC2 L7 model, 1/45.714, L = 7 m), deep water.
     Gains: IMC (thesis 5.20-5.22) from the Nomoto model identified on a 10/10 zigzag of that ship
     at 1.179 m/s (15.5 kn full scale) with ftsim's identify_nomoto: K = 0.349 1/s, T = 22.42 s
     (model scale, internal rudder convention). PMTC: horizon dt = xi / u with xi = 7 m (1 L), rudder candidates every 5 deg (the 5 deg of thesis 7.2.1), decisions every 0.5 s, cost weights 1/1/1; prediction step 1 s (model scale); the L7 model has no telegraph table, so the propeller is held at the approach rate (PMTC_Propeller 0).
     Field meanings: thesis appendix 10.2 and docs/autopilot.md. -->
<autopilot>
  <coeff name="type_auto" unit="-" type="string" value="VOLG_BAAN" comment="Kies het type autopilot"/>
  <coeff name="vaarlengte" unit="-" type="real" value="58" comment="baanafstand (m) for VOLG_BAAN/TRACKCONTROL"/>
  <coeff name="track" unit="-" type="string" value="../../tracks/folding_line.xml" comment="the alg track (ftsim field; relative to this file)"/>
  <coeff name="cLookAhead" unit="-" type="real" value="1.3" comment="L_A = sqrt((|dy| + c L)^2 - dy^2), thesis 4.15"/>
  <coeff name="WaypointSelect" unit="-" type="real" value="0.25" comment="R_k = omega L; 0.25 for the short tank segments"/>
  <coeff name="AANTAL_ROEREN" unit="-" type="integer" value="1" comment="aantal ROEREN"/>
  <col name="nr_roer" type="integer" unit="-"/>
  <col name="roerstand" type="real" unit="graden" comment="roerhoek, positief naar BB"/>
  <col name="status" type="integer" unit="-" comment="0 defect, 1 halve werking, 2 normale werking"/>
  <row>1; 0; 2</row>
  <coeff name="PMTC_LookAhead" unit="m" type="real" value="7.0"/>
  <coeff name="PMTC_RudderStep" unit="deg" type="real" value="5.0"/>
  <coeff name="PMTC_RudderPeriod" unit="s" type="real" value="0.5"/>
  <coeff name="PMTC_cF" unit="-" type="real" value="1.0"/>
  <coeff name="PMTC_cM" unit="-" type="real" value="1.0"/>
  <coeff name="PMTC_cA" unit="-" type="real" value="1.0"/>
  <coeff name="PMTC_Propeller" unit="-" type="integer" value="0" comment="0: hold the approach rate"/>
  <coeff name="PMTC_PredictionStep" unit="s" type="real" value="1.0"/>
</autopilot>
