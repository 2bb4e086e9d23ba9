<?xml version="1.0" encoding="UTF-8"?>
<!-- IMO 20/20 zigzag (MSC.137(76)), starboard first, in the thesis autopilot dialect (10.2).
     Field reference: docs/manoeuvres.md. -->
<autopilot>
  <coeff name="type_auto" unit="-" type="string" value="ZIGZAG" comment="standard manoeuvre"/>
  <coeff name="rudder_angle" unit="deg" type="real" value="20" comment="zigzag a (magnitude)"/>
  <coeff name="side" unit="-" type="string" value="starboard" comment="first rudder order: starboard (SB) or port (BB)"/>
  <coeff name="heading_change" unit="deg" type="real" value="20" comment="zigzag b: reverse the rudder when the heading deviation reaches b"/>
  <coeff name="executes" unit="-" type="integer" value="5" comment="rudder reversals: 3 overshoots and the period"/>
  <coeff name="AANTAL_ROEREN" unit="-" type="integer" value="1" comment="aantal ROEREN"/>
  <col name="nr_roer" type="integer" unit="-"/>
  <col name="roerstand" type="real" unit="graden" comment="initial rudder angle, positief naar BB"/>
  <col name="status" type="integer" unit="-" comment="0: stuurmachine defect, 1: halve werking, 2: normale werking"/>
  <row>1; 0; 2</row>
</autopilot>
