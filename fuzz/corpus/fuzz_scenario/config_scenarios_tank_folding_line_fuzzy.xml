<?xml version="1.0" encoding="UTF-8"?>
<!-- Thesis 7.4.2: TRACKCONTROL of the LNG carrier along the folding line in the towing tank at
     8 kn and 20 % UKC with the fuzzy controller (code 30) of the design chain
     (docs/design_workflow.md) instead of the propeller-adaptive PID. Run as the FROUDE-SCALED FULL-SCALE
     EQUIVALENT of the 1/75 tank test (thesis 7.4.1: Froude scaling only): the calibrated full-scale
     ship config/ships/qflex_lng, the track x 75 (tracks/folding_line_full_scale.xml) and the tank
     x 75 (bathymetry/towing_tank_full_scale.xml: 5100 m x 525 m, 14.4 m deep, vertical walls).
     Divide lengths by 75 and times by sqrt(75) = 8.66 to compare with the model-scale test. -->
<scenario name="tank_folding_line_fuzzy">
  <coeff name="ship" type="string" value="../ships/qflex_lng"/>
  <coeff name="autopilot" type="string" value="../autopilots/qflex_track_folding_fuzzy.xml"/>
  <coeff name="speed" unit="kn" type="real" value="8"/>
  <coeff name="x0" unit="m" type="real" value="0"/>
  <coeff name="y0" unit="m" type="real" value="0"/>
  <coeff name="heading" unit="deg" type="real" value="0"/>
  <coeff name="output_period" unit="s" type="real" value="1"/>
  <coeff name="duration" unit="s" type="real" value="2000"/>
  <environment>
    <bathymetry type="canal" file="../../bathymetry/towing_tank_full_scale.xml"/>
  </environment>
</scenario>
