<?xml version="1.0" encoding="UTF-8"?>
<!-- A transit through the deep water of the SFBOFS FVCOM subset (the central-bay corner off
     Belvedere / Raccoon Strait; the rest of the subset is Richardson Bay, 0-8 m deep) in the real
     currents, a departure every 10 min over the whole 9 h record (00:00 .. 08:50 UTC, 54 runs: a
     transit takes about 6 min, so the last one ends at 08:56, inside the record, which stops at
     09:00), with cross-track and current statistics. -->
<study name="sf_bay_currents">
  <coeff name="scenario" type="string" value="../scenarios/sf_bay_crossing.xml"/>
  <coeff name="bin" unit="m" type="real" value="100"/>
  <axis kind="departure">
    <coeff name="from" type="string" value="2024-05-23T00:00:00Z"/>
    <coeff name="to" type="string" value="2024-05-23T08:50:00Z"/>
    <coeff name="step" unit="min" type="real" value="10"/>
  </axis>
</study>
