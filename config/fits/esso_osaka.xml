<?xml version="1.0"?>
<!-- Fit of the Esso Osaka 3.0 m model (config/ships/esso_osaka_model, empirical MMG) to the
     FRT-DS-ESSO free-running TURNING and RANDOM-manoeuvre tests by multiple shooting
     (docs/fit.md, docs/esso_osaka.md):
       build/ftsim fit config/fits/esso_osaka.xml
     writes config/ships/esso_osaka_fitted (ship, fit_report.md, fit_report.json).
     The BERTHING tests are held out (replayed before/after, never fitted), as is
     turn_cut_14-Sep-2020_15_58_08 (a cut of turn_14-Sep-2020_15_58_08: fitting both would count
     the same run twice and make its leave-one-out prediction an in-sample one). The zigzag tests
     of the campaign are not used anywhere.
     Data: Wakita et al. (2022) doi 10.1007/s00773-021-00867-1; Miyauchi et al. (2022)
     doi 10.1007/s00773-022-00889-3; CC BY-NC-SA 4.0.
     Noise levels: the records' sample-to-sample scatter order (u, v from differentiated
     positions, r from the gyro), not tuned. -->
<fit name="Esso Osaka 3.0 m model, turning + random tests (multiple shooting)">
  <coeff name="base_ship" type="string" value="../ships/esso_osaka_model"/>
  <coeff name="output_ship" type="string" value="../ships/esso_osaka_fitted"/>
  <coeff name="mapping" type="string" value="../records/esso_osaka/replay_mapping.txt"/>
  <coeff name="segment" unit="s" value="5"/>
  <coeff name="segment_every" unit="s" value="20"/>
  <coeff name="min_speed" unit="m/s" value="0.1"/>
  <coeff name="noise_u" unit="m/s" value="0.01"/>
  <coeff name="noise_v" unit="m/s" value="0.005"/>
  <coeff name="noise_r" unit="deg/s" value="0.2"/>
  <coeff name="noise_heading" unit="deg" value="0.5"/>
  <coeff name="prior_weight" value="1"/>
  <coeff name="dt" unit="s" value="0.05"/>
  <coeff name="derivatives" type="string" value="forward"/>
  <coeff name="max_iterations" value="12"/>
  <coeff name="leave_one_out" type="string" value="true"/>
  <coeff name="loo_iterations" value="0"/>
  <table name="parameters">
      <col name="name" type="string"/><col name="target" type="string"/><col name="lower"/><col name="upper"/><col name="initial"/>
      <row>Yv; mmg_hull.Yv; 0.3; 3; 1</row>
      <row>Yr; mmg_hull.Yr; 0.2; 5; 1</row>
      <row>Nv; mmg_hull.Nv; 0.3; 3; 1</row>
      <row>Nr; mmg_hull.Nr; 0.3; 3; 1</row>
      <row>Yvvv; mmg_hull.Yvvv; 0.2; 5; 1</row>
      <row>Nvvr; mmg_hull.Nvvr; 0.2; 5; 1</row>
      <row>Nvrr; mmg_hull.Nvrr; 0.2; 5; 1</row>
      <row>Nrrr; mmg_hull.Nrrr; 0.2; 5; 1</row>
      <row>Jz; mmg_hull.Jz; 0.3; 3; 1</row>
      <row>my; mmg_hull.my; 0.3; 3; 1</row>
      <row>R0; mmg_hull.R0; 0.3; 3; 1</row>
      <row>w_P0; mmg_propeller.w_P0; 0.3; 2; 1</row>
      <row>f_alpha; mmg_rudder.f_alpha; 0.3; 3; 1</row>
      <row>gamma_R_pos; mmg_rudder.gamma_R_pos; 0.3; 3; 1</row>
      <row>gamma_R_neg; mmg_rudder.gamma_R_neg; 0.3; 3; 1</row>
  </table>
  <table name="records">
      <col name="file" type="string"/><col name="role" type="string"/>
      <row>../../../shared/data/esso_osaka/turning/turn_14-Oct-2020_14_08_51.csv; fit</row>
      <row>../../../shared/data/esso_osaka/turning/turn_14-Oct-2020_14_17_39.csv; fit</row>
      <row>../../../shared/data/esso_osaka/turning/turn_14-Oct-2020_14_29_49.csv; fit</row>
      <row>../../../shared/data/esso_osaka/turning/turn_14-Oct-2020_14_39_54.csv; fit</row>
      <row>../../../shared/data/esso_osaka/turning/turn_14-Oct-2020_14_56_07.csv; fit</row>
      <row>../../../shared/data/esso_osaka/turning/turn_14-Oct-2020_15_06_53.csv; fit</row>
      <row>../../../shared/data/esso_osaka/turning/turn_14-Oct-2020_15_21_57.csv; fit</row>
      <row>../../../shared/data/esso_osaka/turning/turn_14-Sep-2020_13_39_32.csv; fit</row>
      <row>../../../shared/data/esso_osaka/turning/turn_14-Sep-2020_13_51_45.csv; fit</row>
      <row>../../../shared/data/esso_osaka/turning/turn_14-Sep-2020_14_16_04.csv; fit</row>
      <row>../../../shared/data/esso_osaka/turning/turn_14-Sep-2020_14_50_41.csv; fit</row>
      <row>../../../shared/data/esso_osaka/turning/turn_14-Sep-2020_15_47_33.csv; fit</row>
      <row>../../../shared/data/esso_osaka/turning/turn_14-Sep-2020_15_58_08.csv; fit</row>
      <row>../../../shared/data/esso_osaka/turning/turn_cut_14-Sep-2020_15_58_08.csv; holdout</row>
      <row>../../../shared/data/esso_osaka/turning/turn_cut_14-Sep-2020_16_09_02.csv; fit</row>
      <row>../../../shared/data/esso_osaka/random/random_03-Aug-2020_11_04_37.csv; fit</row>
      <row>../../../shared/data/esso_osaka/random/random_06-Aug-2020_16_24_25_1.csv; fit</row>
      <row>../../../shared/data/esso_osaka/random/random_06-Aug-2020_16_24_25_3.csv; fit</row>
      <row>../../../shared/data/esso_osaka/random/random_06-Aug-2020_16_24_25_4.csv; fit</row>
      <row>../../../shared/data/esso_osaka/random/random_06-Aug-2020_16_24_25_5.csv; fit</row>
      <row>../../../shared/data/esso_osaka/random/random_06-Aug-2020_16_24_25_6.csv; fit</row>
      <row>../../../shared/data/esso_osaka/random/random_31-Jul-2020_12_29_58.csv; fit</row>
      <row>../../../shared/data/esso_osaka/random/random_31-Jul-2020_12_48_39.csv; fit</row>
      <row>../../../shared/data/esso_osaka/random/random_31-Jul-2020_14_52_18.csv; fit</row>
      <row>../../../shared/data/esso_osaka/berthing/berthing_12-Nov-2020_11_07_23.csv; holdout</row>
      <row>../../../shared/data/esso_osaka/berthing/berthing_12-Nov-2020_11_14_47.csv; holdout</row>
      <row>../../../shared/data/esso_osaka/berthing/berthing_12-Nov-2020_11_21_46.csv; holdout</row>
      <row>../../../shared/data/esso_osaka/berthing/berthing_12-Nov-2020_11_38_50.csv; holdout</row>
      <row>../../../shared/data/esso_osaka/berthing/berthing_12-Nov-2020_11_49_21.csv; holdout</row>
      <row>../../../shared/data/esso_osaka/berthing/berthing_12-Nov-2020_13_09_11.csv; holdout</row>
      <row>../../../shared/data/esso_osaka/berthing/berthing_12-Nov-2020_13_21_03.csv; holdout</row>
      <row>../../../shared/data/esso_osaka/berthing/berthing_12-Nov-2020_13_37_05.csv; holdout</row>
  </table>
</fit>
