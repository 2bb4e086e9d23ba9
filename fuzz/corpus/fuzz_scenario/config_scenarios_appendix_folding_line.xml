<?xml version="1.0" encoding="UTF-8"?>
<!-- The run of the Table 10.1 input list config/input_lists/folding_line.lst as a scenario file
     (its input_list field: ship, autopilot and track from the list), at 8 kn in 14.4 m of water
     (h/T = 1.2, the towing tank's 20 % UKC at full scale; open water, no tank walls). The same run
     as `ftsim run config/input_lists/folding_line.lst --speed-kn 8 --depth 14.4`
     (tests/smoke/test_cli.cpp compares the two trajectories byte for byte). -->
<scenario name="appendix_folding_line">
  <coeff name="input_list" type="string" value="../input_lists/folding_line.lst"/>
  <coeff name="speed" unit="kn" type="real" value="8"/>
  <environment>
    <coeff name="depth" unit="m" type="real" value="14.4"/>
  </environment>
</scenario>
