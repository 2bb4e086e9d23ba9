<?xml version="1.0" encoding="UTF-8"?>
<!-- PMTC-vs-FuzzyTC study (thesis 7.7.3.2, Tables 7.8-7.9) on the Panama Canal track: the Q-Flex
     LNG carrier (config/ships/qflex_lng, full scale) at 8 kn with the PMTC (VOLG_BAAN) with setting 3 of Table 7.8,
     in calm deep water: constant depth 100 m, no current, no banks (thesis 7.7.3.2). The control rate comes from the autopilot's RunFreq.
     Run all eight and print Table 7.9: `ftsim pmtc-study` (docs/pmtc_study.md). -->
<scenario name="panama_deep_pmtc3">
  <coeff name="ship" type="string" value="../ships/qflex_lng"/>
  <coeff name="autopilot" type="string" value="../autopilots/qflex_pmtc3_panama.xml"/>
  <coeff name="speed" unit="kn" type="real" value="8"/>
  <coeff name="x0" unit="m" type="real" value="20261" comment="400 m past WP1 on WP1-WP2 (the canal section starts at WP1)"/>
  <coeff name="y0" unit="m" type="real" value="6038.6"/>
  <coeff name="heading" unit="deg" type="real" value="232.05" comment="along WP1-WP2"/>
  <coeff name="output_period" unit="s" type="real" value="1"/>
  <coeff name="duration" unit="s" type="real" value="16000"/>
  <environment>
    <coeff name="depth" unit="m" type="real" value="100" comment="constant deep bathymetry, thesis 7.7.3.2"/>
  </environment>
</scenario>
