<mujoco model="avs_office">
  <compiler angle="radian"/>

  <option timestep="0.05" gravity="0 0 0" integrator="implicitfast"/>

  <size nkey="1"/>

  <default>
    <default class="robot/main"/>
  </default>

  <asset>
    <material name="default"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10 10 0.1" pos="10 10 0" type="plane" contype="0" conaffinity="0" rgba="0.6 0.58 0.55 1"/>
    <geom name="box_c_0" size="10 0.06 0.45" pos="10 -0.06 0.45" type="box" conaffinity="2" rgba="0.865846 0.855778 0.805438 1"/>
    <geom name="box_c_1" size="10 0.06 0.2" pos="10 -0.06 2.3" type="box" conaffinity="2" rgba="0.865846 0.855778 0.805438 1"/>
    <geom name="box_c_2" size="0.85 0.06 0.6" pos="0.85 -0.06 1.5" type="box" conaffinity="2" rgba="0.865846 0.855778 0.805438 1"/>
    <geom name="box_c_3" size="0.7 0.06 0.6" pos="4 -0.06 1.5" type="box" conaffinity="2" rgba="0.865846 0.855778 0.805438 1"/>
    <geom name="box_c_4" size="3.7 0.06 0.6" pos="10 -0.06 1.5" type="box" conaffinity="2" rgba="0.865846 0.855778 0.805438 1"/>
    <geom name="box_c_5" size="0.7 0.06 0.6" pos="16 -0.06 1.5" type="box" conaffinity="2" rgba="0.865846 0.855778 0.805438 1"/>
    <geom name="box_c_6" size="0.85 0.06 0.6" pos="19.15 -0.06 1.5" type="box" conaffinity="2" rgba="0.865846 0.855778 0.805438 1"/>
    <geom name="box_c_7" size="10 0.06 0.45" pos="10 20.06 0.45" type="box" conaffinity="2" rgba="0.872338 0.862194 0.811477 1"/>
    <geom name="box_c_8" size="10 0.06 0.2" pos="10 20.06 2.3" type="box" conaffinity="2" rgba="0.872338 0.862194 0.811477 1"/>
    <geom name="box_c_9" size="0.85 0.06 0.6" pos="0.85 20.06 1.5" type="box" conaffinity="2" rgba="0.872338 0.862194 0.811477 1"/>
    <geom name="box_c_10" size="0.7 0.06 0.6" pos="4 20.06 1.5" type="box" conaffinity="2" rgba="0.872338 0.862194 0.811477 1"/>
    <geom name="box_c_11" size="3.7 0.06 0.6" pos="10 20.06 1.5" type="box" conaffinity="2" rgba="0.872338 0.862194 0.811477 1"/>
    <geom name="box_c_12" size="0.7 0.06 0.6" pos="16 20.06 1.5" type="box" conaffinity="2" rgba="0.872338 0.862194 0.811477 1"/>
    <geom name="box_c_13" size="0.85 0.06 0.6" pos="19.15 20.06 1.5" type="box" conaffinity="2" rgba="0.872338 0.862194 0.811477 1"/>
    <geom name="box_c_14" size="0.06 10 1.25" pos="-0.06 10 1.25" type="box" conaffinity="2" rgba="0.8102 0.830455 0.85071 1"/>
    <geom name="box_c_15" size="0.06 10 1.25" pos="20.06 10 1.25" type="box" conaffinity="2" rgba="0.792814 0.812634 0.832454 1"/>
    <geom name="box_c_16" size="0.06 3.67881 1.25" pos="10.374 3.67881 1.25" type="box" conaffinity="2" rgba="0.863862 0.822726 0.761022 1"/>
    <geom name="box_c_17" size="0.06 2.42224 1.25" pos="10.374 10.9799 1.25" type="box" conaffinity="2" rgba="0.864167 0.823016 0.76129 1"/>
    <geom name="box_c_18" size="0.06 2.69895 1.25" pos="10.374 17.3011 1.25" type="box" conaffinity="2" rgba="0.830671 0.791115 0.731781 1"/>
    <geom name="box_c_19" size="2.41692 0.06 1.25" pos="2.41692 11.3873 1.25" type="box" conaffinity="2" rgba="0.862729 0.821646 0.760023 1"/>
    <geom name="box_c_20" size="2.14006 0.06 1.25" pos="8.1739 11.3873 1.25" type="box" conaffinity="2" rgba="0.826749 0.78738 0.728327 1"/>
    <geom name="box_c_21" size="2.56705 0.06 1.25" pos="13.001 8.53077 1.25" type="box" conaffinity="2" rgba="0.822558 0.783388 0.724634 1"/>
    <geom name="box_c_22" size="1.61597 0.06 1.25" pos="18.384 8.53077 1.25" type="box" conaffinity="2" rgba="0.836418 0.796588 0.736844 1"/>
    <geom name="box_c_23" size="1.10747 0.622649 0.37" pos="8.22063 2.92731 0.37" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_24" size="0.25 0.25 0.25" pos="7.34798 3.20418 0.25" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_25" size="0.25 0.25 0.25" pos="9.09328 3.20418 0.25" quat="-0.707107 0 0 -0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_26" size="0.25 0.25 0.25" pos="7.34798 2.46587 0.25" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_27" size="0.25 0.25 0.25" pos="9.09328 2.46587 0.25" quat="-0.707107 0 0 -0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_28" size="0.25 0.25 0.25" pos="7.34798 1.72755 0.25" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_29" size="0.25 0.25 0.25" pos="9.09328 1.72755 0.25" quat="-0.707107 0 0 -0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_30" size="0.406867 0.242972 0.40756" pos="0.312972 9.06593 0.40756" quat="0.707107 0 0 -0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_31" size="0.22 0.22 0.225" pos="5.6596 7.97834 0.225" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_32" size="0.408152 0.311095 0.39701" pos="1.52882 11.0062 0.39701" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_33" size="0.22 0.22 0.225" pos="5.74385 1.38739 0.225" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_34" size="0.38 0.33 0.334597" pos="2.16245 3.37407 0.334597" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_35" size="0.38 0.33 0.247356" pos="0.946832 4.90228 0.247356" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_36" size="0.38 0.33 0.293749" pos="3.42859 8.49029 0.293749" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_37" size="0.555777 0.17 0.61" pos="0.26 1.32509 0.61" quat="0.707107 0 0 -0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_38" size="0.17 0.17 0.225" pos="4.36873 7.03971 0.225" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_39" size="0.17 0.17 0.225" pos="4.25103 5.39946 0.225" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_40" size="0.676965 0.358946 0.37" pos="5.18055 3.56136 0.37" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_41" size="0.28 0.25 0.25" pos="4.6516 3.56136 0.25" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_42" size="1.06 0.42 0.4" pos="5.17228 16.0881 0.4" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_43" size="0.86 0.42 0.4" pos="3.87228 14.7381 0.4" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_44" size="0.86 0.42 0.4" pos="3.87228 17.4381 0.4" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_45" size="0.55 0.35 0.225" pos="3.97228 16.0881 0.225" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_46" size="0.412221 0.17 0.61" pos="7.87187 11.6473 0.61" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_47" size="0.467997 0.17 0.61" pos="0.26 15.8647 0.61" quat="0.707107 0 0 -0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_48" size="0.22 0.22 0.225" pos="8.85482 16.5118 0.225" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_49" size="0.22 0.22 0.225" pos="6.95741 19.5005 0.225" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_50" size="0.22 0.22 0.225" pos="5.61319 19.0304 0.225" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_51" size="0.457304 0.17 0.99" pos="18.6854 8.27077 0.99" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_52" size="0.474444 0.17 0.99" pos="10.634 2.56321 0.99" quat="0.707107 0 0 -0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_53" size="0.506943 0.17 0.99" pos="19.74 5.5704 0.99" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_54" size="0.586545 0.17 0.99" pos="19.74 2.71024 0.99" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_55" size="0.567214 0.17 0.8" pos="14.131 0.26 0.8" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_56" size="1.00959 0.514798 0.37" pos="13.3911 2.84845 0.37" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_57" size="0.25 0.25 0.25" pos="14.1559 2.84845 0.25" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_58" size="0.25 0.25 0.25" pos="12.6263 2.84845 0.25" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_59" size="1.10702 0.637009 0.37" pos="17.4351 2.46584 0.37" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_60" size="0.25 0.25 0.25" pos="18.3221 2.46584 0.25" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_61" size="0.25 0.25 0.25" pos="16.5481 2.46584 0.25" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_62" size="0.413858 0.250467 0.470557" pos="10.6944 5.26198 0.470557" quat="0.707107 0 0 -0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_63" size="0.38 0.33 0.464271" pos="13.7223 7.98878 0.464271" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_64" size="0.38 0.33 0.122428" pos="15.4445 5.78544 0.122428" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_65" size="0.18 0.18 0.8" pos="18.1386 5.43688 0.8" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_66" size="0.22 0.22 0.225" pos="14.1097 6.27991 0.225" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_67" size="0.759892 0.407382 0.37" pos="18.7298 15.1246 0.37" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_68" size="0.28 0.25 0.25" pos="18.7298 15.7019 0.25" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_69" size="0.642336 0.365527 0.37" pos="15.8442 12.7911 0.37" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_70" size="0.28 0.25 0.25" pos="15.8442 12.2555 0.25" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_71" size="0.746142 0.364874 0.37" pos="12.3601 10.7196 0.37" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_72" size="0.28 0.25 0.25" pos="11.8252 10.7196 0.25" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_73" size="0.698449 0.409077 0.37" pos="12.2391 18.071 0.37" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_74" size="0.28 0.25 0.25" pos="12.8182 18.071 0.25" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_75" size="0.661455 0.400687 0.37" pos="16.0651 15.5064 0.37" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_76" size="0.28 0.25 0.25" pos="15.4945 15.5064 0.25" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_77" size="0.653808 0.363759 0.37" pos="15.9146 18.4826 0.37" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_78" size="0.28 0.25 0.25" pos="15.9146 17.9489 0.25" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_79" size="0.374458 0.291973 0.40081" pos="18.9562 8.89274 0.40081" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_80" size="0.325035 0.247538 0.416234" pos="19.6825 19.1376 0.416234" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_81" size="0.22 0.22 0.225" pos="13.3893 12.5869 0.225" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_82" size="0.17 0.17 0.225" pos="17.9933 13.3663 0.225" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_83" size="0.38 0.33 0.623222" pos="12.429 16.0958 0.623222" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="target0_0" size="0.09 0.035 0.12" pos="18.8117 9.05927 0.921619" quat="0.0431081 0 0 0.99907" type="box" contype="0" conaffinity="0" group="2" rgba="0.86 0.1 0.07 1"/>
    <geom name="target0_1" size="0.092 0.037 0.025" pos="18.8117 9.05927 0.971619" quat="0.0431081 0 0 0.99907" type="box" contype="0" conaffinity="0" group="2" rgba="0.95 0.82 0.3 1"/>
    <geom name="box_0" size="1.10747 0.622649 0.02" pos="8.22063 2.92731 0.72" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.853032 0.853032 0.834488 1"/>
    <geom name="box_1" size="0.03 0.03 0.35" pos="7.65798 3.97478 0.35" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_2" size="0.03 0.03 0.35" pos="8.78328 3.97478 0.35" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_3" size="0.03 0.03 0.35" pos="7.65798 1.87984 0.35" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_4" size="0.03 0.03 0.35" pos="8.78328 1.87984 0.35" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_5" size="0.23 0.22 0.04" pos="7.34798 3.20418 0.46" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.50012 0.100024 0.100024 1"/>
    <geom name="box_6" size="0.22 0.03 0.22" pos="7.14798 3.20418 0.75" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.50012 0.100024 0.100024 1"/>
    <geom name="box_7" size="0.23 0.22 0.04" pos="9.09328 3.20418 0.46" quat="-0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.531978 0.106396 0.106396 1"/>
    <geom name="box_8" size="0.22 0.03 0.22" pos="9.29328 3.20418 0.75" quat="-0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.531978 0.106396 0.106396 1"/>
    <geom name="box_9" size="0.23 0.22 0.04" pos="7.34798 2.46587 0.46" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.456567 0.456567 0.487004 1"/>
    <geom name="box_10" size="0.22 0.03 0.22" pos="7.14798 2.46587 0.75" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.456567 0.456567 0.487004 1"/>
    <geom name="box_11" size="0.23 0.22 0.04" pos="9.09328 2.46587 0.46" quat="-0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.114701 0.114701 0.12426 1"/>
    <geom name="box_12" size="0.22 0.03 0.22" pos="9.29328 2.46587 0.75" quat="-0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.114701 0.114701 0.12426 1"/>
    <geom name="box_13" size="0.23 0.22 0.04" pos="7.34798 1.72755 0.46" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.452381 0.452381 0.482539 1"/>
    <geom name="box_14" size="0.22 0.03 0.22" pos="7.14798 1.72755 0.75" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.452381 0.452381 0.482539 1"/>
    <geom name="box_15" size="0.23 0.22 0.04" pos="9.09328 1.72755 0.46" quat="-0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.510645 0.102129 0.102129 1"/>
    <geom name="box_16" size="0.22 0.03 0.22" pos="9.29328 1.72755 0.75" quat="-0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.510645 0.102129 0.102129 1"/>
    <geom name="box_17" size="0.406867 0.222972 0.40756" pos="0.312972 9.06593 0.40756" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.610683 0.610683 0.631039 1"/>
    <geom name="box_18" size="0.386867 0.005 0.120853" pos="0.540943 9.06593 0.135853" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.640745 0.640745 0.662104 1"/>
    <geom name="box_19" size="0.06 0.008 0.01" pos="0.550943 9.06593 0.135853" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_20" size="0.386867 0.005 0.120853" pos="0.540943 9.06593 0.40756" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.601866 0.601866 0.621929 1"/>
    <geom name="box_21" size="0.06 0.008 0.01" pos="0.550943 9.06593 0.40756" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_22" size="0.386867 0.005 0.120853" pos="0.540943 9.06593 0.679266" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.571277 0.571277 0.590319 1"/>
    <geom name="box_23" size="0.06 0.008 0.01" pos="0.550943 9.06593 0.679266" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_24" size="0.12 0.09 0.0256474" pos="0.297748 9.2377 0.840767" quat="0.999791 0 0 -0.0204593" type="box" contype="0" conaffinity="0" rgba="0.855523 0.754874 0.2013 1"/>
    <geom name="box_25" size="0.12 0.09 0.0226962" pos="0.297748 9.2377 0.88911" quat="0.989911 0 0 -0.141692" type="box" contype="0" conaffinity="0" rgba="0.474309 0.189724 0.426878 1"/>
    <geom name="box_26" size="0.13 0.11 0.09" pos="0.336737 8.81925 0.905119" type="box" contype="0" conaffinity="0" rgba="0.114167 0.237848 0.742086 1"/>
    <geom name="box_27" size="0.18 0.18 0.2" pos="5.6596 7.97834 0.2" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.740583 0.370291 0.211595 1"/>
    <geom name="box_28" size="0.408152 0.291095 0.39701" pos="1.52882 11.0062 0.39701" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.853441 0.853441 0.823319 1"/>
    <geom name="box_29" size="0.388152 0.005 0.117337" pos="1.52882 10.7101 0.132337" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.79842 0.79842 0.77024 1"/>
    <geom name="box_30" size="0.06 0.008 0.01" pos="1.52882 10.7001 0.132337" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_31" size="0.388152 0.005 0.117337" pos="1.52882 10.7101 0.39701" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.890789 0.890789 0.859349 1"/>
    <geom name="box_32" size="0.06 0.008 0.01" pos="1.52882 10.7001 0.39701" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_33" size="0.388152 0.005 0.117337" pos="1.52882 10.7101 0.661684" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.918315 0.918315 0.885904 1"/>
    <geom name="box_34" size="0.06 0.008 0.01" pos="1.52882 10.7001 0.661684" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_35" size="0.229821 0.273475 0.185392" pos="2.16431 3.38163 0.185392" quat="0.68208 0 0 0.731278" type="box" contype="0" conaffinity="0" rgba="0.666272 0.509502 0.323338 1"/>
    <geom name="box_36" size="0.206839 0.03 0.003" pos="2.16431 3.38163 0.372784" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_37" size="0.25686 0.199344 0.145205" pos="2.15272 3.40388 0.519989" quat="0.692561 0 0 0.721359" type="box" contype="0" conaffinity="0" rgba="0.656253 0.50184 0.318476 1"/>
    <geom name="box_38" size="0.231174 0.03 0.003" pos="2.15272 3.40388 0.667194" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_39" size="0.219055 0.188048 0.245356" pos="0.926233 4.90507 0.245356" quat="0.0313538 0 0 0.999508" type="box" contype="0" conaffinity="0" rgba="0.667018 0.510073 0.3237 1"/>
    <geom name="box_40" size="0.197149 0.03 0.003" pos="0.926233 4.90507 0.492712" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_41" size="0.313701 0.190885 0.146096" pos="3.44513 8.51294 0.146096" quat="0.705686 0 0 0.708524" type="box" contype="0" conaffinity="0" rgba="0.639868 0.489311 0.310524 1"/>
    <geom name="box_42" size="0.282331 0.03 0.003" pos="3.44513 8.51294 0.294193" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_43" size="0.299805 0.269055 0.143653" pos="3.40693 8.48109 0.439845" quat="0.756004 0 0 0.654567" type="box" contype="0" conaffinity="0" rgba="0.720997 0.55135 0.349896 1"/>
    <geom name="box_44" size="0.269825 0.03 0.003" pos="3.40693 8.48109 0.585498" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_45" size="0.018 0.17 0.61" pos="0.26 1.86286 0.61" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.61323 0.445086 0.276942 1"/>
    <geom name="box_46" size="0.018 0.17 0.61" pos="0.26 0.787309 0.61" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.61323 0.445086 0.276942 1"/>
    <geom name="box_47" size="0.519777 0.005 0.61" pos="0.095 1.32509 0.61" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.580281 0.421172 0.262063 1"/>
    <geom name="box_48" size="0.519777 0.17 0.018" pos="0.26 1.32509 1.202" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.61323 0.445086 0.276942 1"/>
    <geom name="box_49" size="0.519777 0.17 0.06" pos="0.26 1.32509 0.06" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.61323 0.445086 0.276942 1"/>
    <geom name="box_50" size="0.519777 0.17 0.018" pos="0.26 1.32509 0.44" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.61323 0.445086 0.276942 1"/>
    <geom name="box_51" size="0.13 0.11 0.09" pos="0.269242 1.607 0.548" type="box" contype="0" conaffinity="0" rgba="0.128603 0.267923 0.83592 1"/>
    <geom name="box_52" size="0.13 0.11 0.09" pos="0.262805 1.04187 0.548" type="box" contype="0" conaffinity="0" rgba="0.110691 0.230607 0.719493 1"/>
    <geom name="box_53" size="0.519777 0.17 0.018" pos="0.26 1.32509 0.82" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.61323 0.445086 0.276942 1"/>
    <geom name="box_54" size="0.16 0.16 0.2" pos="4.36873 7.03971 0.2" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.111568 0.232433 0.725191 1"/>
    <geom name="box_55" size="0.17 0.17 0.012" pos="4.36873 7.03971 0.41" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.0996453 0.179361 0.597872 1"/>
    <geom name="box_56" size="0.676965 0.358946 0.015" pos="5.18055 3.56136 0.725" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.535003 0.369638 0.214001 1"/>
    <geom name="box_57" size="0.025 0.025 0.355" pos="4.8616 4.19832 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_58" size="0.025 0.025 0.355" pos="5.4995 4.19832 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_59" size="0.025 0.025 0.355" pos="4.8616 2.92439 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_60" size="0.025 0.025 0.355" pos="5.4995 2.92439 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_61" size="0.606965 0.01 0.25" pos="5.5095 3.56136 0.45" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.519666 0.359042 0.207867 1"/>
    <geom name="box_62" size="0.2 0.298946 0.3" pos="5.18055 3.13439 0.33" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.620495 0.620495 0.641178 1"/>
    <geom name="box_63" size="0.23 0.22 0.04" pos="4.6716 3.63552 0.46" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.125595 0.261656 0.816368 1"/>
    <geom name="box_64" size="0.22 0.03 0.22" pos="4.4716 3.63552 0.75" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.125595 0.261656 0.816368 1"/>
    <geom name="box_65" size="0.12 0.09 0.01" pos="5.19455 3.98562 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_66" size="0.02 0.02 0.1" pos="5.19455 3.98562 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_67" size="0.27 0.02 0.17" pos="5.19455 3.98562 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_68" size="0.22 0.07 0.012" pos="5.11144 3.04551 0.752" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_69" size="0.9 0.4 0.2" pos="5.17228 16.0881 0.22" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.124285 0.372854 0.248569 1"/>
    <geom name="box_70" size="0.9 0.09 0.2" pos="5.49228 16.0881 0.6" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.122275 0.366826 0.244551 1"/>
    <geom name="box_71" size="0.08 0.4 0.3" pos="5.17228 15.1081 0.32" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.124285 0.372854 0.248569 1"/>
    <geom name="box_72" size="0.08 0.4 0.3" pos="5.17228 17.0681 0.32" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.124285 0.372854 0.248569 1"/>
    <geom name="box_73" size="0.28 0.32 0.06" pos="5.15228 15.6381 0.47" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.115371 0.346113 0.230742 1"/>
    <geom name="box_74" size="0.28 0.32 0.06" pos="5.15228 16.0881 0.47" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.130844 0.392532 0.261688 1"/>
    <geom name="box_75" size="0.28 0.32 0.06" pos="5.15228 16.5381 0.47" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.119224 0.357673 0.238449 1"/>
    <geom name="box_76" size="0.7 0.4 0.2" pos="3.87228 14.7381 0.22" type="box" contype="0" conaffinity="0" rgba="0.124285 0.372854 0.248569 1"/>
    <geom name="box_77" size="0.7 0.09 0.2" pos="3.87228 14.4181 0.6" type="box" contype="0" conaffinity="0" rgba="0.127684 0.383052 0.255368 1"/>
    <geom name="box_78" size="0.08 0.4 0.3" pos="3.09228 14.7381 0.32" type="box" contype="0" conaffinity="0" rgba="0.124285 0.372854 0.248569 1"/>
    <geom name="box_79" size="0.08 0.4 0.3" pos="4.65228 14.7381 0.32" type="box" contype="0" conaffinity="0" rgba="0.124285 0.372854 0.248569 1"/>
    <geom name="box_80" size="0.33 0.32 0.06" pos="3.52228 14.7581 0.47" type="box" contype="0" conaffinity="0" rgba="0.128625 0.385874 0.257249 1"/>
    <geom name="box_81" size="0.33 0.32 0.06" pos="4.22228 14.7581 0.47" type="box" contype="0" conaffinity="0" rgba="0.126445 0.379335 0.25289 1"/>
    <geom name="box_82" size="0.7 0.4 0.2" pos="3.87228 17.4381 0.22" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.124285 0.372854 0.248569 1"/>
    <geom name="box_83" size="0.7 0.09 0.2" pos="3.87228 17.7581 0.6" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.127135 0.381406 0.25427 1"/>
    <geom name="box_84" size="0.08 0.4 0.3" pos="4.65228 17.4381 0.32" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.124285 0.372854 0.248569 1"/>
    <geom name="box_85" size="0.08 0.4 0.3" pos="3.09228 17.4381 0.32" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.124285 0.372854 0.248569 1"/>
    <geom name="box_86" size="0.33 0.32 0.06" pos="4.22228 17.4181 0.47" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.124431 0.373294 0.248863 1"/>
    <geom name="box_87" size="0.33 0.32 0.06" pos="3.52228 17.4181 0.47" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.124943 0.37483 0.249887 1"/>
    <geom name="box_88" size="0.55 0.35 0.025" pos="3.97228 16.0881 0.43" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.485817 0.323878 0.194327 1"/>
    <geom name="box_89" size="0.025 0.025 0.2" pos="4.27228 15.5881 0.2" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.485817 0.323878 0.194327 1"/>
    <geom name="box_90" size="0.025 0.025 0.2" pos="3.67228 15.5881 0.2" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.485817 0.323878 0.194327 1"/>
    <geom name="box_91" size="0.025 0.025 0.2" pos="4.27228 16.5881 0.2" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.485817 0.323878 0.194327 1"/>
    <geom name="box_92" size="0.025 0.025 0.2" pos="3.67228 16.5881 0.2" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.485817 0.323878 0.194327 1"/>
    <geom name="box_93" size="0.12 0.09 0.0158825" pos="3.84284 16.0046 0.470882" quat="0.998579 0 0 0.0532869" type="box" contype="0" conaffinity="0" rgba="0.144074 0.432222 0.192099 1"/>
    <geom name="box_94" size="0.12 0.09 0.0297422" pos="3.84284 16.0046 0.516507" quat="0.999913 0 0 -0.0132178" type="box" contype="0" conaffinity="0" rgba="0.953024 0.953024 0.900078 1"/>
    <geom name="box_95" size="0.12 0.09 0.0154552" pos="3.84284 16.0046 0.561705" quat="0.998063 0 0 0.0622065" type="box" contype="0" conaffinity="0" rgba="0.122106 0.305265 0.763163 1"/>
    <geom name="box_96" size="0.12 0.09 0.0298496" pos="3.84284 16.0046 0.607009" quat="0.993263 0 0 0.115884" type="box" contype="0" conaffinity="0" rgba="0.811343 0.429535 0.143178 1"/>
    <geom name="box_97" size="0.12 0.09 0.0242896" pos="4.06577 16.3641 0.47929" quat="0.995284 0 0 -0.0969996" type="box" contype="0" conaffinity="0" rgba="0.202053 0.555645 0.707185 1"/>
    <geom name="box_98" size="0.12 0.09 0.0281863" pos="4.06577 16.3641 0.531766" quat="0.9928 0 0 0.119781" type="box" contype="0" conaffinity="0" rgba="0.0943512 0.188702 0.566107 1"/>
    <geom name="box_99" size="0.12 0.09 0.0183107" pos="4.06577 16.3641 0.578263" quat="0.998009 0 0 -0.0630726" type="box" contype="0" conaffinity="0" rgba="0.141788 0.141788 0.141788 1"/>
    <geom name="box_100" size="0.018 0.17 0.61" pos="7.47765 11.6473 0.61" type="box" contype="0" conaffinity="0" rgba="0.936483 0.936483 0.915672 1"/>
    <geom name="box_101" size="0.018 0.17 0.61" pos="8.26609 11.6473 0.61" type="box" contype="0" conaffinity="0" rgba="0.936483 0.936483 0.915672 1"/>
    <geom name="box_102" size="0.376222 0.005 0.61" pos="7.87187 11.4823 0.61" type="box" contype="0" conaffinity="0" rgba="0.96128 0.96128 0.939919 1"/>
    <geom name="box_103" size="0.376222 0.17 0.018" pos="7.87187 11.6473 1.202" type="box" contype="0" conaffinity="0" rgba="0.936483 0.936483 0.915672 1"/>
    <geom name="box_104" size="0.376222 0.17 0.06" pos="7.87187 11.6473 0.06" type="box" contype="0" conaffinity="0" rgba="0.936483 0.936483 0.915672 1"/>
    <geom name="box_105" size="0.0275223 0.159738 0.103557" pos="7.64387 11.6475 0.223557" type="box" contype="0" conaffinity="0" rgba="0.11729 0.293225 0.733062 1"/>
    <geom name="box_106" size="0.0217152 0.0984221 0.0843677" pos="7.80312 11.7088 0.204368" type="box" contype="0" conaffinity="0" rgba="0.480625 0.19225 0.432563 1"/>
    <geom name="box_107" size="0.0253088 0.125696 0.117961" pos="7.90585 11.6816 0.237961" type="box" contype="0" conaffinity="0" rgba="0.0935138 0.187028 0.561083 1"/>
    <geom name="box_108" size="0.0278163 0.112517 0.131137" pos="7.96097 11.6947 0.251137" type="box" contype="0" conaffinity="0" rgba="0.745381 0.119261 0.0993842 1"/>
    <geom name="box_109" size="0.0153059 0.142788 0.124607" pos="8.05886 11.6645 0.244607" type="box" contype="0" conaffinity="0" rgba="0.146695 0.146695 0.146695 1"/>
    <geom name="box_110" size="0.0127061 0.0983537 0.0929179" pos="8.1177 11.7089 0.212918" type="box" contype="0" conaffinity="0" rgba="0.760806 0.121729 0.101441 1"/>
    <geom name="box_111" size="0.0173972 0.133528 0.123358" pos="8.1498 11.6737 0.243358" type="box" contype="0" conaffinity="0" rgba="0.932826 0.932826 0.881002 1"/>
    <geom name="box_112" size="0.0268811 0.151615 0.10713" pos="8.19608 11.6557 0.22713" type="box" contype="0" conaffinity="0" rgba="0.154169 0.462506 0.205558 1"/>
    <geom name="box_113" size="0.376222 0.17 0.018" pos="7.87187 11.6473 0.44" type="box" contype="0" conaffinity="0" rgba="0.936483 0.936483 0.915672 1"/>
    <geom name="box_114" size="0.0214985 0.139479 0.128448" pos="7.52715 11.6678 0.586448" type="box" contype="0" conaffinity="0" rgba="0.854717 0.754162 0.20111 1"/>
    <geom name="box_115" size="0.0213355 0.140531 0.119067" pos="7.78147 11.6667 0.577067" type="box" contype="0" conaffinity="0" rgba="0.519566 0.2834 0.1417 1"/>
    <geom name="box_116" size="0.0199045 0.110837 0.106481" pos="7.8716 11.6964 0.564481" type="box" contype="0" conaffinity="0" rgba="0.147682 0.147682 0.147682 1"/>
    <geom name="box_117" size="0.018935 0.097981 0.0971152" pos="7.97806 11.7093 0.555115" type="box" contype="0" conaffinity="0" rgba="0.914648 0.914648 0.863834 1"/>
    <geom name="box_118" size="0.0218843 0.15822 0.132532" pos="8.02088 11.649 0.590532" type="box" contype="0" conaffinity="0" rgba="0.143995 0.143995 0.143995 1"/>
    <geom name="box_119" size="0.0266227 0.115474 0.081347" pos="8.10494 11.6918 0.539347" type="box" contype="0" conaffinity="0" rgba="0.211792 0.582428 0.741271 1"/>
    <geom name="box_120" size="0.0133478 0.15979 0.113543" pos="8.14691 11.6475 0.571543" type="box" contype="0" conaffinity="0" rgba="0.212018 0.583049 0.742063 1"/>
    <geom name="box_121" size="0.0131838 0.103623 0.0944422" pos="8.17544 11.7036 0.552442" type="box" contype="0" conaffinity="0" rgba="0.852473 0.752182 0.200582 1"/>
    <geom name="box_122" size="0.376222 0.17 0.018" pos="7.87187 11.6473 0.82" type="box" contype="0" conaffinity="0" rgba="0.936483 0.936483 0.915672 1"/>
    <geom name="box_123" size="0.13 0.11 0.09" pos="7.66344 11.6336 0.928" type="box" contype="0" conaffinity="0" rgba="0.121865 0.253886 0.792123 1"/>
    <geom name="box_124" size="0.018 0.17 0.61" pos="0.26 16.3147 0.61" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.614277 0.445846 0.277415 1"/>
    <geom name="box_125" size="0.018 0.17 0.61" pos="0.26 15.4147 0.61" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.614277 0.445846 0.277415 1"/>
    <geom name="box_126" size="0.431997 0.005 0.61" pos="0.095 15.8647 0.61" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.652608 0.473667 0.294726 1"/>
    <geom name="box_127" size="0.431997 0.17 0.018" pos="0.26 15.8647 1.202" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.614277 0.445846 0.277415 1"/>
    <geom name="box_128" size="0.431997 0.17 0.06" pos="0.26 15.8647 0.06" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.614277 0.445846 0.277415 1"/>
    <geom name="box_129" size="0.13 0.11 0.09" pos="0.269586 15.6527 0.21" type="box" contype="0" conaffinity="0" rgba="0.122394 0.254988 0.795562 1"/>
    <geom name="box_130" size="0.13 0.11 0.09" pos="0.262468 16.1052 0.21" type="box" contype="0" conaffinity="0" rgba="0.124531 0.25944 0.809452 1"/>
    <geom name="box_131" size="0.431997 0.17 0.018" pos="0.26 15.8647 0.44" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.614277 0.445846 0.277415 1"/>
    <geom name="box_132" size="0.431997 0.17 0.018" pos="0.26 15.8647 0.82" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.614277 0.445846 0.277415 1"/>
    <geom name="box_133" size="0.13 0.11 0.09" pos="0.265629 15.9597 0.928" type="box" contype="0" conaffinity="0" rgba="0.126334 0.263197 0.821173 1"/>
    <geom name="box_134" size="0.13 0.11 0.09" pos="0.261968 15.7013 0.928" type="box" contype="0" conaffinity="0" rgba="0.114255 0.238031 0.742658 1"/>
    <geom name="box_135" size="0.18 0.18 0.2" pos="8.85482 16.5118 0.2" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.51765 0.51765 0.538356 1"/>
    <geom name="box_136" size="0.18 0.18 0.2" pos="5.61319 19.0304 0.2" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.475625 0.475625 0.49465 1"/>
    <geom name="box_137" size="0.018 0.17 0.99" pos="19.1247 8.27077 0.99" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.640871 0.465148 0.289425 1"/>
    <geom name="box_138" size="0.018 0.17 0.99" pos="18.2461 8.27077 0.99" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.640871 0.465148 0.289425 1"/>
    <geom name="box_139" size="0.421304 0.005 0.99" pos="18.6854 8.43577 0.99" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.611171 0.443592 0.276013 1"/>
    <geom name="box_140" size="0.421304 0.17 0.018" pos="18.6854 8.27077 1.962" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.640871 0.465148 0.289425 1"/>
    <geom name="box_141" size="0.421304 0.17 0.06" pos="18.6854 8.27077 0.06" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.640871 0.465148 0.289425 1"/>
    <geom name="box_142" size="0.421304 0.17 0.018" pos="18.6854 8.27077 0.44" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.640871 0.465148 0.289425 1"/>
    <geom name="box_143" size="0.0124145 0.142624 0.0863899" pos="18.9253 8.25339 0.54439" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.733192 0.117311 0.097759 1"/>
    <geom name="box_144" size="0.0199567 0.104074 0.114889" pos="18.7444 8.21484 0.572889" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.139037 0.139037 0.139037 1"/>
    <geom name="box_145" size="0.0190079 0.116873 0.126139" pos="18.3446 8.22764 0.584139" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.741188 0.11859 0.0988251 1"/>
    <geom name="box_146" size="0.0229363 0.152164 0.103124" pos="18.3007 8.26293 0.561124" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.0933686 0.186737 0.560212 1"/>
    <geom name="box_147" size="0.421304 0.17 0.018" pos="18.6854 8.27077 0.82" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.640871 0.465148 0.289425 1"/>
    <geom name="box_148" size="0.0158771 0.15843 0.126431" pos="19.0808 8.2692 0.964431" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.872837 0.77015 0.205373 1"/>
    <geom name="box_149" size="0.0220428 0.0984706 0.12119" pos="18.9854 8.20924 0.95919" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.189394 0.520833 0.662878 1"/>
    <geom name="box_150" size="0.0243361 0.116295 0.12391" pos="18.937 8.22706 0.96191" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.744828 0.119172 0.0993104 1"/>
    <geom name="box_151" size="0.0164865 0.152024 0.136994" pos="18.8942 8.26279 0.974994" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.873623 0.873623 0.825089 1"/>
    <geom name="box_152" size="0.0261788 0.15704 0.118289" pos="18.7621 8.26781 0.956289" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.78729 0.125966 0.104972 1"/>
    <geom name="box_153" size="0.0230168 0.0968979 0.101387" pos="18.3912 8.20766 0.939387" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.899663 0.899663 0.849682 1"/>
    <geom name="box_154" size="0.0233834 0.106969 0.139963" pos="18.3428 8.21773 0.977963" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.103615 0.20723 0.621689 1"/>
    <geom name="box_155" size="0.024407 0.157969 0.118961" pos="18.2931 8.26873 0.956961" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.522613 0.209045 0.470352 1"/>
    <geom name="box_156" size="0.421304 0.17 0.018" pos="18.6854 8.27077 1.2" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.640871 0.465148 0.289425 1"/>
    <geom name="box_157" size="0.0204631 0.124251 0.104465" pos="19.0763 8.23502 1.32247" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.841523 0.445512 0.148504 1"/>
    <geom name="box_158" size="0.01472 0.146992 0.138649" pos="19.0391 8.25776 1.35665" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.880781 0.466296 0.155432 1"/>
    <geom name="box_159" size="0.0265568 0.113201 0.109469" pos="18.9382 8.22397 1.32747" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.15627 0.46881 0.20836 1"/>
    <geom name="box_160" size="0.024266 0.142275 0.108919" pos="18.6049 8.25304 1.32692" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.492698 0.197079 0.443428 1"/>
    <geom name="box_161" size="0.0273536 0.106336 0.08007" pos="18.5513 8.2171 1.29807" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.194815 0.535743 0.681854 1"/>
    <geom name="box_162" size="0.0121148 0.14604 0.143765" pos="18.5098 8.25681 1.36176" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.574391 0.313304 0.156652 1"/>
    <geom name="box_163" size="0.421304 0.17 0.018" pos="18.6854 8.27077 1.58" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.640871 0.465148 0.289425 1"/>
    <geom name="box_164" size="0.019041 0.137255 0.0776432" pos="19.0185 8.24802 1.67564" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.514917 0.205967 0.463425 1"/>
    <geom name="box_165" size="0.0156062 0.119866 0.0946002" pos="18.9818 8.23063 1.6926" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.123135 0.307837 0.769593 1"/>
    <geom name="box_166" size="0.012826 0.107509 0.0773055" pos="18.9514 8.21828 1.67531" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.867224 0.867224 0.819045 1"/>
    <geom name="box_167" size="0.026669 0.107663 0.0872113" pos="18.6874 8.21843 1.68521" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.147533 0.147533 0.147533 1"/>
    <geom name="box_168" size="0.0281313 0.148304 0.122373" pos="18.5734 8.25907 1.72037" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.0925191 0.185038 0.555115 1"/>
    <geom name="box_169" size="0.0226382 0.125763 0.139263" pos="18.4816 8.23653 1.73726" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.958895 0.958895 0.905623 1"/>
    <geom name="box_170" size="0.0283256 0.11851 0.130179" pos="18.4286 8.22928 1.72818" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.139683 0.419048 0.186244 1"/>
    <geom name="box_171" size="0.0197102 0.158909 0.126921" pos="18.3427 8.26967 1.72492" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.539593 0.215837 0.485634 1"/>
    <geom name="box_172" size="0.018 0.17 0.99" pos="10.634 3.01965 0.99" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.84467 0.84467 0.825899 1"/>
    <geom name="box_173" size="0.018 0.17 0.99" pos="10.634 2.10676 0.99" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.84467 0.84467 0.825899 1"/>
    <geom name="box_174" size="0.438444 0.005 0.99" pos="10.469 2.56321 0.99" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.815972 0.815972 0.79784 1"/>
    <geom name="box_175" size="0.438444 0.17 0.018" pos="10.634 2.56321 1.962" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.84467 0.84467 0.825899 1"/>
    <geom name="box_176" size="0.438444 0.17 0.06" pos="10.634 2.56321 0.06" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.84467 0.84467 0.825899 1"/>
    <geom name="box_177" size="0.0275453 0.145034 0.111842" pos="10.6489 2.96411 0.231842" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.881025 0.466425 0.155475 1"/>
    <geom name="box_178" size="0.026315 0.123835 0.0960197" pos="10.6701 2.90825 0.21602" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.119337 0.298342 0.745856 1"/>
    <geom name="box_179" size="0.022601 0.120828 0.0955214" pos="10.6731 2.81859 0.215521" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.558636 0.304711 0.152355 1"/>
    <geom name="box_180" size="0.0128089 0.141126 0.0826311" pos="10.6528 2.68704 0.202631" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.142332 0.426997 0.189777 1"/>
    <geom name="box_181" size="0.0134456 0.10387 0.0834038" pos="10.6901 2.39458 0.203404" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.161592 0.484776 0.215456 1"/>
    <geom name="box_182" size="0.0173042 0.140705 0.137387" pos="10.6533 2.36183 0.257387" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.801989 0.128318 0.106932 1"/>
    <geom name="box_183" size="0.0185139 0.109355 0.0960358" pos="10.6846 2.32401 0.216036" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.144502 0.433506 0.192669 1"/>
    <geom name="box_184" size="0.0263814 0.124374 0.102531" pos="10.6696 2.22368 0.222531" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.898097 0.475463 0.158488 1"/>
    <geom name="box_185" size="0.438444 0.17 0.018" pos="10.634 2.56321 0.44" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.84467 0.84467 0.825899 1"/>
    <geom name="box_186" size="0.0180134 0.137986 0.139024" pos="10.656 2.97364 0.597024" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.126473 0.316181 0.790454 1"/>
    <geom name="box_187" size="0.0181609 0.158657 0.123321" pos="10.6353 2.93546 0.581321" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.930863 0.930863 0.879149 1"/>
    <geom name="box_188" size="0.0184534 0.154731 0.107393" pos="10.6392 2.35898 0.565394" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.116291 0.290727 0.726817 1"/>
    <geom name="box_189" size="0.0209935 0.111463 0.105485" pos="10.6825 2.31754 0.563485" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.16168 0.485039 0.215573 1"/>
    <geom name="box_190" size="0.0289204 0.111418 0.124895" pos="10.6825 2.26562 0.582895" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.202688 0.557392 0.709408 1"/>
    <geom name="box_191" size="0.0287036 0.128797 0.0786526" pos="10.6652 2.206 0.536653" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.145051 0.435154 0.193402 1"/>
    <geom name="box_192" size="0.438444 0.17 0.018" pos="10.634 2.56321 0.82" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.84467 0.84467 0.825899 1"/>
    <geom name="box_193" size="0.438444 0.17 0.018" pos="10.634 2.56321 1.2" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.84467 0.84467 0.825899 1"/>
    <geom name="box_194" size="0.014405 0.147882 0.0947356" pos="10.6461 2.97725 1.31274" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.501731 0.200692 0.451558 1"/>
    <geom name="box_195" size="0.0216689 0.128585 0.0877984" pos="10.6654 2.66812 1.3058" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.882454 0.882454 0.833429 1"/>
    <geom name="box_196" size="0.0288033 0.142077 0.127744" pos="10.6519 2.61565 1.34574" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.100649 0.201297 0.603892 1"/>
    <geom name="box_197" size="0.0208802 0.156018 0.103382" pos="10.6379 2.56397 1.32138" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.101952 0.203905 0.611715 1"/>
    <geom name="box_198" size="0.0276156 0.143033 0.0927167" pos="10.6509 2.51347 1.31072" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.141899 0.425698 0.189199 1"/>
    <geom name="box_199" size="0.0294053 0.122391 0.0969175" pos="10.6716 2.4007 1.31492" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.146679 0.440038 0.195573 1"/>
    <geom name="box_200" size="0.0177001 0.106968 0.0845425" pos="10.687 2.25126 1.30254" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.157752 0.157752 0.157752 1"/>
    <geom name="box_201" size="0.023825 0.10616 0.138955" pos="10.6878 2.15327 1.35696" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.531543 0.212617 0.478389 1"/>
    <geom name="box_202" size="0.438444 0.17 0.018" pos="10.634 2.56321 1.58" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.84467 0.84467 0.825899 1"/>
    <geom name="box_203" size="0.0218613 0.14276 0.0862216" pos="10.6512 2.96979 1.68422" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.525394 0.286579 0.143289 1"/>
    <geom name="box_204" size="0.0123873 0.154121 0.0987257" pos="10.6398 2.93354 1.69673" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.161273 0.161273 0.161273 1"/>
    <geom name="box_205" size="0.0270077 0.126462 0.104352" pos="10.6675 2.89215 1.70235" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.212002 0.583004 0.742005 1"/>
    <geom name="box_206" size="0.0200841 0.146167 0.138859" pos="10.6478 2.54326 1.73686" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.900645 0.900645 0.850609 1"/>
    <geom name="box_207" size="0.0152052 0.149552 0.138416" pos="10.6444 2.50597 1.73642" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.150207 0.45062 0.200275 1"/>
    <geom name="box_208" size="0.0196903 0.119507 0.135027" pos="10.6744 2.46907 1.73303" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.187419 0.515401 0.655965 1"/>
    <geom name="box_209" size="0.0131844 0.099414 0.118984" pos="10.6945 2.4342 1.71698" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.139729 0.139729 0.139729 1"/>
    <geom name="box_210" size="0.0287602 0.136263 0.107967" pos="10.6577 2.39025 1.70597" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.808043 0.712979 0.190128 1"/>
    <geom name="box_211" size="0.0158113 0.154791 0.121504" pos="10.6392 2.34368 1.7195" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.479865 0.191946 0.431878 1"/>
    <geom name="box_212" size="0.0267673 0.121596 0.117189" pos="10.6724 2.15773 1.71519" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.894723 0.789461 0.210523 1"/>
    <geom name="box_213" size="0.018 0.17 0.99" pos="19.74 5.08146 0.99" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.445078 0.296719 0.178031 1"/>
    <geom name="box_214" size="0.018 0.17 0.99" pos="19.74 6.05935 0.99" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.445078 0.296719 0.178031 1"/>
    <geom name="box_215" size="0.470943 0.005 0.99" pos="19.905 5.5704 0.99" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.479193 0.319462 0.191677 1"/>
    <geom name="box_216" size="0.470943 0.17 0.018" pos="19.74 5.5704 1.962" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.445078 0.296719 0.178031 1"/>
    <geom name="box_217" size="0.470943 0.17 0.06" pos="19.74 5.5704 0.06" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.445078 0.296719 0.178031 1"/>
    <geom name="box_218" size="0.0267612 0.0966768 0.101541" pos="19.6767 5.13622 0.221541" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.10539 0.210779 0.632337 1"/>
    <geom name="box_219" size="0.0242424 0.11943 0.133844" pos="19.6994 5.55092 0.253844" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.773556 0.123769 0.103141 1"/>
    <geom name="box_220" size="0.470943 0.17 0.018" pos="19.74 5.5704 0.44" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.445078 0.296719 0.178031 1"/>
    <geom name="box_221" size="0.0273991 0.156807 0.105533" pos="19.7368 5.42204 0.563533" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.0926028 0.185206 0.555616 1"/>
    <geom name="box_222" size="0.0193356 0.138198 0.113203" pos="19.7182 5.47077 0.571203" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.539931 0.215972 0.485938 1"/>
    <geom name="box_223" size="0.0218368 0.158082 0.107407" pos="19.7381 5.51394 0.565407" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.19377 0.532868 0.678195 1"/>
    <geom name="box_224" size="0.0133224 0.106903 0.0961389" pos="19.6869 5.5511 0.554139" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.516459 0.206583 0.464813 1"/>
    <geom name="box_225" size="0.0261018 0.0983979 0.096789" pos="19.6784 5.91151 0.554789" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.808773 0.129404 0.107836 1"/>
    <geom name="box_226" size="0.470943 0.17 0.018" pos="19.74 5.5704 0.82" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.445078 0.296719 0.178031 1"/>
    <geom name="box_227" size="0.0161608 0.141365 0.107635" pos="19.7214 5.12562 0.945635" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.787314 0.416813 0.138938 1"/>
    <geom name="box_228" size="0.0209123 0.127033 0.0783581" pos="19.707 5.16469 0.916358" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.209355 0.575727 0.732744 1"/>
    <geom name="box_229" size="0.0155515 0.152151 0.110064" pos="19.7322 5.20316 0.948063" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12832 0.320801 0.802002 1"/>
    <geom name="box_230" size="0.0130909 0.143332 0.108454" pos="19.7233 5.26155 0.946454" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.836085 0.442633 0.147544 1"/>
    <geom name="box_231" size="0.0187342 0.155372 0.114111" pos="19.7354 5.63203 0.952111" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.124941 0.312353 0.780882 1"/>
    <geom name="box_232" size="0.0242227 0.139898 0.126739" pos="19.7199 5.67699 0.964739" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.783706 0.691505 0.184401 1"/>
    <geom name="box_233" size="0.0158209 0.09883 0.142138" pos="19.6788 5.80227 0.980138" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.868867 0.766647 0.204439 1"/>
    <geom name="box_234" size="0.0205006 0.137853 0.0812571" pos="19.7179 5.84059 0.919257" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.811071 0.715651 0.19084 1"/>
    <geom name="box_235" size="0.0191971 0.149387 0.11633" pos="19.7294 5.88229 0.95433" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.786312 0.693805 0.185015 1"/>
    <geom name="box_236" size="0.0157574 0.130916 0.115505" pos="19.7109 5.9738 0.953505" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.140704 0.422112 0.187605 1"/>
    <geom name="box_237" size="0.470943 0.17 0.018" pos="19.74 5.5704 1.2" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.445078 0.296719 0.178031 1"/>
    <geom name="box_238" size="0.0222161 0.148964 0.0981933" pos="19.729 5.13168 1.31619" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.161892 0.485677 0.215857 1"/>
    <geom name="box_239" size="0.0142364 0.140129 0.0947109" pos="19.7201 5.21964 1.31271" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.138049 0.414147 0.184065 1"/>
    <geom name="box_240" size="0.0160234 0.103005 0.133044" pos="19.683 5.39256 1.35104" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.713474 0.114156 0.0951299 1"/>
    <geom name="box_241" size="0.0198005 0.155172 0.0832108" pos="19.7352 5.69137 1.30121" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.100129 0.200257 0.600771 1"/>
    <geom name="box_242" size="0.0127384 0.158597 0.125307" pos="19.7386 5.7259 1.34331" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.123712 0.30928 0.773201 1"/>
    <geom name="box_243" size="0.0234601 0.125188 0.0792135" pos="19.7052 5.7641 1.29721" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.155049 0.465146 0.206732 1"/>
    <geom name="box_244" size="0.470943 0.17 0.018" pos="19.74 5.5704 1.58" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.445078 0.296719 0.178031 1"/>
    <geom name="box_245" size="0.0271584 0.107874 0.120953" pos="19.6879 5.13662 1.71895" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.105819 0.211638 0.634915 1"/>
    <geom name="box_246" size="0.0161699 0.130198 0.119096" pos="19.7102 5.2546 1.7171" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.129259 0.323147 0.807868 1"/>
    <geom name="box_247" size="0.0279909 0.100221 0.127323" pos="19.6802 5.30076 1.72532" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.127649 0.319122 0.797804 1"/>
    <geom name="box_248" size="0.01695 0.108691 0.0881021" pos="19.6887 5.3477 1.6861" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.47904 0.191616 0.431136 1"/>
    <geom name="box_249" size="0.0236498 0.117118 0.128477" pos="19.6971 5.3903 1.72648" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.144464 0.433392 0.192619 1"/>
    <geom name="box_250" size="0.013775 0.129862 0.0780753" pos="19.7099 5.69014 1.67608" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.149753 0.149753 0.149753 1"/>
    <geom name="box_251" size="0.0261803 0.111854 0.143468" pos="19.6919 5.73209 1.74147" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.872213 0.46176 0.15392 1"/>
    <geom name="box_252" size="0.0149672 0.140838 0.125587" pos="19.7208 5.77524 1.72359" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.185465 0.510029 0.649128 1"/>
    <geom name="box_253" size="0.0299713 0.131815 0.140573" pos="19.7118 5.82218 1.73857" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.143196 0.429588 0.190928 1"/>
    <geom name="box_254" size="0.0245663 0.126538 0.0991677" pos="19.7065 5.87871 1.69717" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.894624 0.894624 0.844923 1"/>
    <geom name="box_255" size="0.0186911 0.131368 0.122219" pos="19.7114 5.92397 1.72022" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.871796 0.461539 0.153846 1"/>
    <geom name="box_256" size="0.0140924 0.106147 0.0829115" pos="19.6861 5.95876 1.68091" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.214531 0.589959 0.750857 1"/>
    <geom name="box_257" size="0.0203458 0.127194 0.137296" pos="19.7072 5.99519 1.7353" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.158991 0.158991 0.158991 1"/>
    <geom name="box_258" size="0.018 0.17 0.99" pos="19.74 2.14169 0.99" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.588685 0.406728 0.235474 1"/>
    <geom name="box_259" size="0.018 0.17 0.99" pos="19.74 3.27878 0.99" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.588685 0.406728 0.235474 1"/>
    <geom name="box_260" size="0.550545 0.005 0.99" pos="19.905 2.71024 0.99" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.606196 0.418826 0.242478 1"/>
    <geom name="box_261" size="0.550545 0.17 0.018" pos="19.74 2.71024 1.962" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.588685 0.406728 0.235474 1"/>
    <geom name="box_262" size="0.550545 0.17 0.06" pos="19.74 2.71024 0.06" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.588685 0.406728 0.235474 1"/>
    <geom name="box_263" size="0.0238827 0.096373 0.129717" pos="19.6764 2.19357 0.249717" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.524526 0.286105 0.143053 1"/>
    <geom name="box_264" size="0.028311 0.11218 0.136333" pos="19.6922 2.24777 0.256333" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.507238 0.276676 0.138338 1"/>
    <geom name="box_265" size="0.0260161 0.108504 0.121033" pos="19.6885 2.7711 0.241033" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.917149 0.48555 0.16185 1"/>
    <geom name="box_266" size="0.0230742 0.13482 0.118651" pos="19.7148 3.13848 0.238651" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.0931665 0.186333 0.558999 1"/>
    <geom name="box_267" size="0.018839 0.128378 0.0762122" pos="19.7084 3.18239 0.196212" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.913941 0.806418 0.215045 1"/>
    <geom name="box_268" size="0.0193085 0.120077 0.0927153" pos="19.7001 3.22254 0.212715" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.548062 0.298943 0.149471 1"/>
    <geom name="box_269" size="0.550545 0.17 0.018" pos="19.74 2.71024 0.44" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.588685 0.406728 0.235474 1"/>
    <geom name="box_270" size="0.0245866 0.141046 0.102926" pos="19.721 2.23243 0.560926" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.103598 0.207197 0.621591 1"/>
    <geom name="box_271" size="0.012716 0.141072 0.134828" pos="19.7211 2.58439 0.592828" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.144089 0.432267 0.192119 1"/>
    <geom name="box_272" size="0.026511 0.113188 0.0806658" pos="19.6932 2.62562 0.538666" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.695339 0.111254 0.0927119 1"/>
    <geom name="box_273" size="0.0137538 0.144362 0.0805306" pos="19.7244 2.70502 0.538531" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.818529 0.433339 0.144446 1"/>
    <geom name="box_274" size="0.0279881 0.145919 0.109537" pos="19.7259 2.82363 0.567537" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.145477 0.145477 0.145477 1"/>
    <geom name="box_275" size="0.0201871 0.101522 0.10528" pos="19.6815 3.16435 0.56328" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.789771 0.418114 0.139371 1"/>
    <geom name="box_276" size="0.0292723 0.0996276 0.121253" pos="19.6796 3.21581 0.579253" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.114399 0.285998 0.714994 1"/>
    <geom name="box_277" size="0.550545 0.17 0.018" pos="19.74 2.71024 0.82" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.588685 0.406728 0.235474 1"/>
    <geom name="box_278" size="0.013008 0.151918 0.106642" pos="19.7319 2.46564 0.944642" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.888627 0.784083 0.209089 1"/>
    <geom name="box_279" size="0.0263193 0.156937 0.135236" pos="19.7369 2.84999 0.973236" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.772332 0.123573 0.102978 1"/>
    <geom name="box_280" size="0.0144546 0.0966468 0.116423" pos="19.6766 3.22932 0.954423" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.199972 0.549924 0.699903 1"/>
    <geom name="box_281" size="0.550545 0.17 0.018" pos="19.74 2.71024 1.2" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.588685 0.406728 0.235474 1"/>
    <geom name="box_282" size="0.0265429 0.120511 0.112207" pos="19.7005 2.19623 1.33021" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.522613 0.209045 0.470352 1"/>
    <geom name="box_283" size="0.022103 0.147987 0.106646" pos="19.728 2.64271 1.32465" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.105265 0.21053 0.631589 1"/>
    <geom name="box_284" size="0.0252491 0.10438 0.120225" pos="19.6844 2.69207 1.33822" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.11683 0.292076 0.730189 1"/>
    <geom name="box_285" size="0.550545 0.17 0.018" pos="19.74 2.71024 1.58" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.588685 0.406728 0.235474 1"/>
    <geom name="box_286" size="0.0254562 0.1357 0.142147" pos="19.7157 2.19515 1.74015" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.519286 0.207714 0.467357 1"/>
    <geom name="box_287" size="0.0262897 0.14851 0.130718" pos="19.7285 2.24889 1.72872" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.905416 0.798896 0.213039 1"/>
    <geom name="box_288" size="0.0165086 0.136221 0.0800853" pos="19.7162 2.35739 1.67809" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.842854 0.842854 0.796028 1"/>
    <geom name="box_289" size="0.023842 0.127213 0.143936" pos="19.7072 2.75981 1.74194" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.153709 0.461127 0.204945 1"/>
    <geom name="box_290" size="0.0213378 0.129926 0.13732" pos="19.7099 2.84661 1.73532" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.206514 0.567913 0.722798 1"/>
    <geom name="box_291" size="0.0254772 0.101 0.0927325" pos="19.681 3.14125 1.69073" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.829416 0.439102 0.146367 1"/>
    <geom name="box_292" size="0.018 0.17 0.8" pos="13.5818 0.26 0.8" type="box" contype="0" conaffinity="0" rgba="0.449518 0.299679 0.179807 1"/>
    <geom name="box_293" size="0.018 0.17 0.8" pos="14.6802 0.26 0.8" type="box" contype="0" conaffinity="0" rgba="0.449518 0.299679 0.179807 1"/>
    <geom name="box_294" size="0.531214 0.005 0.8" pos="14.131 0.095 0.8" type="box" contype="0" conaffinity="0" rgba="0.468823 0.312549 0.187529 1"/>
    <geom name="box_295" size="0.531214 0.17 0.018" pos="14.131 0.26 1.582" type="box" contype="0" conaffinity="0" rgba="0.449518 0.299679 0.179807 1"/>
    <geom name="box_296" size="0.531214 0.17 0.06" pos="14.131 0.26 0.06" type="box" contype="0" conaffinity="0" rgba="0.449518 0.299679 0.179807 1"/>
    <geom name="box_297" size="0.0132221 0.145025 0.0843516" pos="13.623 0.274975 0.204352" type="box" contype="0" conaffinity="0" rgba="0.851203 0.751062 0.200283 1"/>
    <geom name="box_298" size="0.02123 0.101556 0.0931944" pos="13.6594 0.318444 0.213194" type="box" contype="0" conaffinity="0" rgba="0.869679 0.767364 0.20463 1"/>
    <geom name="box_299" size="0.0122395 0.141494 0.141476" pos="13.7233 0.278506 0.261476" type="box" contype="0" conaffinity="0" rgba="0.507858 0.203143 0.457072 1"/>
    <geom name="box_300" size="0.0127676 0.104146 0.117269" pos="13.7503 0.315854 0.237269" type="box" contype="0" conaffinity="0" rgba="0.793332 0.699998 0.186666 1"/>
    <geom name="box_301" size="0.0242141 0.124684 0.112602" pos="14.1651 0.295316 0.232602" type="box" contype="0" conaffinity="0" rgba="0.160858 0.482575 0.214478 1"/>
    <geom name="box_302" size="0.531214 0.17 0.018" pos="14.131 0.26 0.44" type="box" contype="0" conaffinity="0" rgba="0.449518 0.299679 0.179807 1"/>
    <geom name="box_303" size="0.02301 0.14861 0.10064" pos="13.6328 0.27139 0.55864" type="box" contype="0" conaffinity="0" rgba="0.783241 0.414657 0.138219 1"/>
    <geom name="box_304" size="0.0291761 0.145534 0.0828388" pos="13.687 0.274466 0.540839" type="box" contype="0" conaffinity="0" rgba="0.121059 0.302647 0.756618 1"/>
    <geom name="box_305" size="0.0177806 0.132721 0.093138" pos="13.8726 0.287279 0.551138" type="box" contype="0" conaffinity="0" rgba="0.757287 0.121166 0.100972 1"/>
    <geom name="box_306" size="0.0277912 0.126871 0.114689" pos="13.9497 0.293129 0.572689" type="box" contype="0" conaffinity="0" rgba="0.155211 0.465634 0.206948 1"/>
    <geom name="box_307" size="0.0181153 0.136953 0.140384" pos="13.9976 0.283047 0.598384" type="box" contype="0" conaffinity="0" rgba="0.101412 0.202825 0.608474 1"/>
    <geom name="box_308" size="0.0214947 0.147584 0.117021" pos="14.0392 0.272416 0.575021" type="box" contype="0" conaffinity="0" rgba="0.724356 0.115897 0.0965808 1"/>
    <geom name="box_309" size="0.0293789 0.109635 0.122898" pos="14.4684 0.310365 0.580898" type="box" contype="0" conaffinity="0" rgba="0.158151 0.158151 0.158151 1"/>
    <geom name="box_310" size="0.531214 0.17 0.018" pos="14.131 0.26 0.82" type="box" contype="0" conaffinity="0" rgba="0.449518 0.299679 0.179807 1"/>
    <geom name="box_311" size="0.0177564 0.147521 0.090729" pos="14.4037 0.272479 0.928729" type="box" contype="0" conaffinity="0" rgba="0.886259 0.781993 0.208532 1"/>
    <geom name="box_312" size="0.0194743 0.111748 0.124779" pos="14.5914 0.308252 0.962779" type="box" contype="0" conaffinity="0" rgba="0.153306 0.153306 0.153306 1"/>
    <geom name="box_313" size="0.0155562 0.130224 0.0789206" pos="14.6285 0.289776 0.916921" type="box" contype="0" conaffinity="0" rgba="0.848781 0.848781 0.801627 1"/>
    <geom name="box_314" size="0.531214 0.17 0.018" pos="14.131 0.26 1.2" type="box" contype="0" conaffinity="0" rgba="0.449518 0.299679 0.179807 1"/>
    <geom name="box_315" size="0.0181759 0.131164 0.114372" pos="13.6279 0.288836 1.33237" type="box" contype="0" conaffinity="0" rgba="0.209016 0.574793 0.731555 1"/>
    <geom name="box_316" size="0.0127501 0.106166 0.107175" pos="13.8752 0.313834 1.32518" type="box" contype="0" conaffinity="0" rgba="0.198735 0.546522 0.695574 1"/>
    <geom name="box_317" size="0.0245301 0.148565 0.0854204" pos="13.9145 0.271435 1.30342" type="box" contype="0" conaffinity="0" rgba="0.903171 0.796915 0.212511 1"/>
    <geom name="box_318" size="0.0280774 0.123713 0.129728" pos="14.5411 0.296287 1.34773" type="box" contype="0" conaffinity="0" rgba="0.157962 0.157962 0.157962 1"/>
    <geom name="box_319" size="1.00959 0.514798 0.02" pos="13.3911 2.84845 0.72" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.958111 0.958111 0.937283 1"/>
    <geom name="box_320" size="0.03 0.03 0.35" pos="13.8459 1.89885 0.35" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_321" size="0.03 0.03 0.35" pos="12.9363 1.89885 0.35" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_322" size="0.03 0.03 0.35" pos="13.8459 3.79804 0.35" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_323" size="0.03 0.03 0.35" pos="12.9363 3.79804 0.35" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_324" size="0.23 0.22 0.04" pos="14.1559 2.84845 0.46" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.124935 0.26028 0.812075 1"/>
    <geom name="box_325" size="0.22 0.03 0.22" pos="14.3559 2.84845 0.75" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.124935 0.26028 0.812075 1"/>
    <geom name="box_326" size="0.23 0.22 0.04" pos="12.6263 2.84845 0.46" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.114213 0.237943 0.742383 1"/>
    <geom name="box_327" size="0.22 0.03 0.22" pos="12.4263 2.84845 0.75" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.114213 0.237943 0.742383 1"/>
    <geom name="box_328" size="1.10702 0.637009 0.02" pos="17.4351 2.46584 0.72" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.582086 0.59267 0.613836 1"/>
    <geom name="box_329" size="0.03 0.03 0.35" pos="18.0121 1.41882 0.35" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_330" size="0.03 0.03 0.35" pos="16.8581 1.41882 0.35" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_331" size="0.03 0.03 0.35" pos="18.0121 3.51286 0.35" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_332" size="0.03 0.03 0.35" pos="16.8581 3.51286 0.35" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_333" size="0.23 0.22 0.04" pos="18.3221 2.46584 0.46" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.473226 0.473226 0.504774 1"/>
    <geom name="box_334" size="0.22 0.03 0.22" pos="18.5221 2.46584 0.75" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.473226 0.473226 0.504774 1"/>
    <geom name="box_335" size="0.23 0.22 0.04" pos="16.5481 2.46584 0.46" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.111396 0.232075 0.724074 1"/>
    <geom name="box_336" size="0.22 0.03 0.22" pos="16.3481 2.46584 0.75" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.111396 0.232075 0.724074 1"/>
    <geom name="box_337" size="0.22 0.07 0.012" pos="17.4791 2.69314 0.752" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_338" size="0.22 0.07 0.012" pos="17.0786 3.04163 0.752" type="box" contype="0" conaffinity="0" rgba="0.85 0.85 0.85 1"/>
    <geom name="box_339" size="0.413858 0.230467 0.470557" pos="10.6944 5.26198 0.470557" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.566547 0.566547 0.585432 1"/>
    <geom name="box_340" size="0.393858 0.005 0.220279" pos="10.9299 5.26198 0.235279" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.580169 0.580169 0.599508 1"/>
    <geom name="box_341" size="0.06 0.008 0.01" pos="10.9399 5.26198 0.235279" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_342" size="0.393858 0.005 0.220279" pos="10.9299 5.26198 0.705836" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.607685 0.607685 0.627942 1"/>
    <geom name="box_343" size="0.06 0.008 0.01" pos="10.9399 5.26198 0.705836" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_344" size="0.12 0.09 0.0153229" pos="10.7204 5.03378 0.956437" quat="0.991378 0 0 0.131034" type="box" contype="0" conaffinity="0" rgba="0.855496 0.452909 0.15097 1"/>
    <geom name="box_345" size="0.12 0.09 0.0242341" pos="10.7204 5.03378 0.995994" quat="0.999978 0 0 -0.00667212" type="box" contype="0" conaffinity="0" rgba="0.158099 0.158099 0.158099 1"/>
    <geom name="box_346" size="0.12 0.09 0.0214863" pos="10.7204 5.03378 1.04171" quat="0.999634 0 0 -0.0270498" type="box" contype="0" conaffinity="0" rgba="0.820935 0.434613 0.144871 1"/>
    <geom name="box_347" size="0.12 0.09 0.0196197" pos="10.7204 5.03378 1.08282" quat="0.999942 0 0 -0.0107618" type="box" contype="0" conaffinity="0" rgba="0.568559 0.310123 0.155062 1"/>
    <geom name="box_348" size="0.23904 0.275366 0.216936" pos="13.7159 7.96527 0.216936" quat="-0.0559466 0 0 0.998434" type="box" contype="0" conaffinity="0" rgba="0.706825 0.540513 0.343018 1"/>
    <geom name="box_349" size="0.215136 0.03 0.003" pos="13.7159 7.96527 0.435872" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_350" size="0.231492 0.205657 0.243335" pos="13.7454 7.99214 0.681207" quat="0.0132691 0 0 0.999912" type="box" contype="0" conaffinity="0" rgba="0.627424 0.479795 0.304485 1"/>
    <geom name="box_351" size="0.208343 0.03 0.003" pos="13.7454 7.99214 0.926542" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_352" size="0.20314 0.251326 0.120428" pos="15.4533 5.76703 0.120428" quat="-0.689929 0 0 0.723877" type="box" contype="0" conaffinity="0" rgba="0.63621 0.486513 0.308749 1"/>
    <geom name="box_353" size="0.182826 0.03 0.003" pos="15.4533 5.76703 0.242855" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_354" size="0.18 0.18 0.2" pos="14.1097 6.27991 0.2" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.518786 0.518786 0.539538 1"/>
    <geom name="box_355" size="0.759892 0.407382 0.015" pos="18.7298 15.1246 0.725" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.184237 0.294779 0.571133 1"/>
    <geom name="box_356" size="0.025 0.025 0.355" pos="19.4497 15.4919 0.355" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_357" size="0.025 0.025 0.355" pos="19.4497 14.7572 0.355" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_358" size="0.025 0.025 0.355" pos="18.0099 15.4919 0.355" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_359" size="0.025 0.025 0.355" pos="18.0099 14.7572 0.355" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_360" size="0.689892 0.01 0.25" pos="18.7298 14.7472 0.45" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.179888 0.28782 0.557651 1"/>
    <geom name="box_361" size="0.2 0.347382 0.3" pos="19.2397 15.1246 0.33" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.565652 0.565652 0.584507 1"/>
    <geom name="box_362" size="0.23 0.22 0.04" pos="18.7062 15.6819 0.46" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.489978 0.0979957 0.0979957 1"/>
    <geom name="box_363" size="0.22 0.03 0.22" pos="18.7062 15.8819 0.75" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.489978 0.0979957 0.0979957 1"/>
    <geom name="box_364" size="0.12 0.09 0.01" pos="19.1793 14.9583 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_365" size="0.02 0.02 0.1" pos="19.1793 14.9583 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_366" size="0.27 0.02 0.17" pos="19.1793 14.9583 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_367" size="0.22 0.07 0.012" pos="18.5695 15.3967 0.752" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_368" size="0.642336 0.365527 0.015" pos="15.8442 12.7911 0.725" type="box" contype="0" conaffinity="0" rgba="0.551337 0.380924 0.220535 1"/>
    <geom name="box_369" size="0.025 0.025 0.355" pos="15.2418 12.4655 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_370" size="0.025 0.025 0.355" pos="15.2418 13.1166 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_371" size="0.025 0.025 0.355" pos="16.4465 12.4655 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_372" size="0.025 0.025 0.355" pos="16.4465 13.1166 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_373" size="0.572336 0.01 0.25" pos="15.8442 13.1266 0.45" type="box" contype="0" conaffinity="0" rgba="0.593166 0.409824 0.237266 1"/>
    <geom name="box_374" size="0.2 0.305527 0.3" pos="16.2365 12.7911 0.33" type="box" contype="0" conaffinity="0" rgba="0.632801 0.632801 0.653894 1"/>
    <geom name="box_375" size="0.23 0.22 0.04" pos="16.0271 12.2755 0.46" type="box" contype="0" conaffinity="0" rgba="0.127454 0.127454 0.138075 1"/>
    <geom name="box_376" size="0.22 0.03 0.22" pos="16.0271 12.0755 0.75" type="box" contype="0" conaffinity="0" rgba="0.127454 0.127454 0.138075 1"/>
    <geom name="box_377" size="0.12 0.09 0.01" pos="16.1735 12.9111 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_378" size="0.02 0.02 0.1" pos="16.1735 12.9111 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_379" size="0.27 0.02 0.17" pos="16.1735 12.9111 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_380" size="0.22 0.07 0.012" pos="15.7023 12.6278 0.752" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_381" size="0.746142 0.364874 0.015" pos="12.3601 10.7196 0.725" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.57154 0.581932 0.602715 1"/>
    <geom name="box_382" size="0.025 0.025 0.355" pos="12.0352 11.4258 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_383" size="0.025 0.025 0.355" pos="12.685 11.4258 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_384" size="0.025 0.025 0.355" pos="12.0352 10.0135 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_385" size="0.025 0.025 0.355" pos="12.685 10.0135 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_386" size="0.676142 0.01 0.25" pos="12.695 10.7196 0.45" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.604297 0.615284 0.637258 1"/>
    <geom name="box_387" size="0.2 0.304874 0.3" pos="12.3601 11.2158 0.33" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.562653 0.562653 0.581408 1"/>
    <geom name="box_388" size="0.23 0.22 0.04" pos="11.8452 10.8209 0.46" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.115114 0.115114 0.124706 1"/>
    <geom name="box_389" size="0.22 0.03 0.22" pos="11.6452 10.8209 0.75" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.115114 0.115114 0.124706 1"/>
    <geom name="box_390" size="0.12 0.09 0.01" pos="12.3338 10.3277 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_391" size="0.02 0.02 0.1" pos="12.3338 10.3277 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_392" size="0.27 0.02 0.17" pos="12.3338 10.3277 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_393" size="0.22 0.07 0.012" pos="12.3358 10.7004 0.752" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_394" size="0.698449 0.409077 0.015" pos="12.2391 18.071 0.725" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.519563 0.358971 0.207825 1"/>
    <geom name="box_395" size="0.025 0.025 0.355" pos="12.6082 17.4126 0.355" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_396" size="0.025 0.025 0.355" pos="11.8701 17.4126 0.355" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_397" size="0.025 0.025 0.355" pos="12.6082 18.7295 0.355" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_398" size="0.025 0.025 0.355" pos="11.8701 18.7295 0.355" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_399" size="0.628449 0.01 0.25" pos="11.8601 18.071 0.45" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.486441 0.336087 0.194576 1"/>
    <geom name="box_400" size="0.2 0.349077 0.3" pos="12.2391 17.6226 0.33" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.629992 0.629992 0.650991 1"/>
    <geom name="box_401" size="0.23 0.22 0.04" pos="12.7982 18.0736 0.46" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.122268 0.122268 0.132457 1"/>
    <geom name="box_402" size="0.22 0.03 0.22" pos="12.9982 18.0736 0.75" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.122268 0.122268 0.132457 1"/>
    <geom name="box_403" size="0.12 0.09 0.01" pos="12.3218 17.806 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_404" size="0.02 0.02 0.1" pos="12.3218 17.806 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_405" size="0.27 0.02 0.17" pos="12.3218 17.806 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_406" size="0.22 0.07 0.012" pos="12.1416 18.0304 0.752" type="box" contype="0" conaffinity="0" rgba="0.85 0.85 0.85 1"/>
    <geom name="box_407" size="0.12 0.09 0.0252929" pos="12.0665 18.3296 0.765293" quat="0.995533 0 0 0.094411" type="box" contype="0" conaffinity="0" rgba="0.122686 0.306715 0.766788 1"/>
    <geom name="box_408" size="0.12 0.09 0.0274269" pos="12.0665 18.3296 0.818013" quat="0.996921 0 0 0.0784085" type="box" contype="0" conaffinity="0" rgba="0.106335 0.212669 0.638008 1"/>
    <geom name="box_409" size="0.12 0.09 0.0246742" pos="12.0665 18.3296 0.870114" quat="0.989604 0 0 -0.143818" type="box" contype="0" conaffinity="0" rgba="0.104714 0.209428 0.628285 1"/>
    <geom name="box_410" size="0.12 0.09 0.0206591" pos="12.0665 18.3296 0.915447" quat="0.997232 0 0 -0.0743584" type="box" contype="0" conaffinity="0" rgba="0.784187 0.415158 0.138386 1"/>
    <geom name="box_411" size="0.661455 0.400687 0.015" pos="16.0651 15.5064 0.725" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.195267 0.312427 0.605328 1"/>
    <geom name="box_412" size="0.025 0.025 0.355" pos="15.7045 16.1278 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_413" size="0.025 0.025 0.355" pos="16.4258 16.1278 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_414" size="0.025 0.025 0.355" pos="15.7045 14.8849 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_415" size="0.025 0.025 0.355" pos="16.4258 14.8849 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_416" size="0.591455 0.01 0.25" pos="16.4358 15.5064 0.45" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.20686 0.330975 0.641265 1"/>
    <geom name="box_417" size="0.2 0.340687 0.3" pos="16.0651 15.9178 0.33" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.588787 0.588787 0.608414 1"/>
    <geom name="box_418" size="0.23 0.22 0.04" pos="15.5145 15.5587 0.46" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.125418 0.261288 0.815218 1"/>
    <geom name="box_419" size="0.22 0.03 0.22" pos="15.3145 15.5587 0.75" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.125418 0.261288 0.815218 1"/>
    <geom name="box_420" size="0.12 0.09 0.01" pos="16.1039 15.7929 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_421" size="0.02 0.02 0.1" pos="16.1039 15.7929 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_422" size="0.27 0.02 0.17" pos="16.1039 15.7929 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_423" size="0.22 0.07 0.012" pos="15.9757 15.211 0.752" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_424" size="0.653808 0.363759 0.015" pos="15.9146 18.4826 0.725" type="box" contype="0" conaffinity="0" rgba="0.194644 0.311431 0.603397 1"/>
    <geom name="box_425" size="0.025 0.025 0.355" pos="15.3008 18.1589 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_426" size="0.025 0.025 0.355" pos="15.3008 18.8064 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_427" size="0.025 0.025 0.355" pos="16.5285 18.1589 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_428" size="0.025 0.025 0.355" pos="16.5285 18.8064 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_429" size="0.583808 0.01 0.25" pos="15.9146 18.8164 0.45" type="box" contype="0" conaffinity="0" rgba="0.202641 0.324226 0.628188 1"/>
    <geom name="box_430" size="0.2 0.303759 0.3" pos="16.3185 18.4826 0.33" type="box" contype="0" conaffinity="0" rgba="0.555572 0.555572 0.574091 1"/>
    <geom name="box_431" size="0.23 0.22 0.04" pos="15.9784 17.9689 0.46" type="box" contype="0" conaffinity="0" rgba="0.458302 0.458302 0.488856 1"/>
    <geom name="box_432" size="0.22 0.03 0.22" pos="15.9784 17.7689 0.75" type="box" contype="0" conaffinity="0" rgba="0.458302 0.458302 0.488856 1"/>
    <geom name="box_433" size="0.12 0.09 0.01" pos="15.6412 18.311 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_434" size="0.02 0.02 0.1" pos="15.6412 18.311 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_435" size="0.27 0.02 0.17" pos="15.6412 18.311 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_436" size="0.22 0.07 0.012" pos="15.6788 18.708 0.752" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_437" size="0.12 0.09 0.0164967" pos="16.1172 18.3601 0.756497" quat="0.98903 0 0 -0.147714" type="box" contype="0" conaffinity="0" rgba="0.693249 0.11092 0.0924332 1"/>
    <geom name="box_438" size="0.12 0.09 0.0214862" pos="16.1172 18.3601 0.79448" quat="0.999757 0 0 -0.0220471" type="box" contype="0" conaffinity="0" rgba="0.474314 0.189726 0.426883 1"/>
    <geom name="box_439" size="0.374458 0.271973 0.40081" pos="18.9562 8.89274 0.40081" type="box" contype="0" conaffinity="0" rgba="0.809016 0.809016 0.780462 1"/>
    <geom name="box_440" size="0.354458 0.005 0.185405" pos="18.9562 9.16971 0.200405" type="box" contype="0" conaffinity="0" rgba="0.808903 0.808903 0.780353 1"/>
    <geom name="box_441" size="0.06 0.008 0.01" pos="18.9562 9.17971 0.200405" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_442" size="0.354458 0.005 0.185405" pos="18.9562 9.16971 0.601214" type="box" contype="0" conaffinity="0" rgba="0.797847 0.797847 0.769688 1"/>
    <geom name="box_443" size="0.06 0.008 0.01" pos="18.9562 9.17971 0.601214" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_444" size="0.13 0.11 0.09" pos="18.7449 8.81401 0.891619" type="box" contype="0" conaffinity="0" rgba="0.117075 0.243905 0.760985 1"/>
    <geom name="box_445" size="0.325035 0.227538 0.416234" pos="19.6825 19.1376 0.416234" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.827336 0.827336 0.798136 1"/>
    <geom name="box_446" size="0.305035 0.005 0.123745" pos="19.4499 19.1376 0.138745" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.872953 0.872953 0.842143 1"/>
    <geom name="box_447" size="0.06 0.008 0.01" pos="19.4399 19.1376 0.138745" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_448" size="0.305035 0.005 0.123745" pos="19.4499 19.1376 0.416234" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8295 0.8295 0.800224 1"/>
    <geom name="box_449" size="0.06 0.008 0.01" pos="19.4399 19.1376 0.416234" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_450" size="0.305035 0.005 0.123745" pos="19.4499 19.1376 0.693724" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.880368 0.880368 0.849296 1"/>
    <geom name="box_451" size="0.06 0.008 0.01" pos="19.4399 19.1376 0.693724" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_452" size="0.16 0.16 0.2" pos="17.9933 13.3663 0.2" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.1141 0.237708 0.741648 1"/>
    <geom name="box_453" size="0.17 0.17 0.012" pos="17.9933 13.3663 0.41" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.105811 0.19046 0.634868 1"/>
    <geom name="box_454" size="0.280112 0.212055 0.202608" pos="12.44 16.0676 0.202608" quat="0.999446 0 0 0.0332797" type="box" contype="0" conaffinity="0" rgba="0.656809 0.502265 0.318745 1"/>
    <geom name="box_455" size="0.252101 0.03 0.003" pos="12.44 16.0676 0.407216" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_456" size="0.260282 0.181249 0.171411" pos="12.4458 16.1098 0.580627" quat="0.999957 0 0 -0.00925107" type="box" contype="0" conaffinity="0" rgba="0.701162 0.536183 0.34027 1"/>
    <geom name="box_457" size="0.234254 0.03 0.003" pos="12.4458 16.1098 0.754038" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_458" size="0.285852 0.245218 0.243203" pos="12.4079 16.0808 0.999241" quat="0.999983 0 0 -0.00583917" type="box" contype="0" conaffinity="0" rgba="0.628448 0.480578 0.304982 1"/>
    <geom name="box_459" size="0.257267 0.03 0.003" pos="12.4079 16.0808 1.24444" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="capsule_0" size="0.03 0.16" pos="7.34798 3.20418 0.24" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_1" size="0.03 0.16" pos="9.09328 3.20418 0.24" quat="-0.707107 0 0 -0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_2" size="0.03 0.16" pos="7.34798 2.46587 0.24" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_3" size="0.03 0.16" pos="9.09328 2.46587 0.24" quat="-0.707107 0 0 -0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_4" size="0.03 0.16" pos="7.34798 1.72755 0.24" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_5" size="0.03 0.16" pos="9.09328 1.72755 0.24" quat="-0.707107 0 0 -0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_6" size="0.04 0.02" pos="8.6689 2.46268 0.8" type="capsule" contype="0" conaffinity="0" rgba="0.143191 0.143191 0.143191 1"/>
    <geom name="capsule_7" size="0.02 0.2" pos="5.6596 7.97834 0.6" quat="0 0 0 1" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="capsule_8" size="0.02 0.2" pos="5.74385 1.38739 0.6" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="capsule_9" size="0.03 0.03" pos="0.214049 1.15367 0.34" type="capsule" contype="0" conaffinity="0" rgba="0.112872 0.235151 0.733671 1"/>
    <geom name="capsule_10" size="0.03 0.03" pos="0.328885 1.43667 1.058" type="capsule" contype="0" conaffinity="0" rgba="0.124593 0.259569 0.809854 1"/>
    <geom name="capsule_11" size="0.06 0.05" pos="4.25103 5.39946 0.55" type="capsule" contype="0" conaffinity="0" rgba="0.122255 0.254698 0.794658 1"/>
    <geom name="capsule_12" size="0.03 0.16" pos="4.6716 3.63552 0.24" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_13" size="0.04 0.02" pos="5.34791 3.32236 0.8" type="capsule" contype="0" conaffinity="0" rgba="0.525806 0.210322 0.473225 1"/>
    <geom name="capsule_14" size="0.03 0.03" pos="7.89523 11.59 1.058" type="capsule" contype="0" conaffinity="0" rgba="0.120347 0.250724 0.782258 1"/>
    <geom name="capsule_15" size="0.02 0.2" pos="8.85482 16.5118 0.6" quat="0 0 0 1" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="capsule_16" size="0.02 0.2" pos="6.95741 19.5005 0.6" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="capsule_17" size="0.02 0.2" pos="5.61319 19.0304 0.6" quat="0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="capsule_18" size="0.03 0.16" pos="14.1559 2.84845 0.24" quat="0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_19" size="0.03 0.16" pos="12.6263 2.84845 0.24" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_20" size="0.04 0.02" pos="13.6394 2.36155 0.8" type="capsule" contype="0" conaffinity="0" rgba="0.138177 0.138177 0.138177 1"/>
    <geom name="capsule_21" size="0.032 0.068" pos="13.6053 2.80765 0.84" type="capsule" contype="0" conaffinity="0" rgba="0.358936 0.184596 0.0512766 1"/>
    <geom name="capsule_22" size="0.013 0.035" pos="13.6053 2.80765 0.955" type="capsule" contype="0" conaffinity="0" rgba="0.358936 0.184596 0.0512766 1"/>
    <geom name="capsule_23" size="0.03 0.16" pos="18.3221 2.46584 0.24" quat="0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_24" size="0.03 0.16" pos="16.5481 2.46584 0.24" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_25" size="0.03 0.03" pos="17.1213 3.28565 0.96" type="capsule" contype="0" conaffinity="0" rgba="0.120443 0.250922 0.782878 1"/>
    <geom name="capsule_26" size="0.04 0.02" pos="10.7884 5.26977 1.00111" type="capsule" contype="0" conaffinity="0" rgba="0.105089 0.210179 0.630536 1"/>
    <geom name="capsule_27" size="0.015 0.75" pos="18.1386 5.43688 0.8" type="capsule" contype="0" conaffinity="0" rgba="0.127421 0.127421 0.138039 1"/>
    <geom name="capsule_28" size="0.02 0.2" pos="14.1097 6.27991 0.6" quat="0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="capsule_29" size="0.03 0.16" pos="18.7062 15.6819 0.24" quat="0 0 0 1" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_30" size="0.032 0.068" pos="18.8279 14.9921 0.84" type="capsule" contype="0" conaffinity="0" rgba="0.350086 0.180044 0.0500123 1"/>
    <geom name="capsule_31" size="0.013 0.035" pos="18.8279 14.9921 0.955" type="capsule" contype="0" conaffinity="0" rgba="0.350086 0.180044 0.0500123 1"/>
    <geom name="capsule_32" size="0.012 0.17" pos="18.5016 15.1646 0.94" type="capsule" contype="0" conaffinity="0" rgba="0.112531 0.112531 0.121908 1"/>
    <geom name="capsule_33" size="0.03 0.16" pos="16.0271 12.2755 0.24" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_34" size="0.032 0.068" pos="16.3297 12.5502 0.84" type="capsule" contype="0" conaffinity="0" rgba="0.333245 0.171383 0.0476065 1"/>
    <geom name="capsule_35" size="0.013 0.035" pos="16.3297 12.5502 0.955" type="capsule" contype="0" conaffinity="0" rgba="0.333245 0.171383 0.0476065 1"/>
    <geom name="capsule_36" size="0.03 0.16" pos="11.8452 10.8209 0.24" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_37" size="0.04 0.02" pos="12.258 11.3869 0.8" type="capsule" contype="0" conaffinity="0" rgba="0.583413 0.318225 0.159113 1"/>
    <geom name="capsule_38" size="0.03 0.16" pos="12.7982 18.0736 0.24" quat="0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_39" size="0.04 0.02" pos="12.3159 18.3566 0.8" type="capsule" contype="0" conaffinity="0" rgba="0.573054 0.312575 0.156287 1"/>
    <geom name="capsule_40" size="0.03 0.16" pos="15.5145 15.5587 0.24" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_41" size="0.04 0.02" pos="16.2255 16.0724 0.8" type="capsule" contype="0" conaffinity="0" rgba="0.768764 0.123002 0.102502 1"/>
    <geom name="capsule_42" size="0.032 0.068" pos="16.3029 14.9933 0.84" type="capsule" contype="0" conaffinity="0" rgba="0.32571 0.167508 0.04653 1"/>
    <geom name="capsule_43" size="0.013 0.035" pos="16.3029 14.9933 0.955" type="capsule" contype="0" conaffinity="0" rgba="0.32571 0.167508 0.04653 1"/>
    <geom name="capsule_44" size="0.03 0.16" pos="15.9784 17.9689 0.24" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_45" size="0.032 0.068" pos="19.6871 19.251 0.932469" type="capsule" contype="0" conaffinity="0" rgba="0.327674 0.168518 0.0468105 1"/>
    <geom name="capsule_46" size="0.013 0.035" pos="19.6871 19.251 1.04747" type="capsule" contype="0" conaffinity="0" rgba="0.327674 0.168518 0.0468105 1"/>
    <geom name="capsule_47" size="0.02 0.2" pos="13.3893 12.5869 0.6" quat="0 0 0 1" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="ellipsoid_0" size="0.26 0.26 0.035" pos="7.34798 3.20418 0.04" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_1" size="0.26 0.26 0.035" pos="9.09328 3.20418 0.04" quat="-0.707107 0 0 -0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_2" size="0.26 0.26 0.035" pos="7.34798 2.46587 0.04" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_3" size="0.26 0.26 0.035" pos="9.09328 2.46587 0.04" quat="-0.707107 0 0 -0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_4" size="0.26 0.26 0.035" pos="7.34798 1.72755 0.04" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_5" size="0.26 0.26 0.035" pos="9.09328 1.72755 0.04" quat="-0.707107 0 0 -0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_6" size="0.15 0.15 0.03" pos="5.6596 7.97834 0.38" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_7" size="0.11375 0.159675 0.129089" pos="5.70819 7.8564 1.0942" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.0970681 0.24267 0.145602 1"/>
    <geom name="ellipsoid_8" size="0.157705 0.145539 0.109564" pos="5.60124 7.8788 0.737534" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.118024 0.295059 0.098353 1"/>
    <geom name="ellipsoid_9" size="0.0957848 0.119484 0.112458" pos="5.52114 8.03451 0.805378" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.112678 0.281695 0.0938983 1"/>
    <geom name="ellipsoid_10" size="0.0842922 0.0956266 0.15569" pos="5.54191 8.08486 1.0136" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.174432 0.339173 0.135669 1"/>
    <geom name="ellipsoid_11" size="0.18 0.18 0.2" pos="5.74385 1.38739 0.2" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.483979 0.483979 0.503339 1"/>
    <geom name="ellipsoid_12" size="0.15 0.15 0.03" pos="5.74385 1.38739 0.38" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_13" size="0.137562 0.0993228 0.105542" pos="5.67369 1.32467 0.759672" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.0930207 0.232552 0.139531 1"/>
    <geom name="ellipsoid_14" size="0.0801116 0.144273 0.145436" pos="5.91274 1.33994 0.684912" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.120157 0.300393 0.100131 1"/>
    <geom name="ellipsoid_15" size="0.147728 0.102456 0.158864" pos="5.86266 1.37126 0.757701" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.186726 0.363078 0.145231 1"/>
    <geom name="ellipsoid_16" size="0.065 0.065 0.1" pos="0.214049 1.15367 0.22" type="ellipsoid" contype="0" conaffinity="0" rgba="0.112872 0.235151 0.733671 1"/>
    <geom name="ellipsoid_17" size="0.065 0.065 0.1" pos="0.328885 1.43667 0.938" type="ellipsoid" contype="0" conaffinity="0" rgba="0.124593 0.259569 0.809854 1"/>
    <geom name="ellipsoid_18" size="0.15 0.15 0.25" pos="4.25103 5.39946 0.25" type="ellipsoid" contype="0" conaffinity="0" rgba="0.115394 0.240405 0.750064 1"/>
    <geom name="ellipsoid_19" size="0.26 0.26 0.035" pos="4.6716 3.63552 0.04" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_20" size="0.03 0.05 0.015" pos="5.41144 3.04551 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_21" size="0.065 0.065 0.1" pos="7.89523 11.59 0.938" type="ellipsoid" contype="0" conaffinity="0" rgba="0.120347 0.250724 0.782258 1"/>
    <geom name="ellipsoid_22" size="0.15 0.15 0.03" pos="8.85482 16.5118 0.38" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_23" size="0.156638 0.159427 0.111741" pos="8.79434 16.645 0.912054" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.0971337 0.242834 0.1457 1"/>
    <geom name="ellipsoid_24" size="0.18 0.18 0.2" pos="6.95741 19.5005 0.2" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.943613 0.943613 0.922644 1"/>
    <geom name="ellipsoid_25" size="0.15 0.15 0.03" pos="6.95741 19.5005 0.38" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_26" size="0.154466 0.156559 0.0907239" pos="7.02036 19.4485 1.0084" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.184214 0.358195 0.143278 1"/>
    <geom name="ellipsoid_27" size="0.147488 0.0992022 0.128392" pos="7.03678 19.3985 0.664664" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.119006 0.297515 0.0991718 1"/>
    <geom name="ellipsoid_28" size="0.155945 0.143821 0.121381" pos="7.02678 19.5449 0.982286" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.105633 0.264083 0.15845 1"/>
    <geom name="ellipsoid_29" size="0.15 0.15 0.03" pos="5.61319 19.0304 0.38" quat="0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_30" size="0.140299 0.120897 0.118628" pos="5.75419 18.9903 0.76882" quat="0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.173104 0.336592 0.134637 1"/>
    <geom name="ellipsoid_31" size="0.0873848 0.148677 0.099993" pos="5.56142 19.1004 1.08196" quat="0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.167128 0.324971 0.129988 1"/>
    <geom name="ellipsoid_32" size="0.0924533 0.141539 0.0802564" pos="5.74848 19.0954 0.972849" quat="0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12462 0.311551 0.10385 1"/>
    <geom name="ellipsoid_33" size="0.110068 0.109272 0.0942729" pos="5.67674 19.1389 1.00836" quat="0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.112858 0.282146 0.0940486 1"/>
    <geom name="ellipsoid_34" size="0.26 0.26 0.035" pos="14.1559 2.84845 0.04" quat="0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_35" size="0.26 0.26 0.035" pos="12.6263 2.84845 0.04" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_36" size="0.26 0.26 0.035" pos="18.3221 2.46584 0.04" quat="0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_37" size="0.26 0.26 0.035" pos="16.5481 2.46584 0.04" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_38" size="0.03 0.05 0.015" pos="17.7791 2.69314 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_39" size="0.03 0.05 0.015" pos="17.3786 3.04163 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.85 0.85 0.85 1"/>
    <geom name="ellipsoid_40" size="0.065 0.065 0.1" pos="17.1213 3.28565 0.84" type="ellipsoid" contype="0" conaffinity="0" rgba="0.120443 0.250922 0.782878 1"/>
    <geom name="ellipsoid_41" size="0.18 0.18 0.025" pos="18.1386 5.43688 0.025" type="ellipsoid" contype="0" conaffinity="0" rgba="0.127421 0.127421 0.138039 1"/>
    <geom name="ellipsoid_42" size="0.2 0.2 0.14" pos="18.1386 5.43688 1.6" type="ellipsoid" contype="0" conaffinity="0" rgba="0.881818 0.835407 0.696172 1"/>
    <geom name="ellipsoid_43" size="0.15 0.15 0.03" pos="14.1097 6.27991 0.38" quat="0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_44" size="0.121503 0.156081 0.0885763" pos="14.0946 6.33579 0.94798" quat="0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.190388 0.370198 0.148079 1"/>
    <geom name="ellipsoid_45" size="0.0807363 0.0818474 0.0980372" pos="14.0024 6.30184 0.752987" quat="0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.106318 0.265794 0.159477 1"/>
    <geom name="ellipsoid_46" size="0.26 0.26 0.035" pos="18.7062 15.6819 0.04" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_47" size="0.03 0.05 0.015" pos="18.8695 15.3967 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_48" size="0.08 0.08 0.015" pos="18.5016 15.1646 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.112531 0.112531 0.121908 1"/>
    <geom name="ellipsoid_49" size="0.09 0.09 0.05" pos="18.5016 15.1646 1.14" type="ellipsoid" contype="0" conaffinity="0" rgba="0.112531 0.112531 0.121908 1"/>
    <geom name="ellipsoid_50" size="0.26 0.26 0.035" pos="16.0271 12.2755 0.04" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_51" size="0.03 0.05 0.015" pos="16.0023 12.6278 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_52" size="0.26 0.26 0.035" pos="11.8452 10.8209 0.04" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_53" size="0.03 0.05 0.015" pos="12.6358 10.7004 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_54" size="0.26 0.26 0.035" pos="12.7982 18.0736 0.04" quat="0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_55" size="0.03 0.05 0.015" pos="12.4416 18.0304 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.85 0.85 0.85 1"/>
    <geom name="ellipsoid_56" size="0.26 0.26 0.035" pos="15.5145 15.5587 0.04" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_57" size="0.03 0.05 0.015" pos="16.2757 15.211 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_58" size="0.26 0.26 0.035" pos="15.9784 17.9689 0.04" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_59" size="0.03 0.05 0.015" pos="15.9788 18.708 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_60" size="0.18 0.18 0.2" pos="13.3893 12.5869 0.2" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.5393 0.5393 0.560872 1"/>
    <geom name="ellipsoid_61" size="0.15 0.15 0.03" pos="13.3893 12.5869 0.38" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_62" size="0.148254 0.155003 0.0897354" pos="13.4731 12.5912 0.652313" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.17858 0.347238 0.138895 1"/>
    <geom name="ellipsoid_63" size="0.13034 0.102224 0.0860098" pos="13.4834 12.4719 0.898787" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.114563 0.286407 0.0954688 1"/>
    <light name="sun" pos="10 10 8" dir="-0.282216 -0.188144 -0.940721" type="directional"/>
    <body name="robot/robot">
      <joint name="robot/robot_x" type="slide" axis="1 0 0"/>
      <joint name="robot/robot_y" type="slide" axis="0 1 0"/>
      <joint name="robot/robot_yaw"/>
      <geom name="robot/robot_collision" size="0.3" pos="0 0 0.3" contype="2" group="3" rgba="0 0 0 0" mass="25"/>
      <geom name="robot/robot_chassis" size="0.25 0.19 0.11" pos="0 0 0.19" type="box" contype="0" conaffinity="0" rgba="0.75 0.1 0.1 1" mass="0.1"/>
      <geom name="robot/robot_wheel_l" size="0.11 0.04 0.11" pos="0.12 0.22 0.11" type="ellipsoid" contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1" mass="0.1"/>
      <geom name="robot/robot_wheel_r" size="0.11 0.04 0.11" pos="0.12 -0.22 0.11" type="ellipsoid" contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1" mass="0.1"/>
      <geom name="robot/robot_mast" size="0.025 0.3" pos="0 0 0.55" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.3 0.3 1" mass="0.1"/>
      <geom name="robot/robot_camera" size="0.04 0.09 0.02" pos="0.02 0 0.9" type="box" contype="0" conaffinity="0" rgba="0.2 0.2 0.2 1" mass="0.1"/>
      <camera name="robot/robot_camera" quat="-0.5 -0.5 0.5 0.5" pos="0.06 0 0.9" fovy="80"/>
    </body>
  </worldbody>

  <actuator>
    <general name="robot/drive_x" joint="robot/robot_x" forcerange="-300 300" input="vel" biastype="affine" gainprm="500" biasprm="0 0 -500"/>
    <general name="robot/drive_y" joint="robot/robot_y" forcerange="-300 300" input="vel" biastype="affine" gainprm="500" biasprm="0 0 -500"/>
    <general name="robot/drive_yaw" joint="robot/robot_yaw" forcerange="-60 60" input="vel" biastype="affine" gainprm="30" biasprm="0 0 -30"/>
  </actuator>

  <keyframe>
    <key name="start" qpos="11.1289 1.1818 -0.427718"/>
  </keyframe>
</mujoco>
