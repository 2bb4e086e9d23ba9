<?xml version="1.0" encoding="UTF-8"?>
<!-- TRACKCONTROL through the folding line of thesis 7.4.2 (full-scale equivalent of the tank test) with the propeller-adaptive PID
     (ControllerType 10) at the constant self-propulsion rate, FULL SCALE, Q-Flex LNG carrier
     (config/ships/qflex_lng) at 8 kn, h/T = 1.2 (20 % UKC in the tank, Froude-scaled x 75).
     Gains: IMC (thesis 5.20-5.22) from the recorded Nomoto model of the LNG carrier at 8 kn,
     20 % UKC, +20/5 zigzag (Table 6.16, model scale): K = 0.0813 1/s, T = 3.255 s, with
     beta_c = 2 s (model scale, within the thesis's 1..10 s): Kp = 8.80, Ki = 1.025 1/s,
     Kd = 14.15 s at the model self-propulsion rate n = 8.300 rps (Table 6.8). The adaptive
     coefficients Kpn = Kp, Kin = Ki / n, Kdn = Kd n are Froude invariant (Ki ~ 1/sqrt(lambda),
     n ~ 1/sqrt(lambda), Kd ~ sqrt(lambda)), so they hold at full scale unchanged (thesis 10.3).
 -->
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
  <coeff name="ControllerType" unit="-" type="integer" value="10"/>
  <coeff name="Strategy" unit="-" type="integer" value="0"/>
  <coeff name="COURSECONTROL_P" unit="-" type="real" value="8.80" comment="Kpn: Kp = Kpn (5.24)"/>
  <coeff name="COURSECONTROL_I" unit="1/s" type="real" value="0.1235" comment="Kin: Ki = Kin n (5.25)"/>
  <coeff name="COURSECONTROL_D" unit="s" type="real" value="117.4" comment="Kdn: Kd = Kdn / n (5.26)"/>
  <coeff name="SpeedControl" unit="-" type="integer" value="0" comment="constant propeller rate, as in the tank tests"/>
</autopilot>
