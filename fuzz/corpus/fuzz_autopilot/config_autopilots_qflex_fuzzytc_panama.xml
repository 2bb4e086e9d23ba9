<?xml version="1.0" encoding="UTF-8"?>
<!-- FuzzyTC: TRACKCONTROL with the fuzzy heading controller (ControllerType 30, thesis 5.5) and
     the PI speed controller (5.9), with the settings of thesis Table 7.8: Psi_e,max = 9 deg
     (MaxMainError), dPsi_e/dt,max = 4 deg/s (MaxDerivedError), c = 1.05 (cLookAhead),
     omega_los = 0.5 (WaypointSelect), Kpu = 0.1429 1/m (Psnelheid), Kiu = 0.0143 (Isnelheid),
     RunFreq 40 Hz. Ship: the Q-Flex LNG carrier (config/ships/qflex_lng, full scale) on the
     Panama Canal track at 8 kn. Zelfpropulsie, Vtrigger and the limiter are not in Table 7.8:
     as qflex_track_panama_adaptive_pid_speed.xml (alpha = u / n = 4.295 m from Table 6.8). -->
<autopilot>
  <coeff name="type_auto" unit="-" type="string" value="TRACKCONTROL"/>
  <coeff name="vaarlengte" unit="-" type="real" value="27000" comment="baanafstand (m): stop 350 m before WP41, where the canal section ends (track 27350 m)"/>
  <coeff name="track" unit="-" type="string" value="../../tracks/panama_canal.xml"/>
  <coeff name="cLookAhead" unit="-" type="real" value="1.05" comment="c, Table 7.8"/>
  <coeff name="WaypointSelect" unit="-" type="real" value="0.5" comment="omega_los, Table 7.8"/>
  <coeff name="AANTAL_ROEREN" unit="-" type="integer" value="2" comment="aantal ROEREN"/>
  <col name="nr_roer" type="integer" unit="-"/>
  <col name="roerstand" type="real" unit="graden" comment="roerhoek, positief naar BB"/>
  <col name="status" type="integer" unit="-" comment="0 defect, 1 halve werking, 2 normale werking"/>
  <row>1; 0; 2</row>
  <row>2; 0; 2</row>
  <coeff name="ControllerType" unit="-" type="integer" value="30" comment="fuzzy"/>
  <coeff name="Strategy" unit="-" type="integer" value="0"/>
  <coeff name="FuzzyMembership" unit="-" type="integer" value="1" comment="triangular"/>
  <coeff name="MaxMainError" unit="deg" type="real" value="9" comment="Psi_e,max, Table 7.8"/>
  <coeff name="MaxDerivedError" unit="deg/s" type="real" value="4" comment="dPsi_e/dt,max, Table 7.8"/>
  <coeff name="RunFreq" unit="Hz" type="real" value="40" comment="Table 7.8"/>
  <col name="auto_positie" type="real" unit="m" comment="positie op m waarop snelheid gewenst is"/>
  <col name="auto_snelheid" type="real" unit="kn" comment="gewenste snelheid op positie"/>
  <row>0; 8</row>
  <row>30000; 8</row>
  <coeff name="SpeedControl" unit="-" type="integer" value="1" comment="0: nee; 1: ja"/>
  <coeff name="Psnelheid" unit="-" type="real" value="0.1429" comment="Kpu (1/m), Table 7.8"/>
  <coeff name="Isnelheid" unit="-" type="real" value="0.0143" comment="Kiu, Table 7.8"/>
  <coeff name="Zelfpropulsie" unit="-" type="real" value="4.295" comment="waarde x rps = V in m/s"/>
  <coeff name="Vtrigger" unit="m/s" type="real" value="0.05"/>
  <coeff name="Nlimiter" unit="-" type="real" value="1.2"/>
  <coeff name="Nlimiterlow" unit="-" type="real" value="0.8"/>
</autopilot>
