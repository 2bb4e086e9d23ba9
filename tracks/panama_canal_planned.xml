<?xml version="1.0" encoding="UTF-8"?>
<!-- Planned by ftsim plan (docs/path_planning.md): method tfms, bathymetry bathymetry/panama_canal_section.xml (1144 x 818 cells of 18.1667 m), start 20261, 6038.6 m, goal 177, -7515 m, saturation 0.8, draft 12 m, UKC_min 10 %, FMM order 2 / 4 neighbours, Douglas-Peucker tolerance 18.1667 m. Frame: x north, y east (m) -->
<track name="panama_canal_planned">
  <table name="waypoints">
    <col name="x" type="real" unit="m"/>
    <col name="y" type="real" unit="m"/>
    <col name="radius" type="real" unit="m"/>
    <row>20261.0000; 6038.6000; 0.0000</row>
    <row>18778.9320; 4140.6919; 0.0000</row>
    <row>18276.1136; 3579.2935; 0.0000</row>
    <row>16449.9654; 1922.8795; 0.0000</row>
    <row>15122.9243; 870.7331; 0.0000</row>
    <row>14841.9242; 543.6074; 0.0000</row>
    <row>13660.7639; -994.2022; 0.0000</row>
    <row>13179.0738; -1475.8102; 0.0000</row>
    <row>12453.1395; -2036.6516; 0.0000</row>
    <row>12177.4724; -2292.9973; 0.0000</row>
    <row>11959.5374; -2583.5479; 0.0000</row>
    <row>11800.5621; -2889.7912; 0.0000</row>
    <row>11285.6134; -4150.6774; 0.0000</row>
    <row>10118.1471; -6245.1470; 0.0000</row>
    <row>9856.4763; -6615.3543; 0.0000</row>
    <row>9422.2074; -6979.3969; 0.0000</row>
    <row>8611.0912; -7396.2370; 0.0000</row>
    <row>7945.1020; -7606.7300; 0.0000</row>
    <row>3888.7624; -8235.3450; 0.0000</row>
    <row>3103.6329; -8222.7774; 0.0000</row>
    <row>2706.1421; -8128.9985; 0.0000</row>
    <row>2229.6774; -7928.7796; 0.0000</row>
    <row>1597.4951; -7609.2887; 0.0000</row>
    <row>1267.6616; -7509.3025; 0.0000</row>
    <row>624.7434; -7476.5539; 0.0000</row>
    <row>177.0000; -7515.0000; 0.0000</row>
  </table>
</track>
