<?xml version="1.0" encoding="UTF-8"?>
<!-- VOLG_BAAN, the prescience model based track controller (thesis 7.2.1), setting 2 of thesis
     Table 7.8 (c_F, c_M, c_A = 1.0, 1.0, 0.5; dt = 90 s; d_delta = 2 deg; dt_delta = 2 s;
     dt_n = 60 s; RunFreq 5 Hz), for the Q-Flex LNG carrier (config/ships/qflex_lng, full scale) on
     the Panama Canal track (Table 7.5, WP1 -> WP41). The propeller candidates are the ship's
     telegraph positions dead slow, slow, half, harbour full (ship.xml <engine>, Table 6.7).
     The speed table only feeds the desired_speed column: the cost (7.1) has no speed term.
     Fields: docs/autopilot.md ("VOLG_BAAN"). Study: `ftsim pmtc-study` (docs/pmtc_study.md). -->
<autopilot>
  <coeff name="type_auto" unit="-" type="string" value="VOLG_BAAN"/>
  <coeff name="vaarlengte" unit="-" type="real" value="27000" comment="baanafstand (m): stop 350 m before WP41, where the canal section ends (track 27350 m)"/>
  <coeff name="track" unit="-" type="string" value="../../tracks/panama_canal.xml"/>
  <coeff name="WaypointSelect" unit="-" type="real" value="0.5" comment="bookkeeping only (waypoint events, end of track)"/>
  <coeff name="AANTAL_ROEREN" unit="-" type="integer" value="2" comment="aantal ROEREN"/>
  <col name="nr_roer" type="integer" unit="-"/>
  <col name="roerstand" type="real" unit="graden" comment="roerhoek, positief naar BB"/>
  <col name="status" type="integer" unit="-" comment="0 defect, 1 halve werking, 2 normale werking"/>
  <row>1; 0; 2</row>
  <row>2; 0; 2</row>
  <coeff name="PMTC_Setting" unit="-" type="integer" value="2" comment="Table 7.8: c_F = 1.0, c_M = 1.0, c_A = 0.5"/>
  <coeff name="PMTC_Horizon" unit="s" type="real" value="90" comment="fixed prediction horizon dt"/>
  <coeff name="PMTC_RudderStep" unit="deg" type="real" value="2"/>
  <coeff name="PMTC_RudderPeriod" unit="s" type="real" value="2"/>
  <coeff name="PMTC_PropellerPeriod" unit="s" type="real" value="60"/>
  <coeff name="RunFreq" unit="Hz" type="real" value="5"/>
  <col name="auto_positie" type="real" unit="m" comment="positie op m waarop snelheid gewenst is"/>
  <col name="auto_snelheid" type="real" unit="kn" comment="gewenste snelheid op positie"/>
  <row>0; 8</row>
  <row>30000; 8</row>
</autopilot>
