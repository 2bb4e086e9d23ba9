<?xml version="1.0" encoding="UTF-8"?>
<!-- TRACKCONTROL through the folding line of thesis 7.4.2 (full-scale equivalent of the tank test) with
     the fuzzy PID (thesis 5.6) (ControllerType 20), FULL SCALE, Q-Flex LNG carrier (config/ships/qflex_lng) at 8 kn,
     h/T = 1.2, constant self-propulsion rate; the same guidance as qflex_track_folding_adaptive_pid.xml.
     Gains from the design chain (docs/design_workflow.md): ftsim zigzag 20/20 at 8 kn, 20 % UKC ->
     ftsim identify (nomoto1, nls): K = 0.009489 1/s, T = 29.93 s -> ftsim tune --method imc
     --beta 1.5 --scale 75 (beta_c = 12.99 s full scale): Kp = 13.44, Ki = 0.2082 1/s, Kd = 184.6 s
     at the self-propulsion rate n = 0.9596 rps. -->
<autopilot>
  <coeff name="type_auto" unit="-" type="string" value="TRACKCONTROL"/>
  <coeff name="vaarlengte" unit="-" type="real" value="4350" comment="baanafstand (m): the track length"/>
  <coeff name="track" unit="-" type="string" value="../../tracks/folding_line_full_scale.xml"/>
  <coeff name="cLookAhead" unit="-" type="real" value="1.0"/>
  <coeff name="WaypointSelect" unit="-" type="real" value="0.25" comment="R_k = 0.25 L for the short tank segments"/>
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
  <coeff name="ControllerType" unit="-" type="integer" value="20"/>
  <coeff name="Strategy" unit="-" type="integer" value="0"/>
  <coeff name="COURSECONTROL_P" unit="-" type="real" value="13.4417" comment="Kp (5.20)"/>
  <coeff name="COURSECONTROL_I" unit="1/s" type="real" value="0.208156" comment="Ki (5.21)"/>
  <coeff name="COURSECONTROL_D" unit="s" type="real" value="184.618" comment="Kd (5.22)"/>
  <coeff name="FuzzyMembership" unit="-" type="integer" value="1" comment="1 triangular"/>
  <coeff name="MaxMainError" unit="rad" type="real" value="0.0454" comment="K_u K_e = (35 deg / 3)(3 / 0.0454) = 13.4 = the IMC Kp"/>
  <coeff name="MaxDerivedError" unit="rad/s" type="real" value="0.00331" comment="K_u K_c = 0.611 / 0.00331 = 185 s = the IMC Kd"/>
  <coeff name="MaxPvariation" unit="-" type="real" value="0.004" comment="per control step (0.03 % of Kp)"/>
  <coeff name="MaxIvariation" unit="1/s" type="real" value="2e-05" comment="per control step (0.01 % of Ki)"/>
  <coeff name="MaxDvariation" unit="s" type="real" value="0.05" comment="per control step (0.03 % of Kd)"/>
  <coeff name="SpeedControl" unit="-" type="integer" value="0" comment="constant propeller rate, as in the tank tests"/>
</autopilot>
