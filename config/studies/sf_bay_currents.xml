<?xml version="1.0" encoding="UTF-8"?>
<!-- A crossing of central San Francisco Bay in the real FVCOM currents, a departure every 10 min
     over the 9 h record (00:00 .. 08:30 UTC, 52 runs: the last transit must end inside the record,
     which stops at 09:00), with cross-track and current statistics. -->
<study name="sf_bay_currents">
  <coeff name="scenario" type="string" value="../scenarios/sf_bay_crossing.xml"/>
  <coeff name="bin" unit="m" type="real" value="100"/>
  <axis kind="departure">
    <coeff name="from" type="string" value="2024-05-23T00:00:00Z"/>
    <coeff name="to" type="string" value="2024-05-23T08:30:00Z"/>
    <coeff name="step" unit="min" type="real" value="10"/>
  </axis>
</study>
