<?xml version="1.0" encoding="UTF-8"?>
<!-- Thesis 7.6: the Q-Flex LNG carrier (calibrated, config/ships/qflex_lng; full scale) follows the
     Panama Canal track (Table 7.5, WP1 -> WP41) at 8 kn with the propeller-adaptive PID and the
     speed controller, in the trapezoidal canal of Fig. 7.25 (218 m at full depth, 3:2 slopes,
     14.4 m deep: h/T = 1.2), with bank effects (bank component) and squat. -->
<scenario name="panama_canal">
  <coeff name="ship" type="string" value="../ships/qflex_lng"/>
  <coeff name="autopilot" type="string" value="../autopilots/qflex_track_panama_adaptive_pid_speed.xml"/>
  <coeff name="speed" unit="kn" type="real" value="8"/>
  <coeff name="x0" unit="m" type="real" value="20261" comment="400 m past WP1 on WP1-WP2 (the canal section starts at WP1)"/>
  <coeff name="y0" unit="m" type="real" value="6038.6"/>
  <coeff name="heading" unit="deg" type="real" value="232.05" comment="along WP1-WP2"/>
  <coeff name="output_period" unit="s" type="real" value="5"/>
  <coeff name="duration" unit="s" type="real" value="8000"/>
  <coeff name="bank_sampling" type="string" value="extrapolate" comment="canal geometry of the RK4 stages from the last two tick ends: KPIs within 0.001 % of per stage (docs/environment.md)"/>
  <environment>
    <bathymetry type="canal" file="../../bathymetry/panama_canal_section.xml"/>
  </environment>
</scenario>
