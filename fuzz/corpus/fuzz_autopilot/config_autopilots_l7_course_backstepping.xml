<?xml version="1.0" encoding="UTF-8"?>
<!-- COURSECONTROL, ControllerType 40 (ftsim extension: backstepping, thesis 5.7).
     Ship: config/ships/kvlcc2_mmg_l7 (KVLCC2 L7 model, 1/45.714, L = 7 m), deep water.
     Gains: IMC (thesis 5.20-5.22) from the Nomoto model identified on a 10/10 zigzag of that ship
     at 1.179 m/s (15.5 kn full scale) with ftsim's identify_nomoto: K = 0.349 1/s, T = 22.42 s
     (model scale, internal rudder convention). Nomoto K, T as identified; alpha = 0 (linear model); k1 = 0.1 1/s, k2 = 0.2 1/s, omega = 0.1 1/s: closed-loop natural frequency sqrt(omega^2 + k1 k2) = 0.17 rad/s, damping 0.87.
     Field meanings: thesis appendix 10.2 and docs/autopilot.md. -->
<autopilot>
  <coeff name="type_auto" unit="-" type="string" value="COURSECONTROL" comment="Kies het type autopilot"/>
  <coeff name="Heading" unit="deg" type="real" value="10.0" comment="gewenste koershoek"/>
  <coeff name="vaarlengte" unit="-" type="real" value="1200" comment="tijdstappen van 0.1 s: 120 s at model scale"/>
  <coeff name="AANTAL_ROEREN" unit="-" type="integer" value="1" comment="aantal ROEREN"/>
  <col name="nr_roer" type="integer" unit="-"/>
  <col name="roerstand" type="real" unit="graden" comment="roerhoek, positief naar BB"/>
  <col name="status" type="integer" unit="-" comment="0 defect, 1 halve werking, 2 normale werking"/>
  <row>1; 0; 2</row>
  <coeff name="ControllerType" unit="-" type="integer" value="40"/>
  <coeff name="Strategy" unit="-" type="integer" value="0"/>
  <coeff name="NomotoK" unit="1/s" type="real" value="0.349"/>
  <coeff name="NomotoT" unit="s" type="real" value="22.42"/>
  <coeff name="NomotoAlpha" unit="-" type="real" value="0.0"/>
  <coeff name="BacksteppingK1" unit="1/s" type="real" value="0.1"/>
  <coeff name="BacksteppingOmega" unit="1/s" type="real" value="0.1" comment="ftsim: weight of z2 in V2; 1 = thesis (5.49), far too fast for this ship"/>
  <coeff name="BacksteppingK2" unit="1/s" type="real" value="0.2"/>
</autopilot>
