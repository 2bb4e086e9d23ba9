<?xml version="1.0" encoding="UTF-8"?>
<!-- Planned by ftsim plan (docs/path_planning.md): method atfms, map config/maps/towing_tank.png (450 x 45 cells of 15 m), start 337.5, 337.5 m, goal 4357.5, 337.5 m, saturation 0.8, heading 0 deg, turning angle 30 deg, range 300 m, safety potential by edt, FMM order 2 / 4 neighbours, Douglas-Peucker tolerance 15 m. Frame: x north, y east (m) -->
<track name="towing_tank_atfms_full_scale">
  <table name="waypoints">
    <col name="x" type="real" unit="m"/>
    <col name="y" type="real" unit="m"/>
    <col name="radius" type="real" unit="m"/>
    <row>337.5000; 337.5000; 0.0000</row>
    <row>794.3396; 293.4666; 0.0000</row>
    <row>1017.7685; 230.6990; 0.0000</row>
    <row>1148.2218; 218.7916; 0.0000</row>
    <row>1241.1302; 228.7388; 0.0000</row>
    <row>1897.3068; 439.2276; 0.0000</row>
    <row>2015.9100; 455.6008; 0.0000</row>
    <row>2135.2869; 447.8968; 0.0000</row>
    <row>2787.8626; 238.4547; 0.0000</row>
    <row>2906.1007; 219.8213; 0.0000</row>
    <row>3036.6695; 227.4737; 0.0000</row>
    <row>3781.3348; 453.5882; 0.0000</row>
    <row>3927.1325; 449.8875; 0.0000</row>
    <row>4107.1989; 385.9674; 0.0000</row>
    <row>4357.5000; 337.5000; 0.0000</row>
  </table>
</track>
