<?xml version="1.0" encoding="UTF-8"?>
<!-- Folding line of thesis 7.4.2 (WP1-WP7). Towing Tank for Manoeuvres in Confined Water (FHR/UGent, thesis 6.2.1, Table 6.1): useful length 68.0 m, width 7.0 m. Model-scale coordinates: x along the tank from the start of the run, y across the tank, 0 on the centreline (walls at y = +-3.5 m). -->
<track name="folding_line">
  <table name="waypoints">
    <col name="x" type="real" unit="m" comment="north (earth frame x0)"/>
    <col name="y" type="real" unit="m" comment="east (earth frame y0)"/>
    <col name="radius" type="real" unit="m" comment="bend radius; not used by the LOS guidance (thesis 10.2.2.4)"/>
    <row>0; 0; 0</row>
    <row>10; 0; 0</row>
    <row>25; 1.2; 0</row>
    <row>35; 1.2; 0</row>
    <row>45; 0; 0</row>
    <row>55; 0; 0</row>
    <row>58; 0; 0</row>
  </table>
</track>
