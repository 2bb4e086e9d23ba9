<?xml version="1.0" encoding="UTF-8"?>
<!-- The autopilot fragments of thesis appendix 10.2 as printed (10.2.2.1 TRACKCONTROL and
     vaarlengte, 10.2.2.2 the thruster block, 10.2.2.3 the rudders, 10.2.2.4-5 guidance and
     filter, 10.2.3.1 the PID gains), the case of tests/smoke/test_appendix_fragments.cpp. The track
     is the ALG entry of the input list folding_line.lst (thesis Table 10.1), so this file names
     none. The toeren rows are the printed 1.0373 rps of the thesis's LNG model; on the full-scale
     ship (self-propulsion at 8 kn and 14.4 m: about 0.96 rps) that rate makes it speed up a
     little along the track. -->
<autopilot>
<coeff name="type_auto" unit="-" type="string" value="TRACKCONTROL"
comment="Kies het type autopilot"></coeff>
<coeff
name="vaarlengte"
unit="-"
type="real"
value="27300"
comment="Lengte van de vaart in tijdstappen van 0.1s of baanafstand
(VOLG_BAAN/TRACKCONTROL)"></coeff>
<coeff name="AANTAL_THRUSTERS" unit="-" type="integer" value="2"
comment="aantal THRUSTERS"></coeff>
<col name="toeren" type="real" unit="omw/s" comment="schroeftoerental in
omw/s of telegraafpositie bij CPP-propellers" />
<row>1; 1.0373 ; 0</row>
<row>2; 1.0373 ; 0</row>
<coeff name="AANTAL_ROEREN" unit="-" type="integer" value="2"
comment="aantal ROEREN"></coeff>
<col name="nr_roer" type="integer" unit="-" lookup="exact" />
<col name="roerstand" type="real" unit="graden" comment="roerhoek,
positief naar BB" />
<col name="status" type="integer" unit="-" comment="Snelheid van
roeraanpassen 0: stuurmachine defect, 1: halve werking, 2: normale werking" />
<row>1; 0 ; 2</row>
<row>2; 0 ; 2</row>
<coeff name="cLookAhead" type="real" value="1.7" />
<coeff name="WaypointSelect" type="real" value="0.5" />
<coeff name="Strategy" type="integer" value="0" />
<coeff name="TuningParameter" type="real" value="0.6" />
<coeff name="ControllerType" type="integer" value="0" />
<coeff name="COURSECONTROL_P" unit="-" type="real" value="3.6171"
comment="proportionele roeractie t.g.v. een afwijking t.o.v. de gewenste
koers"></coeff>
<coeff name="COURSECONTROL_I" unit="1/s" type="real" value="0.0303"
comment="roeractie t.g.v. een cumulatieve afwijking t.o.v. de gewenste koers 0.0079"></coeff>
<coeff name="COURSECONTROL_D" unit="s" type="real" value="30.0918"
comment="roeractie t.g.v. een afwijkende giersnelheid"></coeff>
</autopilot>
