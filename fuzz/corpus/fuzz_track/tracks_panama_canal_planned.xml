<?xml version="1.0" encoding="UTF-8"?>
<!-- Planned by ftsim plan (docs/path_planning.md): method tfms, bathymetry bathymetry/panama_canal_section.xml (1144 x 818 cells of 18.1667 m), start 20261, 6038.6 m, goal 177, -7515 m, saturation 0.8, draft 12 m, UKC_min 10 %, safety potential by edt, FMM order 2 / 4 neighbours, Douglas-Peucker tolerance 18.1667 m. Frame: x north, y east (m) -->
<track name="panama_canal_planned">
  <table name="waypoints">
    <col name="x" type="real" unit="m"/>
    <col name="y" type="real" unit="m"/>
    <col name="radius" type="real" unit="m"/>
    <row>20261.0000; 6038.6000; 0.0000</row>
    <row>18739.4964; 4092.1983; 0.0000</row>
    <row>18330.3185; 3635.7323; 0.0000</row>
    <row>16453.1724; 1927.2862; 0.0000</row>
    <row>15127.3588; 873.6348; 0.0000</row>
    <row>14839.4106; 540.4799; 0.0000</row>
    <row>13651.6657; -1003.6434; 0.0000</row>
    <row>13181.8895; -1471.4561; 0.0000</row>
    <row>12446.5872; -2042.3973; 0.0000</row>
    <row>12178.4608; -2293.5411; 0.0000</row>
    <row>11960.3492; -2583.9319; 0.0000</row>
    <row>11802.1724; -2885.4484; 0.0000</row>
    <row>11284.8139; -4150.2329; 0.0000</row>
    <row>10119.6016; -6240.7685; 0.0000</row>
    <row>9849.4474; -6621.5757; 0.0000</row>
    <row>9425.1320; -6976.4847; 0.0000</row>
    <row>9070.8418; -7179.9936; 0.0000</row>
    <row>8615.0134; -7395.0520; 0.0000</row>
    <row>7926.7953; -7610.2703; 0.0000</row>
    <row>4496.0978; -8157.1920; 0.0000</row>
    <row>3820.2897; -8240.6303; 0.0000</row>
    <row>3121.6482; -8225.5609; 0.0000</row>
    <row>2697.6116; -8125.7336; 0.0000</row>
    <row>2233.9555; -7929.8774; 0.0000</row>
    <row>1601.4505; -7611.0224; 0.0000</row>
    <row>1302.6699; -7517.7429; 0.0000</row>
    <row>774.3564; -7470.3615; 0.0000</row>
    <row>177.0000; -7515.0000; 0.0000</row>
  </table>
</track>
