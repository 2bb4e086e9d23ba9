<?xml version="1.0" encoding="UTF-8"?>
<!-- Four departures (hourly, 03 January 2018 05:00-08:00 UTC, near low water) of the short
     Western Scheldt transit (western_scheldt_short.xml, 900 s): the GIS export and HTML report
     tests (docs/gis.md). -->
<study name="western_scheldt_short">
  <coeff name="scenario" type="string" value="western_scheldt_short.xml"/>
  <coeff name="ukc_min" unit="%" type="real" value="12.5"/>
  <coeff name="bin" unit="m" type="real" value="500"/>
  <axis kind="departure">
    <coeff name="from" type="string" value="2018-01-03T05:00:00Z"/>
    <coeff name="to" type="string" value="2018-01-03T08:00:00Z"/>
    <coeff name="step" unit="min" type="real" value="60"/>
  </axis>
</study>
