<?xml version="1.0" encoding="UTF-8"?>
<!-- Thesis 4.2.3.5 / 6.6.4.2 / 7.4.3: the LNG carrier follows the curved path that ATFMS planned
     between four obstacles in the towing tank, under TRACKCONTROL with the propeller-adaptive PID
     at 8 kn and 20 % UKC. Run as the FROUDE-SCALED FULL-SCALE EQUIVALENT of the 1/75 tank test
     (as tank_folding_line.xml): the calibrated ship config/ships/qflex_lng, the tank map
     config/maps/towing_tank.png (0.2 m per pixel) planned at 15 m per pixel (x 75) into
     tracks/towing_tank_atfms_full_scale.xml, and the same pixels as the bathymetry
     (bathymetry/towing_tank_obstacles_full_scale.asc, 14.4 m water, walls and obstacles land), so
     that touching a wall or an obstacle is a recorded grounding / bank_contact event. In the tank
     the obstacles were virtual (thesis 6.6.4); here they are land, so the ship also feels their
     bank forces. Frame: x along the tank (north), y across; start at the planned start, heading
     along the tank (the thesis's "90 deg" of its landscape figure). -->
<scenario name="tank_atfms_thesis_imc">
  <coeff name="ship" type="string" value="../ships/qflex_lng"/>
  <coeff name="autopilot" type="string" value="../autopilots/qflex_track_atfms_thesis_imc.xml"/>
  <coeff name="speed" unit="kn" type="real" value="8"/>
  <coeff name="x0" unit="m" type="real" value="337.5"/>
  <coeff name="y0" unit="m" type="real" value="337.5"/>
  <coeff name="heading" unit="deg" type="real" value="0"/>
  <coeff name="output_period" unit="s" type="real" value="1"/>
  <coeff name="duration" unit="s" type="real" value="1600"/>
  <environment>
    <bathymetry type="grid" file="../../bathymetry/towing_tank_obstacles_full_scale.asc"/>
  </environment>
</scenario>
