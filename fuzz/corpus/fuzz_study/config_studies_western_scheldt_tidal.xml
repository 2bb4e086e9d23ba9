<?xml version="1.0" encoding="UTF-8"?>
<!-- Thesis 7.7.3.3 (Figs. 7.56-7.63): a transit started every 10 minutes over one tidal cycle,
     78 runs (00:00 .. 12:50 UTC on 3 January 2018, a spring tide: full moon 2 January), the
     Q-Flex LNG carrier inbound from Vlissingen towards Deurganckdok. Statistics of the gross UKC
     (7.2), cross-track error, rudder and currents along the route and over departure time, and
     the departure windows for the Western Scheldt rule UKC >= 12.5 % of the draft. -->
<study name="western_scheldt_tidal">
  <coeff name="scenario" type="string" value="../scenarios/western_scheldt_inbound.xml"/>
  <coeff name="ukc_min" unit="%" type="real" value="12.5"/>
  <coeff name="bin" unit="m" type="real" value="1000"/>
  <axis kind="departure">
    <coeff name="from" type="string" value="2018-01-03T00:00:00Z"/>
    <coeff name="to" type="string" value="2018-01-03T12:50:00Z"/>
    <coeff name="step" unit="min" type="real" value="10"/>
  </axis>
</study>
