<?xml version="1.0" encoding="UTF-8"?>
<!-- The Western Scheldt bathymetry alone (D-Flow FM net, 2012, bed levels in m NAP; frame of
     western_scheldt_inbound.xml: origin at the Vlissingen gauge 51.4439 N 3.5976 E, x north,
     y east), for planning the inbound track over it with a stated water level:
       ftsim plan --bathymetry config/scenarios/western_scheldt_bathymetry.xml --draft 12 \
         --water-level -0.5 --cell 50 --extent -25000,6500,-2000,56000 \
         --start -869.7,2880.3 --goal -17244.1,50397.4 --method tfms --tolerance 30 --out DIR
     (tracks/western_scheldt_inbound.csv; docs/studies.md). As a run: the inbound transit at
     the datum level (NAP), without the tide. -->
<scenario name="western_scheldt_bathymetry">
  <coeff name="ship" type="string" value="../ships/qflex_lng"/>
  <coeff name="autopilot" type="string" value="../autopilots/qflex_track_western_scheldt.xml"/>
  <coeff name="speed" unit="kn" type="real" value="12"/>
  <coeff name="x0" unit="m" type="real" value="-869.7" comment="first waypoint"/>
  <coeff name="y0" unit="m" type="real" value="2880.3"/>
  <coeff name="heading" unit="deg" type="real" value="27.49" comment="along the first leg"/>
  <environment>
    <bathymetry type="mesh" file="../../../shared/data/waterways/western_scheldt/westerscheldt_net.nc">
      <coeff name="origin_lat" unit="deg" type="real" value="51.4439"/>
      <coeff name="origin_lon" unit="deg" type="real" value="3.5976"/>
    </bathymetry>
  </environment>
</scenario>
