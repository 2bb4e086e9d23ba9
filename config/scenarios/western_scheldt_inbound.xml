<?xml version="1.0" encoding="UTF-8"?>
<!-- Thesis 7.7.3.3: the Q-Flex LNG carrier (config/ships/qflex_lng, T = 12.0 m) inbound in the
     Western Scheldt from the Vlissingen roads towards Deurganckdok at 12 kn, on the real
     bathymetry (Deltares D-Flow FM net, 2012, bed levels in m NAP) with the observed Vlissingen
     water level (Rijkswaterstaat, 2018, m NAP) propagated up the estuary as a progressive wave of
     15 m/s (about 1.5 h from Vlissingen to Antwerp; the amplification of the tide upstream is not
     modelled). No currents: the shared data hold no hydrodynamic currents for the Western
     Scheldt. Local frame: origin at the Vlissingen gauge (51.4439 N, 3.5976 E), x north, y east.
     The departure time is the study's sweep axis (config/studies/western_scheldt_tidal.xml);
     start_time here is one of them (on 3 January 2018 the Vlissingen record has high water
     near 01:20 (+2.36 m NAP) and 13:30 (+3.60 m), low water near 08:00 (-1.39 m) UTC). -->
<scenario name="western_scheldt_inbound">
  <coeff name="ship" type="string" value="../ships/qflex_lng"/>
  <coeff name="autopilot" type="string" value="../autopilots/qflex_track_western_scheldt.xml"/>
  <coeff name="speed" unit="kn" type="real" value="12"/>
  <coeff name="x0" unit="m" type="real" value="-869.7" comment="first waypoint"/>
  <coeff name="y0" unit="m" type="real" value="2880.3"/>
  <coeff name="heading" unit="deg" type="real" value="27.49" comment="along the first leg"/>
  <coeff name="start_time" type="string" value="2018-01-03T05:20:00Z"/>
  <coeff name="stop_on_bank_contact" type="integer" value="0" comment="on a mesh a bank contact (water shallower than the draft within half a beam of the centreline) is recorded, making the departure inadmissible, and the transit goes on; grounding ends it (docs/studies.md)"/>
  <coeff name="dt" unit="s" type="real" value="0.2"/>
  <coeff name="control_period" unit="s" type="real" value="1"/>
  <coeff name="output_period" unit="s" type="real" value="10"/>
  <coeff name="duration" unit="s" type="real" value="14000"/>
  <environment>
    <bathymetry type="mesh" file="../../../shared/data/waterways/western_scheldt/westerscheldt_net.nc">
      <coeff name="origin_lat" unit="deg" type="real" value="51.4439"/>
      <coeff name="origin_lon" unit="deg" type="real" value="3.5976"/>
    </bathymetry>
    <water_level type="gauge" file="../../../shared/data/waterways/western_scheldt/vlissingen_waterlevel_2018q1.noos">
      <coeff name="celerity" unit="m/s" type="real" value="15"/>
      <coeff name="channel_axis" type="string" value="../../tracks/western_scheldt_inbound.csv" comment="the lag is measured along the planned track (docs/environment.md, Tide gauges)"/>
    </water_level>
  </environment>
</scenario>
