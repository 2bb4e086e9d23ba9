<?xml version="1.0" encoding="UTF-8"?>
<!-- The folding line of thesis 7.4.2 (tracks/folding_line.xml) Froude-scaled to full scale for the
     1/75 LNG carrier: every coordinate x 75. x along the tank, y across it (0 = tank centreline,
     walls at y = +-262.5 m = +-3.5 m x 75). -->
<track name="folding_line_full_scale">
  <table name="waypoints">
    <col name="x" type="real" unit="m" comment="north (earth frame x0)"/>
    <col name="y" type="real" unit="m" comment="east (earth frame y0)"/>
    <col name="radius" type="real" unit="m" comment="not used by the LOS guidance (thesis 10.2.2.4)"/>
    <row>0; 0; 0</row>
    <row>750; 0; 0</row>
    <row>1875; 90; 0</row>
    <row>2625; 90; 0</row>
    <row>3375; 0; 0</row>
    <row>4125; 0; 0</row>
    <row>4350; 0; 0</row>
  </table>
</track>
