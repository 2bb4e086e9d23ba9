<?xml version="1.0" encoding="UTF-8"?>
<!-- TRACKCONTROL inbound in the Western Scheldt (thesis 7.7.3.3), Vlissingen to Deurganckdok on
     tracks/western_scheldt_inbound.csv (planned over the D-Flow FM net by ftsim plan, TFMS; see
     the track's header), FULL SCALE Q-Flex LNG carrier (config/ships/qflex_lng) at 12 kn.
     Controller, gains and speed controller as config/autopilots/qflex_track_panama_adaptive_pid_speed.xml
     (IMC gains from the recorded Nomoto model; the adaptive coefficients are Froude invariant),
     with the speed table at 12 kn. -->
<autopilot>
  <coeff name="type_auto" unit="-" type="string" value="TRACKCONTROL"/>
  <coeff name="vaarlengte" unit="-" type="real" value="73450" comment="baanafstand (m): the planned track (73.55 km since its datum move, docs/environment.md) ends before the shallow approach to the Deurganckdok entrance, where the 2012 net is 8-10 m deep"/>
  <coeff name="track" unit="-" type="string" value="../../tracks/western_scheldt_inbound.csv"/>
  <coeff name="cLookAhead" unit="-" type="real" value="1.5"/>
  <coeff name="WaypointSelect" unit="-" type="real" value="0.5"/>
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
  <col name="auto_positie" type="real" unit="m" comment="positie op m waarop snelheid gewenst is"/>
  <col name="auto_snelheid" type="real" unit="kn" comment="gewenste snelheid op positie"/>
  <row>0; 12</row>
  <row>90000; 12</row>
  <coeff name="SpeedControl" unit="-" type="integer" value="1" comment="0: nee; 1: ja"/>
  <coeff name="Psnelheid" unit="-" type="real" value="0.2328"/>
  <coeff name="Isnelheid" unit="-" type="real" value="0.02328"/>
  <coeff name="Zelfpropulsie" unit="-" type="real" value="4.295" comment="waarde x rps = V in m/s"/>
  <coeff name="Vtrigger" unit="m/s" type="real" value="0.05"/>
  <coeff name="Nlimiter" unit="-" type="real" value="1.2"/>
  <coeff name="Nlimiterlow" unit="-" type="real" value="0.8"/>
</autopilot>
