<?xml version="1.0" encoding="UTF-8"?>
<!-- Turning circle, 35 deg starboard, written with the thesis's signed rudder angle:
     roerstand is positive to PORT (BB), so -35 = 35 deg starboard helm. Runs to 540 deg heading
     change so the steady diameter comes from the last full circle (docs/manoeuvres.md). -->
<autopilot>
  <coeff name="type_auto" unit="-" type="string" value="TURNINGCIRCLE"/>
  <coeff name="roerstand" unit="graden" type="real" value="-35" comment="roerhoek, positief naar BB"/>
  <coeff name="end_heading_change" unit="deg" type="real" value="540"/>
</autopilot>
