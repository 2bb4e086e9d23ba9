<?xml version="1.0" encoding="UTF-8"?>
<!-- Planned by ftsim plan (docs/path_planning.md): method atfms, map config/maps/towing_tank.png (450 x 45 cells of 15 m), start 337.5, 337.5 m, goal 4357.5, 337.5 m, saturation 0.8, heading 0 deg, turning angle 30 deg, range 300 m, FMM order 2 / 4 neighbours, Douglas-Peucker tolerance 15 m. Frame: x north, y east (m) -->
<track name="towing_tank_atfms_full_scale">
  <table name="waypoints">
    <col name="x" type="real" unit="m"/>
    <col name="y" type="real" unit="m"/>
    <col name="radius" type="real" unit="m"/>
    <row>337.5000; 337.5000; 0.0000</row>
    <row>791.6488; 293.0755; 0.0000</row>
    <row>1018.3471; 228.1627; 0.0000</row>
    <row>1148.8514; 217.0887; 0.0000</row>
    <row>1245.5094; 227.5692; 0.0000</row>
    <row>1882.1904; 437.3864; 0.0000</row>
    <row>2000.2463; 456.9579; 0.0000</row>
    <row>2142.0222; 448.3894; 0.0000</row>
    <row>2892.8876; 218.3821; 0.0000</row>
    <row>3042.1512; 226.6442; 0.0000</row>
    <row>3778.0542; 455.6304; 0.0000</row>
    <row>3931.3372; 450.9598; 0.0000</row>
    <row>4111.0771; 386.2443; 0.0000</row>
    <row>4357.5000; 337.5000; 0.0000</row>
  </table>
</track>
