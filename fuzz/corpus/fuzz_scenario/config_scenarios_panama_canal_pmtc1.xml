<?xml version="1.0" encoding="UTF-8"?>
<!-- PMTC-vs-FuzzyTC study (thesis 7.7.3.2, Tables 7.8-7.9) on the Panama Canal track: the Q-Flex
     LNG carrier (config/ships/qflex_lng, full scale) at 8 kn with the PMTC (VOLG_BAAN) with setting 1 of Table 7.8,
     in the trapezoidal canal of Fig. 7.25 (218 m at full depth, 3:2 slopes, 14.4 m deep: h/T = 1.2), with bank effects and squat. The control rate comes from the autopilot's RunFreq.
     Run all eight and print Table 7.9: `ftsim pmtc-study` (docs/pmtc_study.md). -->
<scenario name="panama_canal_pmtc1">
  <coeff name="ship" type="string" value="../ships/qflex_lng"/>
  <coeff name="autopilot" type="string" value="../autopilots/qflex_pmtc1_panama.xml"/>
  <coeff name="speed" unit="kn" type="real" value="8"/>
  <coeff name="x0" unit="m" type="real" value="20261" comment="400 m past WP1 on WP1-WP2 (the canal section starts at WP1)"/>
  <coeff name="y0" unit="m" type="real" value="6038.6"/>
  <coeff name="heading" unit="deg" type="real" value="232.05" comment="along WP1-WP2"/>
  <coeff name="output_period" unit="s" type="real" value="1"/>
  <coeff name="duration" unit="s" type="real" value="16000"/>
  <environment>
    <bathymetry type="canal" file="../../bathymetry/panama_canal_section.xml"/>
  </environment>
</scenario>
