<?xml version="1.0" encoding="UTF-8"?>
<!-- The shipped default scenario: KVLCC2 20/20 zigzag, starboard first, at 15.5 kn in deep water
     (the IMO/SIMMAN condition), propeller at the self-propulsion rate. Format: docs/scenario.md.
     Paths are relative to this file's folder. -->
<scenario name="kvlcc2_zigzag_20_20_deep">
  <!-- The tabular KVLCC2 (fitted to the MMG KVLCC2, docs/tabular_model.md); the MMG source model
       is ../ships/kvlcc2_mmg. -->
  <coeff name="ship" type="string" value="../ships/kvlcc2"/>
  <coeff name="autopilot" type="string" value="../autopilots/zigzag_20_20.xml"/>
  <coeff name="speed" unit="kn" type="real" value="15.5" comment="approach speed through the water"/>
  <coeff name="heading" unit="deg" type="real" value="0"/>
  <coeff name="integrator" type="string" value="rk4"/>
  <coeff name="output_period" unit="s" type="real" value="1.0"/>
  <coeff name="duration" unit="s" type="real" value="3000" comment="time limit; the zigzag ends itself after 5 reversals"/>
  <environment>
    <!-- no depth given: deep water -->
  </environment>
</scenario>
