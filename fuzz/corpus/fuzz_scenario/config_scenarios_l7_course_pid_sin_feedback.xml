<?xml version="1.0" encoding="UTF-8"?>
<!-- Shipped example: ftsim run of the autopilot file l7_course_pid_sin_feedback.xml (KVLCC2 L7 model (1/45.714) in deep water, model scale).
     Generated alongside config/autopilots; see docs/scenario.md. -->
<scenario name="l7_course_pid_sin_feedback">
  <coeff name="ship" type="string" value="../ships/kvlcc2_mmg_l7"/>
  <coeff name="autopilot" type="string" value="../autopilots/l7_course_pid_sin_feedback.xml"/>
  <coeff name="speed" unit="m/s" type="real" value="1.179" comment="15.5 kn full scale"/>
  <coeff name="heading" unit="deg" type="real" value="0" comment="start 10 deg off the ordered course (Heading 10 in the autopilot file)"/>
  <coeff name="duration" unit="s" type="real" value="300"/>
</scenario>
