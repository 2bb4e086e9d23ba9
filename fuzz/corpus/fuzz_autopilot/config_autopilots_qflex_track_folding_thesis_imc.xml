<?xml version="1.0" encoding="UTF-8"?>
<!-- TRACKCONTROL along the folding line of thesis 7.4.2 with the THESIS'S OWN GAINS (7.4.2), IMC-tuned PID (ControllerType 0): Kp 3.73, Ki 0.03 1/s, Kd 48.65 s,
     full-scale Q-Flex LNG carrier (config/ships/qflex_lng) at 8 kn, 20 % UKC.
     Thesis 7.4.2 gives the gains of its simulations without their unit convention. They are
     FULL-SCALE values with n the full-scale propeller rate: with n = 0.958 rps (8 kn, 20 % UKC,
     Table 6.8 / sqrt(75)) the adaptive gains give Ki = Kin n = 0.029 1/s and Kd = Kdn / n = 45 s,
     which is the IMC set's Ki = 0.03 1/s, Kd = 48.65 s; at model scale (n = 8.3 rps) they would
     give Kd = 5.2 s against 48.65 s. Gains per degree and per degree: ftsim's heading gains are
     rad/rad, the same numbers. Left open by the thesis and chosen here: cLookAhead 1.0 (its default 1.5,
     10.2.2.4, gives 0.28-0.34 m model scale), WaypointSelect 0.5 (its default), the rudder rate and steering dead time of
     the ship file (22.5 deg/s model scale, thesis 6.2.2.2; 0.8 s model scale), constant propeller rate (as in the
     tank tests). docs/autopilot.md, "The thesis's gains (7.4.2)". -->
<autopilot>
  <coeff name="type_auto" unit="-" type="string" value="TRACKCONTROL"/>
  <coeff name="vaarlengte" unit="-" type="real" value="4350" comment="baanafstand (m): the track length"/>
  <coeff name="track" unit="-" type="string" value="../../tracks/folding_line_full_scale.xml"/>
  <coeff name="cLookAhead" unit="-" type="real" value="1.0" comment="left open by 7.4.2; as the shipped tank files, chosen from a sweep 0.9-1.5 (docs/autopilot.md)"/>
  <coeff name="WaypointSelect" unit="-" type="real" value="0.5" comment="the thesis default"/>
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
  <coeff name="ControllerType" unit="-" type="integer" value="0"/>
  <coeff name="Strategy" unit="-" type="integer" value="0"/>
  <coeff name="COURSECONTROL_P" unit="-" type="real" value="3.73" comment="Kp"/>
  <coeff name="COURSECONTROL_I" unit="1/s" type="real" value="0.03" comment="Ki"/>
  <coeff name="COURSECONTROL_D" unit="s" type="real" value="48.65" comment="Kd"/>
  <coeff name="SpeedControl" unit="-" type="integer" value="0" comment="constant propeller rate, as in the tank tests"/>
</autopilot>
