<?xml version="1.0" encoding="UTF-8"?>
<!-- Shipped example: ftsim run of the autopilot file kvlcc2_track_panama_adaptive_pid.xml (KVLCC2 full scale, deep water (no canal)).
     Generated alongside config/autopilots; see docs/scenario.md. -->
<scenario name="kvlcc2_track_panama_adaptive_pid">
  <coeff name="ship" type="string" value="../ships/kvlcc2_mmg"/>
  <coeff name="autopilot" type="string" value="../autopilots/kvlcc2_track_panama_adaptive_pid.xml"/>
  <coeff name="speed" unit="kn" type="real" value="8" comment="thesis 7.6"/>
  <coeff name="x0" unit="m" type="real" value="20507" comment="WP1"/>
  <coeff name="y0" unit="m" type="real" value="6354"/>
  <coeff name="heading" unit="deg" type="real" value="232.05" comment="along WP1-WP2"/>
  <coeff name="duration" unit="s" type="real" value="6000"/>
</scenario>
