<?xml version="1.0" encoding="UTF-8"?>
<!-- Panama Canal, Gatun Lake to the Pacific locks: waypoints WP1-WP41 of thesis Table 7.5 (m, the thesis's (x, y) read as ftsim's (x north, y east)). Bend radii are not given in the thesis (0). Canal section of thesis Fig. 7.25: symmetric trapezium, 218 m wide at full depth 14.4 m, slopes 3:2 (56 deg). -->
<track name="panama_canal">
  <table name="waypoints">
    <col name="x" type="real" unit="m" comment="north (earth frame x0)"/>
    <col name="y" type="real" unit="m" comment="east (earth frame y0)"/>
    <col name="radius" type="real" unit="m" comment="bend radius; not used by the LOS guidance (thesis 10.2.2.4)"/>
    <row>20507; 6354; 0</row>
    <row>18743; 4092; 0</row>
    <row>18266; 3560; 0</row>
    <row>16850; 2297; 0</row>
    <row>16396; 1874; 0</row>
    <row>15282; 1015; 0</row>
    <row>15111; 864; 0</row>
    <row>14899; 616; 0</row>
    <row>13678; -986; 0</row>
    <row>13191; -1470; 0</row>
    <row>12410; -2065; 0</row>
    <row>12199; -2262; 0</row>
    <row>11960; -2579; 0</row>
    <row>11752; -2999; 0</row>
    <row>11326; -4085; 0</row>
    <row>10097; -6289; 0</row>
    <row>9893; -6593; 0</row>
    <row>9647; -6812; 0</row>
    <row>9531; -6902; 0</row>
    <row>9451; -6959; 0</row>
    <row>9390; -7000; 0</row>
    <row>9259; -7075; 0</row>
    <row>9122; -7149; 0</row>
    <row>8980; -7222; 0</row>
    <row>8656; -7378; 0</row>
    <row>8399; -7483; 0</row>
    <row>7963; -7606; 0</row>
    <row>7571; -7683; 0</row>
    <row>4019; -8232; 0</row>
    <row>3720; -8251; 0</row>
    <row>3107; -8233; 0</row>
    <row>2600; -8105; 0</row>
    <row>2210; -7921; 0</row>
    <row>1886; -7753; 0</row>
    <row>1575; -7597; 0</row>
    <row>1280; -7502; 0</row>
    <row>1051; -7476; 0</row>
    <row>899; -7470; 0</row>
    <row>654; -7470; 0</row>
    <row>340; -7496; 0</row>
    <row>-22; -7538; 0</row>
  </table>
</track>
