<?xml version="1.0" encoding="UTF-8"?>
<!-- KVLCC2 35 deg starboard turning circle at 15.5 kn in water of h/T = 2.0 (UKC 100 %), tabular
     KVLCC2. Its tables are interpolated in T/h, but the shipped config/ships/kvlcc2 has deep-water
     tables only (T/h = 0, fitted to the deep-water MMG model), so today this gives the deep-water
     turn; it exercises the UKC path and will show the depth effect once shallow tables exist. -->
<scenario name="kvlcc2_turning_35_ukc100">
  <coeff name="ship" type="string" value="../ships/kvlcc2"/>
  <coeff name="autopilot" type="string" value="../autopilots/turning_circle_35_sb.xml"/>
  <coeff name="speed" unit="kn" type="real" value="15.5"/>
  <coeff name="dt" unit="s" type="real" value="0.1"/>
  <coeff name="output_period" unit="s" type="real" value="1.0"/>
  <coeff name="duration" unit="s" type="real" value="3000"/>
  <environment>
    <coeff name="ukc" unit="%" type="real" value="100"/>
  </environment>
</scenario>
