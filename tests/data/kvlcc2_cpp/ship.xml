<?xml version="1.0"?>
<!-- Written by tests/data/kvlcc2_cpp/generate.py from config/ships/kvlcc2/ship.xml (do not edit by hand). -->
<ship name="KVLCC2 with a controllable-pitch propeller (test ship, deep water)">
  <coeff name="provenance" type="string" value="TEST SHIP: config/ships/kvlcc2 with a controllable-pitch propeller (tests/data/kvlcc2_cpp/generate.py). Tabular form of KVLCC2 full scale. MMG coefficients: Yasukawa and Yoshimura (2015) J Mar Sci Technol 20:37-52, KVLCC2 tables (KVLCC2 L7 model, used unchanged by Froude similarity). KG, GM_T, k_xx, rudder rate: SIMMAN 2008 KVLCC2 data. A_w from C_WP = (1+2C_B)/3 (Schneekluth and Bertram 1998), GM_L from a Murray-type estimate; heave/roll/pitch added mass and damping are engineering estimates (docs/kvlcc2.md)."/>
  <particulars>
    <coeff name="Lpp" unit="m" type="real" value="320.0" comment="[YY15] particulars"/>
    <coeff name="B" unit="m" type="real" value="58.0" comment="[YY15] particulars"/>
    <coeff name="T" unit="m" type="real" value="20.8" comment="[YY15] particulars, even keel"/>
    <coeff name="volume" unit="m3" type="real" value="312600" comment="[YY15] particulars (C_B 0.810)"/>
    <coeff name="rho" unit="kg/m3" type="real" value="1025.0" comment="sea water; the model file uses the same density so both are exactly Froude-similar"/>
    <coeff name="xG" unit="m" type="real" value="11.2" comment="[YY15] particulars, forward of midship (x'_G = 0.035)"/>
    <coeff name="KG" unit="m" type="real" value="18.6" comment="[SIMMAN]; zG = T - KG below the waterline (2.2 m at full scale)"/>
    <coeff name="kxx" unit="m" type="real" value="23.2" comment="[SIMMAN] k_xx = 0.40 B"/>
    <coeff name="kyy" unit="m" type="real" value="80.0" comment="0.25 L (usual value; [SIMMAN] k_yy/L = 0.25)"/>
    <coeff name="kzz" unit="m" type="real" value="80.0" comment="[YY15] k_zz = 0.25 L"/>
    <coeff name="Aw" unit="m2" type="real" value="16205" comment="estimate: C_WP = (1 + 2*0.810)/3 = 0.8733 [SB98]; A_w = C_WP L B"/>
    <coeff name="GM_T" unit="m" type="real" value="5.71" comment="[SIMMAN]"/>
    <coeff name="GM_L" unit="m" type="real" value="347" comment="estimate: BM_L = 0.075 C_WP^2 L^2 / (C_B T) (Murray-type), sets only the pitch period"/>
    <coeff name="scale" type="real" value="1.0"/>
  </particulars>
  <rudder id="1">
    <coeff name="x" unit="m" type="real" value="-160.0"/>
    <coeff name="y" unit="m" type="real" value="0.0"/>
    <coeff name="z" unit="m" type="real" value="12.9" comment="T - H_R/2 (assumption; 12.9 m at full scale)"/>
    <coeff name="area" unit="m2" type="real" value="112.5"/>
    <coeff name="span" unit="m" type="real" value="15.8"/>
    <coeff name="max_angle" unit="deg" type="real" value="35.0"/>
    <coeff name="max_rate" unit="deg/s" type="real" value="2.34"/>
  </rudder>
  <propeller id="1">
    <coeff name="x" unit="m" type="real" value="-153.6"/>
    <coeff name="y" unit="m" type="real" value="0.0"/>
    <coeff name="z" unit="m" type="real" value="0.0" comment="thrust taken at the waterplane: no pitch moment (Y&amp;Y is 3-DOF)"/>
    <coeff name="diameter" unit="m" type="real" value="9.86"/>
    <coeff name="max_rps" unit="rps" type="real" value="2.5"/>
    <coeff name="handedness" type="string" value="right"/>
    <coeff name="pitch_control" type="string" value="cpp"/>
    <coeff name="design_pitch_ratio" value="0.721" comment="KVLCC2 propeller P/D at 0.7 R (SIMMAN 2008): the pitch of the CT_star table"/>
    <coeff name="shaft_rps" unit="rpm" value="96" comment="constant shaft rate (illustrative)"/>
    <coeff name="max_pitch_rate" unit="1/s" value="0.1"/>
  </propeller>
  <engine>
    <coeff name="telegraph_names" type="string" value="1 full, 2 half, 3 slow, 4 dead slow, 5 stop, 6 half astern"/>
    <table name="telegraph">
      <col name="position" unit="-"/><col name="pitch_ratio" unit="-"/>
      <row>1; 0.721</row>
      <row>2; 0.55</row>
      <row>3; 0.40</row>
      <row>4; 0.30</row>
      <row>5; 0.0</row>
      <row>6; -0.45</row>
    </table>
  </engine>
  <component type="tabular_hull" file="../../../config/ships/kvlcc2/hull.xml"/>
  <component type="tabular_propeller" propeller="1">
    <!-- Converted from mmg_propeller: C_T* quadrant 1 = K_T(J) = k0 + k1 J + k2 J^2 exactly; other quadrants generic (docs/tabular_model.md). -->
    <table name="CT_star">
      <col name="eps" unit="deg"/><col name="T/h=0" unit="-"/>
      <row>-180; -0.1080334256</row>
      <row>-175; -0.1045337337</row>
      <row>-170; -0.09414099425</row>
      <row>-165; -0.07717098543</row>
      <row>-160; -0.05413933236</row>
      <row>-155; -0.02574584017</row>
      <row>-150; 0.007146769253</row>
      <row>-145; 0.04353907061</row>
      <row>-140; 0.08232530224</row>
      <row>-135; 0.1223269641</row>
      <row>-130; 0.162328626</row>
      <row>-125; 0.2011148577</row>
      <row>-120; 0.237507159</row>
      <row>-115; 0.2703997684</row>
      <row>-110; 0.2987932606</row>
      <row>-105; 0.3218249137</row>
      <row>-100; 0.3387949225</row>
      <row>-95; 0.349187662</row>
      <row>-90; 0.3526873539</row>
      <row>-85; 0.3511806333</row>
      <row>-80; 0.3467062523</row>
      <row>-75; 0.3394001628</row>
      <row>-70; 0.3294843566</row>
      <row>-65; 0.3172601205</row>
      <row>-60; 0.3030988817</row>
      <row>-55; 0.2874309223</row>
      <row>-50; 0.2707323052</row>
      <row>-45; 0.2535104095</row>
      <row>-40; 0.2362885139</row>
      <row>-35; 0.2195898968</row>
      <row>-30; 0.2039219374</row>
      <row>-25; 0.1897606985</row>
      <row>-20; 0.1775364624</row>
      <row>-15; 0.1676206563</row>
      <row>-10; 0.1603145668</row>
      <row>-5; 0.1558401858</row>
      <row>0; 0.1543334652</row>
      <row>5; 0.1228038212</row>
      <row>10; 0.08452940394</row>
      <row>15; 0.04067316227</row>
      <row>20; -0.007432354128</row>
      <row>25; -0.05832548347</row>
      <row>30; -0.1104598638</row>
      <row>35; -0.1622514183</row>
      <row>40; -0.2121264868</row>
      <row>45; -0.2585696407</row>
      <row>50; -0.3001697281</row>
      <row>55; -0.3356627515</row>
      <row>60; -0.3639702733</row>
      <row>65; -0.3842321838</row>
      <row>70; -0.3958328351</row>
      <row>75; -0.3984197473</row>
      <row>80; -0.3919143183</row>
      <row>85; -0.3765142124</row>
      <row>90; -0.3526873539</row>
      <row>95; -0.3508289324</row>
      <row>100; -0.3453101353</row>
      <row>105; -0.3362986483</row>
      <row>110; -0.3240682809</row>
      <row>115; -0.3089906466</row>
      <row>120; -0.2915238718</row>
      <row>125; -0.2721986756</row>
      <row>130; -0.2516022442</row>
      <row>135; -0.2303603898</row>
      <row>140; -0.2091185354</row>
      <row>145; -0.188522104</row>
      <row>150; -0.1691969077</row>
      <row>155; -0.1517301329</row>
      <row>160; -0.1366524986</row>
      <row>165; -0.1244221313</row>
      <row>170; -0.1154106442</row>
      <row>175; -0.1098918471</row>
      <row>180; -0.1080334256</row>
    </table>
    <table name="thrust_deduction">
      <col name="eps" unit="deg"/><col name="T/h=0" unit="-"/>
      <row>-180; 0.22</row>
      <row>0; 0.22</row>
      <row>180; 0.22</row>
    </table>
    <table name="wake">
      <col name="beta_P" unit="deg"/><col name="T/h=0" unit="-"/>
      <row>-180; 0</row>
      <row>-178; 0</row>
      <row>-176; 0</row>
      <row>-174; 0</row>
      <row>-172; 0</row>
      <row>-170; 0</row>
      <row>-168; 0</row>
      <row>-166; 0</row>
      <row>-164; 0</row>
      <row>-162; 0</row>
      <row>-160; 0</row>
      <row>-158; 0</row>
      <row>-156; 0</row>
      <row>-154; 0</row>
      <row>-152; 0</row>
      <row>-150; 0</row>
      <row>-148; 0</row>
      <row>-146; 0</row>
      <row>-144; 0</row>
      <row>-142; 0</row>
      <row>-140; 0</row>
      <row>-138; 0</row>
      <row>-136; 0</row>
      <row>-134; 0</row>
      <row>-132; 0</row>
      <row>-130; 0</row>
      <row>-128; 0</row>
      <row>-126; 0</row>
      <row>-124; 0</row>
      <row>-122; 0</row>
      <row>-120; 0</row>
      <row>-118; 0</row>
      <row>-116; 0</row>
      <row>-114; 0</row>
      <row>-112; 0</row>
      <row>-110; 0</row>
      <row>-108; 0</row>
      <row>-106; 0</row>
      <row>-104; 0</row>
      <row>-102; 0</row>
      <row>-100; 0</row>
      <row>-98; 0</row>
      <row>-96; 0</row>
      <row>-94; 0</row>
      <row>-92; 0</row>
      <row>-90; 0.3425928351</row>
      <row>-88; 0.3427803174</row>
      <row>-86; 0.3429813561</row>
      <row>-84; 0.3431969314</row>
      <row>-82; 0.3434280946</row>
      <row>-80; 0.3436759726</row>
      <row>-78; 0.3439417742</row>
      <row>-76; 0.3442267953</row>
      <row>-74; 0.3445324257</row>
      <row>-72; 0.3448601555</row>
      <row>-70; 0.3452115828</row>
      <row>-68; 0.345588421</row>
      <row>-66; 0.3459925076</row>
      <row>-64; 0.3464258127</row>
      <row>-62; 0.3468904493</row>
      <row>-60; 0.3473886827</row>
      <row>-58; 0.3479229422</row>
      <row>-56; 0.3484958329</row>
      <row>-54; 0.3491101481</row>
      <row>-52; 0.3497688831</row>
      <row>-50; 0.3504752498</row>
      <row>-48; 0.3512326923</row>
      <row>-46; 0.3520449038</row>
      <row>-44; 0.3529158446</row>
      <row>-42; 0.3538497612</row>
      <row>-40; 0.3548512073</row>
      <row>-38; 0.3559250658</row>
      <row>-36; 0.3570765726</row>
      <row>-34; 0.3583113424</row>
      <row>-32; 0.3596353957</row>
      <row>-30; 0.3610551884</row>
      <row>-28; 0.3625776433</row>
      <row>-26; 0.3642101835</row>
      <row>-24; 0.3659607692</row>
      <row>-22; 0.3678379359</row>
      <row>-20; 0.3698508365</row>
      <row>-18; 0.3720092855</row>
      <row>-16; 0.3743238072</row>
      <row>-14; 0.376805687</row>
      <row>-12; 0.3794670261</row>
      <row>-10; 0.3823208009</row>
      <row>-8; 0.3853809259</row>
      <row>-6; 0.3886623218</row>
      <row>-4; 0.3921809884</row>
      <row>-2; 0.3959540821</row>
      <row>0; 0.4</row>
      <row>2; 0.3757244927</row>
      <row>4; 0.3530859305</row>
      <row>6; 0.3319739311</row>
      <row>8; 0.3122855553</row>
      <row>10; 0.2939248053</row>
      <row>12; 0.2768021568</row>
      <row>14; 0.2608341221</row>
      <row>16; 0.2459428433</row>
      <row>18; 0.2320557128</row>
      <row>20; 0.2191050187</row>
      <row>22; 0.2070276154</row>
      <row>24; 0.1957646151</row>
      <row>26; 0.1852611011</row>
      <row>28; 0.1754658597</row>
      <row>30; 0.1663311306</row>
      <row>32; 0.1578123742</row>
      <row>34; 0.1498680544</row>
      <row>36; 0.1424594356</row>
      <row>38; 0.1355503946</row>
      <row>40; 0.1291072437</row>
      <row>42; 0.1230985672</row>
      <row>44; 0.1174950675</row>
      <row>46; 0.1122694229</row>
      <row>48; 0.1073961537</row>
      <row>50; 0.1028514986</row>
      <row>52; 0.0986132986</row>
      <row>54; 0.09466088871</row>
      <row>56; 0.09097499759</row>
      <row>58; 0.08753765335</row>
      <row>60; 0.08433209599</row>
      <row>62; 0.08134269565</row>
      <row>64; 0.07855487646</row>
      <row>66; 0.07595504538</row>
      <row>68; 0.07353052603</row>
      <row>70; 0.07126949678</row>
      <row>72; 0.06916093318</row>
      <row>74; 0.06719455416</row>
      <row>76; 0.06536077194</row>
      <row>78; 0.06365064526</row>
      <row>80; 0.06205583578</row>
      <row>82; 0.06056856744</row>
      <row>84; 0.05918158853</row>
      <row>86; 0.05788813633</row>
      <row>88; 0.05668190415</row>
      <row>90; 0.05555701057</row>
      <row>92; 0</row>
      <row>94; 0</row>
      <row>96; 0</row>
      <row>98; 0</row>
      <row>100; 0</row>
      <row>102; 0</row>
      <row>104; 0</row>
      <row>106; 0</row>
      <row>108; 0</row>
      <row>110; 0</row>
      <row>112; 0</row>
      <row>114; 0</row>
      <row>116; 0</row>
      <row>118; 0</row>
      <row>120; 0</row>
      <row>122; 0</row>
      <row>124; 0</row>
      <row>126; 0</row>
      <row>128; 0</row>
      <row>130; 0</row>
      <row>132; 0</row>
      <row>134; 0</row>
      <row>136; 0</row>
      <row>138; 0</row>
      <row>140; 0</row>
      <row>142; 0</row>
      <row>144; 0</row>
      <row>146; 0</row>
      <row>148; 0</row>
      <row>150; 0</row>
      <row>152; 0</row>
      <row>154; 0</row>
      <row>156; 0</row>
      <row>158; 0</row>
      <row>160; 0</row>
      <row>162; 0</row>
      <row>164; 0</row>
      <row>166; 0</row>
      <row>168; 0</row>
      <row>170; 0</row>
      <row>172; 0</row>
      <row>174; 0</row>
      <row>176; 0</row>
      <row>178; 0</row>
      <row>180; 0</row>
    </table>
  </component>
  <component type="tabular_rudder" rudder="1" propeller="1">
    <!-- Converted from mmg_rudder: C_N = f_alpha sin(alpha), same inflow model. -->
    <table name="C_N">
      <col name="alpha" unit="deg"/><col name="T/h=0" unit="-"/>
      <row>-180; -3.364104757e-16</row>
      <row>-175; -0.2394168253</row>
      <row>-170; -0.4770115441</row>
      <row>-165; -0.7109759169</row>
      <row>-160; -0.9395293337</row>
      <row>-155; -1.160932365</row>
      <row>-150; -1.3735</row>
      <row>-145; -1.575614471</row>
      <row>-140; -1.765737564</row>
      <row>-135; -1.942422328</row>
      <row>-130; -2.104324085</row>
      <row>-125; -2.250210666</row>
      <row>-120; -2.378971784</row>
      <row>-115; -2.489627491</row>
      <row>-110; -2.581335629</row>
      <row>-105; -2.653398245</row>
      <row>-100; -2.705266898</row>
      <row>-95; -2.736546836</row>
      <row>-90; -2.747</row>
      <row>-85; -2.736546836</row>
      <row>-80; -2.705266898</row>
      <row>-75; -2.653398245</row>
      <row>-70; -2.581335629</row>
      <row>-65; -2.489627491</row>
      <row>-60; -2.378971784</row>
      <row>-55; -2.250210666</row>
      <row>-50; -2.104324085</row>
      <row>-45; -1.942422328</row>
      <row>-40; -1.765737564</row>
      <row>-35; -1.575614471</row>
      <row>-30; -1.3735</row>
      <row>-25; -1.160932365</row>
      <row>-20; -0.9395293337</row>
      <row>-15; -0.7109759169</row>
      <row>-10; -0.4770115441</row>
      <row>-5; -0.2394168253</row>
      <row>0; 0</row>
      <row>5; 0.2394168253</row>
      <row>10; 0.4770115441</row>
      <row>15; 0.7109759169</row>
      <row>20; 0.9395293337</row>
      <row>25; 1.160932365</row>
      <row>30; 1.3735</row>
      <row>35; 1.575614471</row>
      <row>40; 1.765737564</row>
      <row>45; 1.942422328</row>
      <row>50; 2.104324085</row>
      <row>55; 2.250210666</row>
      <row>60; 2.378971784</row>
      <row>65; 2.489627491</row>
      <row>70; 2.581335629</row>
      <row>75; 2.653398245</row>
      <row>80; 2.705266898</row>
      <row>85; 2.736546836</row>
      <row>90; 2.747</row>
      <row>95; 2.736546836</row>
      <row>100; 2.705266898</row>
      <row>105; 2.653398245</row>
      <row>110; 2.581335629</row>
      <row>115; 2.489627491</row>
      <row>120; 2.378971784</row>
      <row>125; 2.250210666</row>
      <row>130; 2.104324085</row>
      <row>135; 1.942422328</row>
      <row>140; 1.765737564</row>
      <row>145; 1.575614471</row>
      <row>150; 1.3735</row>
      <row>155; 1.160932365</row>
      <row>160; 0.9395293337</row>
      <row>165; 0.7109759169</row>
      <row>170; 0.4770115441</row>
      <row>175; 0.2394168253</row>
      <row>180; 3.364104757e-16</row>
    </table>
    <coeff name="t_R" unit="-" value="0.387"/>
    <coeff name="a_H" unit="-" value="0.312"/>
    <coeff name="x_H" unit="-" value="-0.464"/>
    <coeff name="epsilon" unit="-" value="1.09"/>
    <coeff name="kappa" unit="-" value="0.5"/>
    <coeff name="gamma_R_plus" unit="-" value="0.64"/>
    <coeff name="gamma_R_minus" unit="-" value="0.395"/>
    <coeff name="l_R" unit="-" value="-0.71"/>
  </component>
  <component type="hydrostatics">
    <coeff name="heave_added_mass" type="real" value="1.0"/>
    <coeff name="roll_added_inertia" type="real" value="0.20"/>
    <coeff name="pitch_added_inertia" type="real" value="1.0"/>
    <coeff name="heave_damping" type="real" value="0.20"/>
    <coeff name="roll_damping" type="real" value="0.05"/>
    <coeff name="pitch_damping" type="real" value="0.20"/>
  </component>
  <component type="squat">
    <coeff name="c_sinkage" type="real" value="1.46"/>
    <coeff name="c_trim" type="real" value="0"/>
    <coeff name="channel_factor" type="string" value="true"/>
    <coeff name="restoring" type="string" value="false"/>
  </component>
</ship>
