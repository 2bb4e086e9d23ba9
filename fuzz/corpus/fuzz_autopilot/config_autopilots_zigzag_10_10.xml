<?xml version="1.0" encoding="UTF-8"?>
<!-- IMO 10/10 zigzag, starboard first (thesis autopilot dialect; docs/manoeuvres.md). -->
<autopilot>
  <coeff name="type_auto" unit="-" type="string" value="ZIGZAG"/>
  <coeff name="rudder_angle" unit="deg" type="real" value="10"/>
  <coeff name="side" unit="-" type="string" value="SB"/>
  <coeff name="heading_change" unit="deg" type="real" value="10"/>
</autopilot>
