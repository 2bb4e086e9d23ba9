<?xml version="1.0" encoding="UTF-8"?>
<!-- COURSECONTROL, ControllerType 0 (PID, thesis 5.2/5.3), 10 deg course change.
     Ship: config/ships/kvlcc2_mmg_l7 (KVLCC2 L7 model, 1/45.714, L = 7 m), deep water.
     Gains: IMC (thesis 5.20-5.22) from the Nomoto model identified on a 10/10 zigzag of that ship
     at 1.179 m/s (15.5 kn full scale) with ftsim's identify_nomoto: K = 0.349 1/s, T = 22.42 s
     (model scale, internal rudder convention). beta_c = 3 s: Kp 3.228, Ki 0.1061 1/s, Kd 18.18 s.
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
  <coeff name="ControllerType" unit="-" type="integer" value="0"/>
  <coeff name="Strategy" unit="-" type="integer" value="0"/>
  <coeff name="COURSECONTROL_P" unit="-" type="real" value="3.228" comment="proportionele roeractie"/>
  <coeff name="COURSECONTROL_I" unit="1/s" type="real" value="0.1061" comment="roeractie t.g.v. een cumulatieve afwijking"/>
  <coeff name="COURSECONTROL_D" unit="s" type="real" value="18.18" comment="roeractie t.g.v. een afwijkende giersnelheid"/>
</autopilot>
