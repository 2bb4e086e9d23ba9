<?xml version="1.0" encoding="UTF-8"?>
<!-- The trivial scenario of the calling-overhead benchmark (bench_overhead.py): 1 s of a rudder
     step of the KVLCC2 in deep water, 13 rows. The run itself is short, so the time is that of
     reading the scenario and the ship and of the call. -->
<scenario name="trivial_1s">
  <coeff name="ship" type="string" value="../../config/ships/kvlcc2"/>
  <autopilot>
    <coeff name="type_auto" type="string" value="RUDDERSTEP"/>
    <coeff name="rudder_angle" unit="deg" type="real" value="10"/>
    <coeff name="side" type="string" value="starboard"/>
  </autopilot>
  <coeff name="speed" unit="kn" type="real" value="15.5"/>
  <coeff name="duration" unit="s" type="real" value="1"/>
</scenario>
