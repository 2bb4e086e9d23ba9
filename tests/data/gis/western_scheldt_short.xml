<?xml version="1.0" encoding="UTF-8"?>
<!-- The Western Scheldt inbound transit of config/scenarios/western_scheldt_inbound.xml cut to
     its first 900 s (the Vlissingen bend, about 5.5 km): the GIS export and HTML report tests
     (tests/gis/, docs/gis.md) need a real waterway in EPSG:28992, not the whole 3.3 h transit. -->
<scenario name="western_scheldt_short">
  <coeff name="ship" type="string" value="../../../config/ships/qflex_lng"/>
  <coeff name="autopilot" type="string" value="../../../config/autopilots/qflex_track_western_scheldt.xml"/>
  <coeff name="speed" unit="kn" type="real" value="12"/>
  <coeff name="x0" unit="m" type="real" value="-869.7"/>
  <coeff name="y0" unit="m" type="real" value="2880.3"/>
  <coeff name="heading" unit="deg" type="real" value="27.49"/>
  <coeff name="start_time" type="string" value="2018-01-03T05:20:00Z"/>
  <coeff name="stop_on_bank_contact" type="integer" value="0"/>
  <coeff name="dt" unit="s" type="real" value="0.2"/>
  <coeff name="control_period" unit="s" type="real" value="1"/>
  <coeff name="output_period" unit="s" type="real" value="10"/>
  <coeff name="duration" unit="s" type="real" value="900"/>
  <environment>
    <bathymetry type="mesh" file="../../../../shared/data/waterways/western_scheldt/westerscheldt_net.nc">
      <coeff name="origin_lat" unit="deg" type="real" value="51.4439"/>
      <coeff name="origin_lon" unit="deg" type="real" value="3.5976"/>
    </bathymetry>
    <water_level type="gauge" file="../../../../shared/data/waterways/western_scheldt/vlissingen_waterlevel_2018q1.noos">
      <coeff name="celerity" unit="m/s" type="real" value="15"/>
      <coeff name="channel_axis" type="string" value="../../../tracks/western_scheldt_inbound.csv"/>
    </water_level>
  </environment>
</scenario>
