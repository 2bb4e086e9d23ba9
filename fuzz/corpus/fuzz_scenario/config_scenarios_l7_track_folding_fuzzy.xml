<?xml version="1.0" encoding="UTF-8"?>
<!-- Shipped example: ftsim run of the autopilot file l7_track_folding_fuzzy.xml (KVLCC2 L7 model (1/45.714) in deep water, model scale).
     Generated alongside config/autopilots; see docs/scenario.md. -->
<scenario name="l7_track_folding_fuzzy">
  <coeff name="ship" type="string" value="../ships/kvlcc2_mmg_l7"/>
  <coeff name="autopilot" type="string" value="../autopilots/l7_track_folding_fuzzy.xml"/>
  <coeff name="speed" unit="m/s" type="real" value="0.6086" comment="8 kn full scale (thesis 7.4.2)"/>
  <coeff name="duration" unit="s" type="real" value="200"/>
</scenario>
