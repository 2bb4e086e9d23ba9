<?xml version="1.0" encoding="UTF-8"?>
<!-- COURSECONTROL, ControllerType 20 (fuzzy PID, thesis 5.6).
     Ship: config/ships/kvlcc2_mmg_l7 (KVLCC2 L7 model, 1/45.714, L = 7 m), deep water.
     Gains: IMC (thesis 5.20-5.22) from the Nomoto model identified on a 10/10 zigzag of that ship
     at 1.179 m/s (15.5 kn full scale) with ftsim's identify_nomoto: K = 0.349 1/s, T = 22.42 s
     (model scale, internal rudder convention). beta_c = 3 s: Kp 3.228, Ki 0.1061 1/s, Kd 18.18 s. Gain increments per control step (0.053 s at model scale): MaxPvariation 0.01, MaxIvariation 1e-4, MaxDvariation 0.05.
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
  <coeff name="ControllerType" unit="-" type="integer" value="20"/>
  <coeff name="Strategy" unit="-" type="integer" value="0"/>
  <coeff name="COURSECONTROL_P" unit="-" type="real" value="3.228" comment="proportionele roeractie"/>
  <coeff name="COURSECONTROL_I" unit="1/s" type="real" value="0.1061" comment="roeractie t.g.v. een cumulatieve afwijking"/>
  <coeff name="COURSECONTROL_D" unit="s" type="real" value="18.18" comment="roeractie t.g.v. een afwijkende giersnelheid"/>
  <coeff name="FuzzyMembership" unit="-" type="integer" value="1" comment="1 triangular, 2 trapezoidal, 3 gaussian"/>
  <coeff name="MaxMainError" unit="rad" type="real" value="0.19" comment="K_e = 3/0.19 (10.10); Ku Ke = 35 deg / 0.19 rad = 3.2 = the PID's Kp"/>
  <coeff name="MaxDerivedError" unit="rad/s" type="real" value="0.034" comment="K_c = 3/0.034 (10.11); Ku Kc = 18 s = the PID's Kd"/>
  <coeff name="MaxPvariation" unit="-" type="real" value="0.01"/>
  <coeff name="MaxIvariation" unit="1/s" type="real" value="0.0001"/>
  <coeff name="MaxDvariation" unit="s" type="real" value="0.05"/>
</autopilot>
