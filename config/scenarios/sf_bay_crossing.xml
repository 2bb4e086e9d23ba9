<?xml version="1.0" encoding="UTF-8"?>
<!-- The Q-Flex LNG carrier crossing central San Francisco Bay at 8 kn in the real SFBOFS (FVCOM 4.3)
     nowcast of 2024-05-23: bathymetry h, water level zeta and the current over the ship's 12 m
     draft (current_depth default "draft": the 20 sigma layers weighted by their overlap with the
     top 12 m) from the mesh's hourly frames. Local frame origin 37.82 N, 122.42 W. -->
<scenario name="sf_bay_crossing">
  <coeff name="ship" type="string" value="../ships/qflex_lng"/>
  <coeff name="autopilot" type="string" value="../autopilots/qflex_track_sf_bay.xml"/>
  <coeff name="speed" unit="kn" type="real" value="8"/>
  <coeff name="x0" unit="m" type="real" value="3933.6" comment="250 m along the line (the stern inside the mesh)"/>
  <coeff name="y0" unit="m" type="real" value="-3983.4"/>
  <coeff name="heading" unit="deg" type="real" value="61.20"/>
  <coeff name="start_time" type="string" value="2024-05-23T03:00:00Z"/>
  <coeff name="dt" unit="s" type="real" value="0.2"/>
  <coeff name="control_period" unit="s" type="real" value="1"/>
  <coeff name="output_period" unit="s" type="real" value="5"/>
  <coeff name="duration" unit="s" type="real" value="1800"/>
  <environment>
    <bathymetry type="mesh" file="../../../shared/data/waterways/sf_central_bay/sfbofs_fvcom_20240523.nc">
      <coeff name="origin_lat" unit="deg" type="real" value="37.82"/>
      <coeff name="origin_lon" unit="deg" type="real" value="-122.42"/>
    </bathymetry>
    <water_level type="mesh" file="../../../shared/data/waterways/sf_central_bay/sfbofs_fvcom_20240523.nc">
      <coeff name="origin_lat" unit="deg" type="real" value="37.82"/>
      <coeff name="origin_lon" unit="deg" type="real" value="-122.42"/>
    </water_level>
    <current type="mesh" file="../../../shared/data/waterways/sf_central_bay/sfbofs_fvcom_20240523.nc">
      <coeff name="origin_lat" unit="deg" type="real" value="37.82"/>
      <coeff name="origin_lon" unit="deg" type="real" value="-122.42"/>
    </current>
  </environment>
</scenario>
