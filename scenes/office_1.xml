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
    <geom name="box_c_0" size="10 0.06 0.45" pos="10 -0.06 0.45" type="box" conaffinity="2" rgba="0.86347 0.85343 0.803228 1"/>
    <geom name="box_c_1" size="10 0.06 0.2" pos="10 -0.06 2.3" type="box" conaffinity="2" rgba="0.86347 0.85343 0.803228 1"/>
    <geom name="box_c_2" size="0.85 0.06 0.6" pos="0.85 -0.06 1.5" type="box" conaffinity="2" rgba="0.86347 0.85343 0.803228 1"/>
    <geom name="box_c_3" size="0.7 0.06 0.6" pos="4 -0.06 1.5" type="box" conaffinity="2" rgba="0.86347 0.85343 0.803228 1"/>
    <geom name="box_c_4" size="3.7 0.06 0.6" pos="10 -0.06 1.5" type="box" conaffinity="2" rgba="0.86347 0.85343 0.803228 1"/>
    <geom name="box_c_5" size="0.7 0.06 0.6" pos="16 -0.06 1.5" type="box" conaffinity="2" rgba="0.86347 0.85343 0.803228 1"/>
    <geom name="box_c_6" size="0.85 0.06 0.6" pos="19.15 -0.06 1.5" type="box" conaffinity="2" rgba="0.86347 0.85343 0.803228 1"/>
    <geom name="box_c_7" size="10 0.06 0.45" pos="10 20.06 0.45" type="box" conaffinity="2" rgba="0.863317 0.853279 0.803086 1"/>
    <geom name="box_c_8" size="10 0.06 0.2" pos="10 20.06 2.3" type="box" conaffinity="2" rgba="0.863317 0.853279 0.803086 1"/>
    <geom name="box_c_9" size="0.85 0.06 0.6" pos="0.85 20.06 1.5" type="box" conaffinity="2" rgba="0.863317 0.853279 0.803086 1"/>
    <geom name="box_c_10" size="0.7 0.06 0.6" pos="4 20.06 1.5" type="box" conaffinity="2" rgba="0.863317 0.853279 0.803086 1"/>
    <geom name="box_c_11" size="3.7 0.06 0.6" pos="10 20.06 1.5" type="box" conaffinity="2" rgba="0.863317 0.853279 0.803086 1"/>
    <geom name="box_c_12" size="0.7 0.06 0.6" pos="16 20.06 1.5" type="box" conaffinity="2" rgba="0.863317 0.853279 0.803086 1"/>
    <geom name="box_c_13" size="0.85 0.06 0.6" pos="19.15 20.06 1.5" type="box" conaffinity="2" rgba="0.863317 0.853279 0.803086 1"/>
    <geom name="box_c_14" size="0.06 10 1.25" pos="-0.06 10 1.25" type="box" conaffinity="2" rgba="0.807279 0.827461 0.847643 1"/>
    <geom name="box_c_15" size="0.06 10 1.25" pos="20.06 10 1.25" type="box" conaffinity="2" rgba="0.77908 0.798557 0.818034 1"/>
    <geom name="box_c_16" size="0.06 1.38215 1.25" pos="11.0799 1.38215 1.25" type="box" conaffinity="2" rgba="0.831421 0.79183 0.732442 1"/>
    <geom name="box_c_17" size="0.06 5.86827 1.25" pos="11.0799 9.83256 1.25" type="box" conaffinity="2" rgba="0.817148 0.778236 0.719868 1"/>
    <geom name="box_c_18" size="0.06 1.54959 1.25" pos="11.0799 18.4504 1.25" type="box" conaffinity="2" rgba="0.840456 0.800434 0.740402 1"/>
    <geom name="box_c_19" size="1.3268 0.06 1.25" pos="1.3268 11.8388 1.25" type="box" conaffinity="2" rgba="0.857008 0.816198 0.754983 1"/>
    <geom name="box_c_20" size="3.58317 0.06 1.25" pos="7.43677 11.8388 1.25" type="box" conaffinity="2" rgba="0.815888 0.777036 0.718759 1"/>
    <geom name="box_c_21" size="2.7445 0.06 1.25" pos="13.8844 10.6647 1.25" type="box" conaffinity="2" rgba="0.833013 0.793346 0.733845 1"/>
    <geom name="box_c_22" size="1.08553 0.06 1.25" pos="18.9145 10.6647 1.25" type="box" conaffinity="2" rgba="0.844034 0.803842 0.743554 1"/>
    <geom name="box_c_23" size="0.503634 0.17 0.99" pos="0.26 4.07613 0.99" quat="0.707107 0 0 -0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_24" size="0.45911 0.17 0.99" pos="1.38055 0.26 0.99" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_25" size="0.549008 0.17 0.99" pos="10.2349 0.26 0.99" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_26" size="0.599523 0.17 0.8" pos="10.8199 8.63967 0.8" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_27" size="0.520111 0.17 0.99" pos="6.02329 11.5788 0.99" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_28" size="0.571951 0.17 0.8" pos="6.40945 0.26 0.8" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_29" size="0.981788 0.659615 0.37" pos="7.60947 7.10559 0.37" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_30" size="0.25 0.25 0.25" pos="8.51909 7.10559 0.25" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_31" size="0.25 0.25 0.25" pos="6.69986 7.10559 0.25" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_32" size="1.37865 0.557301 0.37" pos="2.83628 4.56859 0.37" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_33" size="0.25 0.25 0.25" pos="3.64358 4.56859 0.25" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_34" size="0.25 0.25 0.25" pos="2.02898 4.56859 0.25" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_35" size="0.358054 0.250777 0.404046" pos="9.75896 11.518 0.404046" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_36" size="0.38 0.33 0.644678" pos="7.99948 2.28746 0.644678" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_37" size="0.38 0.33 0.130111" pos="3.77255 7.94196 0.130111" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_38" size="0.18 0.18 0.8" pos="5.45275 10.2874 0.8" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_39" size="0.22 0.22 0.225" pos="6.28456 3.59968 0.225" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_40" size="1.04608 0.551994 0.37" pos="6.66663 17.2773 0.37" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_41" size="0.25 0.25 0.25" pos="6.92815 18.0793 0.25" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_42" size="0.25 0.25 0.25" pos="6.92815 16.4753 0.25" quat="-1 0 0 0" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_43" size="0.25 0.25 0.25" pos="6.23077 18.0793 0.25" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_44" size="0.25 0.25 0.25" pos="6.23077 16.4753 0.25" quat="-1 0 0 0" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_45" size="0.25 0.25 0.25" pos="5.53338 18.0793 0.25" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_46" size="0.25 0.25 0.25" pos="5.53338 16.4753 0.25" quat="-1 0 0 0" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_47" size="0.389587 0.268648 0.400542" pos="1.91479 19.6614 0.400542" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_48" size="0.22 0.22 0.225" pos="6.62489 13.6835 0.225" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_49" size="0.399639 0.253202 0.497464" pos="5.52145 12.162 0.497464" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_50" size="0.22 0.22 0.225" pos="3.16587 16.339 0.225" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_51" size="0.38 0.33 0.597832" pos="0.565875 12.5418 0.597832" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_52" size="0.38 0.33 0.566981" pos="0.532994 15.0072 0.566981" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_53" size="0.38 0.33 0.450457" pos="10.3443 12.4594 0.450457" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_54" size="0.509057 0.17 0.61" pos="4.29704 19.74 0.61" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_55" size="1.06 0.42 0.4" pos="15.7251 7.82109 0.4" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_56" size="0.86 0.42 0.4" pos="17.0751 6.52109 0.4" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_57" size="0.86 0.42 0.4" pos="14.3751 6.52109 0.4" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_58" size="0.55 0.35 0.225" pos="15.7251 6.62109 0.225" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_59" size="0.531713 0.17 0.61" pos="19.3082 0.26 0.61" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_60" size="0.504401 0.17 0.61" pos="12.642 0.26 0.61" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_61" size="0.22 0.22 0.225" pos="14.5382 1.54406 0.225" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_62" size="0.22 0.22 0.225" pos="11.4756 8.12634 0.225" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_63" size="0.22 0.22 0.225" pos="19.2781 7.52215 0.225" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_64" size="0.17 0.17 0.225" pos="11.4533 9.61543 0.225" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_65" size="0.622038 0.366358 0.37" pos="14.7996 13.2232 0.37" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_66" size="0.28 0.25 0.25" pos="14.2632 13.2232 0.25" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_67" size="0.649812 0.36402 0.37" pos="18.1905 13.6767 0.37" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_68" size="0.28 0.25 0.25" pos="17.6565 13.6767 0.25" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_69" size="0.658478 0.411699 0.37" pos="18.8789 16.6624 0.37" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_70" size="0.28 0.25 0.25" pos="18.8789 17.2441 0.25" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_71" size="0.704959 0.394909 0.37" pos="15.4588 18.5284 0.37" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_72" size="0.28 0.25 0.25" pos="14.8939 18.5284 0.25" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_73" size="0.745642 0.375012 0.37" pos="15.2266 16.2069 0.37" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_74" size="0.28 0.25 0.25" pos="15.7717 16.2069 0.25" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_75" size="0.636424 0.370859 0.37" pos="11.999 12.7478 0.37" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_76" size="0.28 0.25 0.25" pos="11.999 12.207 0.25" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_77" size="0.692972 0.386507 0.37" pos="12.4603 19.0231 0.37" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_78" size="0.28 0.25 0.25" pos="11.9038 19.0231 0.25" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_79" size="0.359615 0.272995 0.39358" pos="14.9349 11.0077 0.39358" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_80" size="0.35206 0.299532 0.501279" pos="19.4976 11.0342 0.501279" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_81" size="0.22 0.22 0.225" pos="18.2009 19.1254 0.225" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_82" size="0.17 0.17 0.225" pos="12.1045 14.5682 0.225" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_83" size="0.17 0.17 0.225" pos="13.4156 15.1747 0.225" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="target0_0" size="0.09 0.035 0.12" pos="15.8145 6.40203 0.575" quat="0.901875 0 0 0.431997" type="box" contype="0" conaffinity="0" group="2" rgba="0.86 0.1 0.07 1"/>
    <geom name="target0_1" size="0.092 0.037 0.025" pos="15.8145 6.40203 0.625" quat="0.901875 0 0 0.431997" type="box" contype="0" conaffinity="0" group="2" rgba="0.95 0.82 0.3 1"/>
    <geom name="box_0" size="0.018 0.17 0.99" pos="0.26 4.56176 0.99" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.610096 0.442811 0.275527 1"/>
    <geom name="box_1" size="0.018 0.17 0.99" pos="0.26 3.59049 0.99" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.610096 0.442811 0.275527 1"/>
    <geom name="box_2" size="0.467634 0.005 0.99" pos="0.095 4.07613 0.99" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.632099 0.458781 0.285464 1"/>
    <geom name="box_3" size="0.467634 0.17 0.018" pos="0.26 4.07613 1.962" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.610096 0.442811 0.275527 1"/>
    <geom name="box_4" size="0.467634 0.17 0.06" pos="0.26 4.07613 0.06" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.610096 0.442811 0.275527 1"/>
    <geom name="box_5" size="0.0139621 0.129271 0.101573" pos="0.290729 4.41931 0.221573" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.098907 0.197814 0.593442 1"/>
    <geom name="box_6" size="0.0195127 0.111661 0.110613" pos="0.308339 4.2976 0.230613" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.870869 0.768414 0.20491 1"/>
    <geom name="box_7" size="0.0250885 0.0981462 0.111058" pos="0.321854 4.18225 0.231058" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.547561 0.298669 0.149335 1"/>
    <geom name="box_8" size="0.0201404 0.111011 0.124553" pos="0.308989 4.13502 0.244553" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.104314 0.208627 0.625883 1"/>
    <geom name="box_9" size="0.0194494 0.121739 0.0766504" pos="0.298261 4.03176 0.19665" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.161652 0.484956 0.215536 1"/>
    <geom name="box_10" size="0.467634 0.17 0.018" pos="0.26 4.07613 0.44" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.610096 0.442811 0.275527 1"/>
    <geom name="box_11" size="0.0249972 0.12514 0.120155" pos="0.29486 4.14865 0.578155" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.911541 0.48258 0.16086 1"/>
    <geom name="box_12" size="0.0286906 0.149709 0.116546" pos="0.270291 4.03216 0.574546" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.161134 0.161134 0.161134 1"/>
    <geom name="box_13" size="0.019302 0.123175 0.141408" pos="0.296825 3.83092 0.599408" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.101567 0.203133 0.609401 1"/>
    <geom name="box_14" size="0.0134559 0.15887 0.125879" pos="0.261129 3.79616 0.583879" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.145703 0.437109 0.194271 1"/>
    <geom name="box_15" size="0.0285622 0.099949 0.0927446" pos="0.320051 3.75215 0.550745" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.211528 0.581701 0.740347 1"/>
    <geom name="box_16" size="0.467634 0.17 0.018" pos="0.26 4.07613 0.82" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.610096 0.442811 0.275527 1"/>
    <geom name="box_17" size="0.013126 0.156603 0.130874" pos="0.263397 4.49446 0.968874" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.118109 0.295272 0.738179 1"/>
    <geom name="box_18" size="0.0263484 0.139754 0.0764108" pos="0.280246 4.35764 0.914411" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.536344 0.292551 0.146276 1"/>
    <geom name="box_19" size="0.0131354 0.118032 0.077267" pos="0.301968 4.22467 0.915267" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.159361 0.478083 0.212481 1"/>
    <geom name="box_20" size="0.0224853 0.106413 0.0873744" pos="0.313587 4.18705 0.925374" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.954915 0.954915 0.901864 1"/>
    <geom name="box_21" size="0.0184383 0.118111 0.123132" pos="0.301889 4.09043 0.961132" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.783828 0.414968 0.138323 1"/>
    <geom name="box_22" size="0.0258607 0.10419 0.119461" pos="0.31581 3.98605 0.957461" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.726591 0.116255 0.0968788 1"/>
    <geom name="box_23" size="0.0145549 0.12818 0.0902037" pos="0.29182 3.94364 0.928204" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.853726 0.753287 0.200877 1"/>
    <geom name="box_24" size="0.467634 0.17 0.018" pos="0.26 4.07613 1.2" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.610096 0.442811 0.275527 1"/>
    <geom name="box_25" size="0.0147374 0.146208 0.105958" pos="0.273792 4.51903 1.32396" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.831703 0.733856 0.195695 1"/>
    <geom name="box_26" size="0.0132952 0.136263 0.104321" pos="0.283737 4.48899 1.32232" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.875606 0.772594 0.206025 1"/>
    <geom name="box_27" size="0.0237588 0.156241 0.107108" pos="0.263759 4.354 1.32511" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.107598 0.215197 0.64559 1"/>
    <geom name="box_28" size="0.0149785 0.159076 0.103618" pos="0.260924 4.27352 1.32162" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.107131 0.214262 0.642787 1"/>
    <geom name="box_29" size="0.01294 0.159418 0.117372" pos="0.260582 4.19847 1.33537" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.541204 0.295202 0.147601 1"/>
    <geom name="box_30" size="0.0216874 0.117287 0.136353" pos="0.302713 4.07286 1.35435" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.7598 0.121568 0.101307 1"/>
    <geom name="box_31" size="0.0182248 0.159486 0.10203" pos="0.260514 3.66972 1.32003" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.515152 0.280992 0.140496 1"/>
    <geom name="box_32" size="0.467634 0.17 0.018" pos="0.26 4.07613 1.58" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.610096 0.442811 0.275527 1"/>
    <geom name="box_33" size="0.0159953 0.135172 0.110294" pos="0.284828 4.46572 1.70829" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.593324 0.323631 0.161816 1"/>
    <geom name="box_34" size="0.0202252 0.0998605 0.0839373" pos="0.320139 4.12356 1.68194" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.866438 0.764504 0.203868 1"/>
    <geom name="box_35" size="0.015087 0.131782 0.104123" pos="0.288218 4.08625 1.70212" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.497149 0.19886 0.447434 1"/>
    <geom name="box_36" size="0.0197066 0.158456 0.144327" pos="0.261544 3.99551 1.74233" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.779245 0.124679 0.103899 1"/>
    <geom name="box_37" size="0.0242238 0.113276 0.0944891" pos="0.306724 3.71744 1.69249" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.901382 0.477202 0.159067 1"/>
    <geom name="box_38" size="0.0142653 0.123167 0.0779679" pos="0.296833 3.6456 1.67597" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.463252 0.185301 0.416927 1"/>
    <geom name="box_39" size="0.018 0.17 0.99" pos="0.939441 0.26 0.99" type="box" contype="0" conaffinity="0" rgba="0.620754 0.450547 0.28034 1"/>
    <geom name="box_40" size="0.018 0.17 0.99" pos="1.82166 0.26 0.99" type="box" contype="0" conaffinity="0" rgba="0.620754 0.450547 0.28034 1"/>
    <geom name="box_41" size="0.42311 0.005 0.99" pos="1.38055 0.095 0.99" type="box" contype="0" conaffinity="0" rgba="0.649736 0.471583 0.293429 1"/>
    <geom name="box_42" size="0.42311 0.17 0.018" pos="1.38055 0.26 1.962" type="box" contype="0" conaffinity="0" rgba="0.620754 0.450547 0.28034 1"/>
    <geom name="box_43" size="0.42311 0.17 0.06" pos="1.38055 0.26 0.06" type="box" contype="0" conaffinity="0" rgba="0.620754 0.450547 0.28034 1"/>
    <geom name="box_44" size="0.0235906 0.150712 0.106067" pos="1.02922 0.269288 0.226067" type="box" contype="0" conaffinity="0" rgba="0.903725 0.903725 0.853518 1"/>
    <geom name="box_45" size="0.0241863 0.147221 0.143124" pos="1.079 0.272779 0.263124" type="box" contype="0" conaffinity="0" rgba="0.894561 0.789319 0.210485 1"/>
    <geom name="box_46" size="0.0233271 0.116049 0.137329" pos="1.12851 0.303951 0.257329" type="box" contype="0" conaffinity="0" rgba="0.201188 0.553268 0.704159 1"/>
    <geom name="box_47" size="0.0140571 0.14463 0.118845" pos="1.28906 0.27537 0.238845" type="box" contype="0" conaffinity="0" rgba="0.161565 0.161565 0.161565 1"/>
    <geom name="box_48" size="0.0156405 0.107345 0.130806" pos="1.40965 0.312655 0.250806" type="box" contype="0" conaffinity="0" rgba="0.864634 0.864634 0.816598 1"/>
    <geom name="box_49" size="0.42311 0.17 0.018" pos="1.38055 0.26 0.44" type="box" contype="0" conaffinity="0" rgba="0.620754 0.450547 0.28034 1"/>
    <geom name="box_50" size="0.0265283 0.125977 0.128561" pos="1.11308 0.294023 0.586561" type="box" contype="0" conaffinity="0" rgba="0.74801 0.119682 0.0997347 1"/>
    <geom name="box_51" size="0.0262638 0.132256 0.111421" pos="1.48373 0.287744 0.569421" type="box" contype="0" conaffinity="0" rgba="0.14691 0.440731 0.195881 1"/>
    <geom name="box_52" size="0.0277075 0.148799 0.0796075" pos="1.5397 0.271201 0.537607" type="box" contype="0" conaffinity="0" rgba="0.156322 0.468967 0.20843 1"/>
    <geom name="box_53" size="0.0183692 0.115376 0.132166" pos="1.6594 0.304624 0.590166" type="box" contype="0" conaffinity="0" rgba="0.529466 0.211786 0.476519 1"/>
    <geom name="box_54" size="0.42311 0.17 0.018" pos="1.38055 0.26 0.82" type="box" contype="0" conaffinity="0" rgba="0.620754 0.450547 0.28034 1"/>
    <geom name="box_55" size="0.0248075 0.15338 0.115533" pos="1.04957 0.26662 0.953533" type="box" contype="0" conaffinity="0" rgba="0.122456 0.306139 0.765347 1"/>
    <geom name="box_56" size="0.0187514 0.122146 0.0855172" pos="1.15221 0.297853 0.923517" type="box" contype="0" conaffinity="0" rgba="0.187452 0.515493 0.656082 1"/>
    <geom name="box_57" size="0.0126417 0.154376 0.130283" pos="1.29455 0.265624 0.968283" type="box" contype="0" conaffinity="0" rgba="0.0968446 0.193689 0.581068 1"/>
    <geom name="box_58" size="0.0237216 0.148411 0.132489" pos="1.39361 0.271589 0.970489" type="box" contype="0" conaffinity="0" rgba="0.739391 0.118303 0.0985854 1"/>
    <geom name="box_59" size="0.0125538 0.146398 0.0943245" pos="1.7067 0.273602 0.932325" type="box" contype="0" conaffinity="0" rgba="0.812186 0.716635 0.191103 1"/>
    <geom name="box_60" size="0.0244111 0.124316 0.134981" pos="1.74566 0.295684 0.972981" type="box" contype="0" conaffinity="0" rgba="0.20366 0.560066 0.712811 1"/>
    <geom name="box_61" size="0.42311 0.17 0.018" pos="1.38055 0.26 1.2" type="box" contype="0" conaffinity="0" rgba="0.620754 0.450547 0.28034 1"/>
    <geom name="box_62" size="0.0141119 0.137336 0.125008" pos="1.03629 0.282664 1.34301" type="box" contype="0" conaffinity="0" rgba="0.147931 0.443793 0.197241 1"/>
    <geom name="box_63" size="0.01974 0.132159 0.141637" pos="1.35981 0.287841 1.35964" type="box" contype="0" conaffinity="0" rgba="0.102495 0.20499 0.614971 1"/>
    <geom name="box_64" size="0.0249818 0.139009 0.128473" pos="1.6267 0.280991 1.34647" type="box" contype="0" conaffinity="0" rgba="0.877809 0.464722 0.154907 1"/>
    <geom name="box_65" size="0.0165203 0.108628 0.111257" pos="1.70899 0.311372 1.32926" type="box" contype="0" conaffinity="0" rgba="0.837344 0.837344 0.790825 1"/>
    <geom name="box_66" size="0.0160129 0.147504 0.134795" pos="1.74353 0.272496 1.3528" type="box" contype="0" conaffinity="0" rgba="0.864548 0.864548 0.816517 1"/>
    <geom name="box_67" size="0.42311 0.17 0.018" pos="1.38055 0.26 1.58" type="box" contype="0" conaffinity="0" rgba="0.620754 0.450547 0.28034 1"/>
    <geom name="box_68" size="0.018 0.17 0.99" pos="9.70385 0.26 0.99" type="box" contype="0" conaffinity="0" rgba="0.661268 0.479953 0.298637 1"/>
    <geom name="box_69" size="0.018 0.17 0.99" pos="10.7659 0.26 0.99" type="box" contype="0" conaffinity="0" rgba="0.661268 0.479953 0.298637 1"/>
    <geom name="box_70" size="0.513008 0.005 0.99" pos="10.2349 0.095 0.99" type="box" contype="0" conaffinity="0" rgba="0.684444 0.496774 0.309104 1"/>
    <geom name="box_71" size="0.513008 0.17 0.018" pos="10.2349 0.26 1.962" type="box" contype="0" conaffinity="0" rgba="0.661268 0.479953 0.298637 1"/>
    <geom name="box_72" size="0.513008 0.17 0.06" pos="10.2349 0.26 0.06" type="box" contype="0" conaffinity="0" rgba="0.661268 0.479953 0.298637 1"/>
    <geom name="box_73" size="0.0232165 0.143714 0.134769" pos="9.75506 0.276286 0.254769" type="box" contype="0" conaffinity="0" rgba="0.158735 0.158735 0.158735 1"/>
    <geom name="box_74" size="0.0175295 0.155544 0.0821642" pos="9.99809 0.264456 0.202164" type="box" contype="0" conaffinity="0" rgba="0.863298 0.761733 0.203129 1"/>
    <geom name="box_75" size="0.02034 0.14556 0.130879" pos="10.038 0.27444 0.250879" type="box" contype="0" conaffinity="0" rgba="0.113902 0.284754 0.711885 1"/>
    <geom name="box_76" size="0.0266381 0.136596 0.104532" pos="10.0869 0.283404 0.224532" type="box" contype="0" conaffinity="0" rgba="0.479701 0.19188 0.43173 1"/>
    <geom name="box_77" size="0.513008 0.17 0.018" pos="10.2349 0.26 0.44" type="box" contype="0" conaffinity="0" rgba="0.661268 0.479953 0.298637 1"/>
    <geom name="box_78" size="0.0175081 0.110852 0.128692" pos="10.3238 0.309148 0.586692" type="box" contype="0" conaffinity="0" rgba="0.128367 0.320918 0.802295 1"/>
    <geom name="box_79" size="0.513008 0.17 0.018" pos="10.2349 0.26 0.82" type="box" contype="0" conaffinity="0" rgba="0.661268 0.479953 0.298637 1"/>
    <geom name="box_80" size="0.0248981 0.1173 0.108522" pos="9.75674 0.3027 0.946522" type="box" contype="0" conaffinity="0" rgba="0.506554 0.276302 0.138151 1"/>
    <geom name="box_81" size="0.0223183 0.138231 0.120568" pos="9.89246 0.281769 0.958568" type="box" contype="0" conaffinity="0" rgba="0.207572 0.570822 0.7265 1"/>
    <geom name="box_82" size="0.0124344 0.141739 0.12286" pos="10.0361 0.278261 0.96086" type="box" contype="0" conaffinity="0" rgba="0.111458 0.278645 0.696612 1"/>
    <geom name="box_83" size="0.0248389 0.100345 0.113894" pos="10.4572 0.319655 0.951894" type="box" contype="0" conaffinity="0" rgba="0.885351 0.468715 0.156238 1"/>
    <geom name="box_84" size="0.0251462 0.142579 0.122082" pos="10.5092 0.277421 0.960082" type="box" contype="0" conaffinity="0" rgba="0.159596 0.478788 0.212795 1"/>
    <geom name="box_85" size="0.513008 0.17 0.018" pos="10.2349 0.26 1.2" type="box" contype="0" conaffinity="0" rgba="0.661268 0.479953 0.298637 1"/>
    <geom name="box_86" size="0.0242338 0.122816 0.115543" pos="9.78695 0.297184 1.33354" type="box" contype="0" conaffinity="0" rgba="0.822268 0.435319 0.145106 1"/>
    <geom name="box_87" size="0.0237878 0.14464 0.130029" pos="9.83697 0.27536 1.34803" type="box" contype="0" conaffinity="0" rgba="0.822859 0.435631 0.14521 1"/>
    <geom name="box_88" size="0.0170802 0.123949 0.119797" pos="9.87984 0.296051 1.3378" type="box" contype="0" conaffinity="0" rgba="0.158529 0.158529 0.158529 1"/>
    <geom name="box_89" size="0.0275185 0.117707 0.116375" pos="10.1846 0.302293 1.33437" type="box" contype="0" conaffinity="0" rgba="0.527721 0.211088 0.474949 1"/>
    <geom name="box_90" size="0.014151 0.104607 0.111096" pos="10.6209 0.315393 1.3291" type="box" contype="0" conaffinity="0" rgba="0.74772 0.119635 0.099696 1"/>
    <geom name="box_91" size="0.513008 0.17 0.018" pos="10.2349 0.26 1.58" type="box" contype="0" conaffinity="0" rgba="0.661268 0.479953 0.298637 1"/>
    <geom name="box_92" size="0.0135511 0.125479 0.10494" pos="9.8202 0.294521 1.70294" type="box" contype="0" conaffinity="0" rgba="0.897189 0.897189 0.847345 1"/>
    <geom name="box_93" size="0.0217402 0.103178 0.129672" pos="9.91496 0.316822 1.72767" type="box" contype="0" conaffinity="0" rgba="0.101884 0.203768 0.611303 1"/>
    <geom name="box_94" size="0.0280496 0.152956 0.0871472" pos="9.96675 0.267044 1.68515" type="box" contype="0" conaffinity="0" rgba="0.894094 0.894094 0.844422 1"/>
    <geom name="box_95" size="0.0168568 0.103581 0.14012" pos="10.0137 0.316419 1.73812" type="box" contype="0" conaffinity="0" rgba="0.89076 0.785964 0.20959 1"/>
    <geom name="box_96" size="0.0222109 0.136815 0.0848983" pos="10.4535 0.283185 1.6829" type="box" contype="0" conaffinity="0" rgba="0.0993024 0.198605 0.595814 1"/>
    <geom name="box_97" size="0.0240782 0.154244 0.119437" pos="10.5017 0.265756 1.71744" type="box" contype="0" conaffinity="0" rgba="0.809163 0.129466 0.107888 1"/>
    <geom name="box_98" size="0.013383 0.104351 0.144167" pos="10.5812 0.315649 1.74217" type="box" contype="0" conaffinity="0" rgba="0.96818 0.96818 0.914392 1"/>
    <geom name="box_99" size="0.0149473 0.115474 0.124415" pos="10.6116 0.304526 1.72241" type="box" contype="0" conaffinity="0" rgba="0.152686 0.458058 0.203581 1"/>
    <geom name="box_100" size="0.018 0.17 0.8" pos="10.8199 8.05815 0.8" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.432136 0.288091 0.172854 1"/>
    <geom name="box_101" size="0.018 0.17 0.8" pos="10.8199 9.22119 0.8" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.432136 0.288091 0.172854 1"/>
    <geom name="box_102" size="0.563523 0.005 0.8" pos="10.9849 8.63967 0.8" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.447234 0.298156 0.178894 1"/>
    <geom name="box_103" size="0.563523 0.17 0.018" pos="10.8199 8.63967 1.582" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.432136 0.288091 0.172854 1"/>
    <geom name="box_104" size="0.563523 0.17 0.06" pos="10.8199 8.63967 0.06" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.432136 0.288091 0.172854 1"/>
    <geom name="box_105" size="0.0182896 0.111015 0.113832" pos="10.771 8.17808 0.233832" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.564386 0.307847 0.153924 1"/>
    <geom name="box_106" size="0.0261938 0.151422 0.0770291" pos="10.8114 8.22456 0.197029" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.157954 0.473863 0.210606 1"/>
    <geom name="box_107" size="0.0193383 0.128157 0.0998002" pos="10.7881 8.33379 0.2198" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.557176 0.303914 0.151957 1"/>
    <geom name="box_108" size="0.0127773 0.104213 0.140426" pos="10.7641 8.52351 0.260426" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.521941 0.208776 0.469747 1"/>
    <geom name="box_109" size="0.0226209 0.138002 0.0819151" pos="10.7979 8.56091 0.201915" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.10564 0.211281 0.633843 1"/>
    <geom name="box_110" size="0.0283345 0.105819 0.0762883" pos="10.7658 8.69532 0.196288" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.764661 0.122346 0.101955 1"/>
    <geom name="box_111" size="0.0190354 0.156002 0.117701" pos="10.8159 8.77147 0.237701" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.148316 0.444947 0.197754 1"/>
    <geom name="box_112" size="0.0267939 0.144171 0.133874" pos="10.8041 8.8193 0.253874" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.16078 0.482339 0.214373 1"/>
    <geom name="box_113" size="0.0180395 0.14188 0.0969248" pos="10.8018 8.95685 0.216925" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.464269 0.185708 0.417842 1"/>
    <geom name="box_114" size="0.025126 0.122842 0.106631" pos="10.7828 9.16083 0.226631" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.160666 0.481998 0.214221 1"/>
    <geom name="box_115" size="0.563523 0.17 0.018" pos="10.8199 8.63967 0.44" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.432136 0.288091 0.172854 1"/>
    <geom name="box_116" size="0.563523 0.17 0.018" pos="10.8199 8.63967 0.82" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.432136 0.288091 0.172854 1"/>
    <geom name="box_117" size="0.0224055 0.147409 0.110257" pos="10.8073 8.1822 0.948257" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.826761 0.437697 0.145899 1"/>
    <geom name="box_118" size="0.0178914 0.117592 0.0928713" pos="10.7775 8.3326 0.930871" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.723517 0.115763 0.096469 1"/>
    <geom name="box_119" size="0.0262783 0.116218 0.109682" pos="10.7762 8.52791 0.947682" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.104842 0.209684 0.629052 1"/>
    <geom name="box_120" size="0.0154447 0.152526 0.0899353" pos="10.8125 8.57164 0.927935" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.16062 0.16062 0.16062 1"/>
    <geom name="box_121" size="0.0238044 0.158337 0.0902158" pos="10.8183 8.61289 0.928216" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.117582 0.293956 0.73489 1"/>
    <geom name="box_122" size="0.0263871 0.121455 0.0928802" pos="10.7814 8.70799 0.93088" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.0999506 0.199901 0.599703 1"/>
    <geom name="box_123" size="0.0249025 0.120753 0.126988" pos="10.7807 8.76128 0.964988" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.889885 0.471115 0.157038 1"/>
    <geom name="box_124" size="0.0282508 0.123592 0.0880641" pos="10.7835 8.87352 0.926064" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.113182 0.282954 0.707385 1"/>
    <geom name="box_125" size="0.0253521 0.147794 0.107579" pos="10.8077 8.92912 0.945579" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.213438 0.586955 0.747034 1"/>
    <geom name="box_126" size="0.0171325 0.0998517 0.0988483" pos="10.7598 8.97361 0.936848" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.184612 0.507683 0.646141 1"/>
    <geom name="box_127" size="0.563523 0.17 0.018" pos="10.8199 8.63967 1.2" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.432136 0.288091 0.172854 1"/>
    <geom name="box_128" size="0.016245 0.131469 0.0946767" pos="10.7914 8.20925 1.31268" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.195784 0.538405 0.685242 1"/>
    <geom name="box_129" size="0.0187232 0.120624 0.0794203" pos="10.7806 8.47098 1.29742" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.143879 0.143879 0.143879 1"/>
    <geom name="box_130" size="0.0144517 0.153267 0.0981346" pos="10.8132 8.60748 1.31613" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.536884 0.292846 0.146423 1"/>
    <geom name="box_131" size="0.0259378 0.125935 0.0811093" pos="10.7859 8.75054 1.29911" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.110986 0.277466 0.693664 1"/>
    <geom name="box_132" size="0.0272873 0.104516 0.133192" pos="10.7645 8.80577 1.35119" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.934874 0.934874 0.882937 1"/>
    <geom name="box_133" size="0.025909 0.150852 0.119555" pos="10.8108 8.86096 1.33756" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.790715 0.126514 0.105429 1"/>
    <geom name="box_134" size="0.0219311 0.146944 0.122494" pos="10.8069 9.09618 1.34049" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.161013 0.161013 0.161013 1"/>
    <geom name="box_135" size="0.018 0.17 0.99" pos="6.52541 11.5788 0.99" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.964087 0.964087 0.942663 1"/>
    <geom name="box_136" size="0.018 0.17 0.99" pos="5.52118 11.5788 0.99" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.964087 0.964087 0.942663 1"/>
    <geom name="box_137" size="0.484111 0.005 0.99" pos="6.02329 11.7438 0.99" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.931122 0.931122 0.91043 1"/>
    <geom name="box_138" size="0.484111 0.17 0.018" pos="6.02329 11.5788 1.962" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.964087 0.964087 0.942663 1"/>
    <geom name="box_139" size="0.484111 0.17 0.06" pos="6.02329 11.5788 0.06" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.964087 0.964087 0.942663 1"/>
    <geom name="box_140" size="0.0180747 0.107264 0.0879808" pos="6.1618 11.5261 0.207981" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.836762 0.73832 0.196885 1"/>
    <geom name="box_141" size="0.0140561 0.106089 0.124389" pos="5.8131 11.5249 0.244389" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.851975 0.851975 0.804643 1"/>
    <geom name="box_142" size="0.0225638 0.144887 0.0808105" pos="5.65502 11.5637 0.20081" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.958486 0.958486 0.905237 1"/>
    <geom name="box_143" size="0.484111 0.17 0.018" pos="6.02329 11.5788 0.44" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.964087 0.964087 0.942663 1"/>
    <geom name="box_144" size="0.0135928 0.108893 0.125818" pos="6.449 11.5277 0.583818" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.213882 0.588176 0.748587 1"/>
    <geom name="box_145" size="0.0141781 0.108695 0.0817481" pos="6.27122 11.5275 0.539748" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.11465 0.286625 0.716563 1"/>
    <geom name="box_146" size="0.0217696 0.151677 0.118637" pos="6.183 11.5705 0.576637" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.105442 0.210884 0.632651 1"/>
    <geom name="box_147" size="0.0261755 0.113422 0.127007" pos="6.05417 11.5322 0.585007" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.782477 0.414252 0.138084 1"/>
    <geom name="box_148" size="0.0298713 0.113178 0.114177" pos="5.90543 11.532 0.572177" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.51699 0.206796 0.465291 1"/>
    <geom name="box_149" size="0.0155951 0.14934 0.0778668" pos="5.70804 11.5682 0.535867" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.147667 0.443001 0.196889 1"/>
    <geom name="box_150" size="0.0187661 0.099641 0.135636" pos="5.67168 11.5185 0.593636" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.844209 0.446934 0.148978 1"/>
    <geom name="box_151" size="0.484111 0.17 0.018" pos="6.02329 11.5788 0.82" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.964087 0.964087 0.942663 1"/>
    <geom name="box_152" size="0.0282004 0.0971805 0.0760658" pos="6.40955 11.516 0.914066" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.868164 0.868164 0.819932 1"/>
    <geom name="box_153" size="0.0253931 0.125546 0.0790066" pos="6.35395 11.5444 0.917007" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.0936136 0.187227 0.561681 1"/>
    <geom name="box_154" size="0.0172907 0.137052 0.095045" pos="6.27499 11.5559 0.933045" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.198988 0.547217 0.696458 1"/>
    <geom name="box_155" size="0.0274421 0.156928 0.134356" pos="6.12537 11.5758 0.972356" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.0939639 0.187928 0.563783 1"/>
    <geom name="box_156" size="0.484111 0.17 0.018" pos="6.02329 11.5788 1.2" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.964087 0.964087 0.942663 1"/>
    <geom name="box_157" size="0.0231883 0.158472 0.0767848" pos="6.47422 11.5773 1.29478" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.544628 0.29707 0.148535 1"/>
    <geom name="box_158" size="0.0122513 0.159721 0.0793991" pos="6.43678 11.5785 1.2974" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.749858 0.119977 0.099981 1"/>
    <geom name="box_159" size="0.0288648 0.135601 0.0908879" pos="6.39366 11.5544 1.30889" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.094875 0.18975 0.56925 1"/>
    <geom name="box_160" size="0.0238003 0.155441 0.144042" pos="6.339 11.5743 1.36204" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.14512 0.14512 0.14512 1"/>
    <geom name="box_161" size="0.0144274 0.147404 0.115139" pos="5.94886 11.5662 1.33314" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.104509 0.209018 0.627055 1"/>
    <geom name="box_162" size="0.0205773 0.119276 0.116095" pos="5.72725 11.5381 1.3341" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.801032 0.128165 0.106804 1"/>
    <geom name="box_163" size="0.484111 0.17 0.018" pos="6.02329 11.5788 1.58" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.964087 0.964087 0.942663 1"/>
    <geom name="box_164" size="0.0204857 0.107701 0.130265" pos="6.3925 11.5265 1.72827" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.100667 0.201334 0.604002 1"/>
    <geom name="box_165" size="0.0178648 0.134787 0.114918" pos="6.29065 11.5536 1.71292" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.847488 0.44867 0.149557 1"/>
    <geom name="box_166" size="0.0286515 0.14089 0.114026" pos="6.24214 11.5597 1.71203" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.149308 0.447925 0.199078 1"/>
    <geom name="box_167" size="0.0184923 0.0977043 0.105158" pos="6.19299 11.5165 1.70316" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.732689 0.11723 0.0976919 1"/>
    <geom name="box_168" size="0.0147954 0.148721 0.140018" pos="5.60856 11.5675 1.73802" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.898387 0.792694 0.211385 1"/>
    <geom name="box_169" size="0.018 0.17 0.8" pos="5.8555 0.26 0.8" type="box" contype="0" conaffinity="0" rgba="0.461124 0.307416 0.18445 1"/>
    <geom name="box_170" size="0.018 0.17 0.8" pos="6.9634 0.26 0.8" type="box" contype="0" conaffinity="0" rgba="0.461124 0.307416 0.18445 1"/>
    <geom name="box_171" size="0.535951 0.005 0.8" pos="6.40945 0.095 0.8" type="box" contype="0" conaffinity="0" rgba="0.443153 0.295436 0.177261 1"/>
    <geom name="box_172" size="0.535951 0.17 0.018" pos="6.40945 0.26 1.582" type="box" contype="0" conaffinity="0" rgba="0.461124 0.307416 0.18445 1"/>
    <geom name="box_173" size="0.535951 0.17 0.06" pos="6.40945 0.26 0.06" type="box" contype="0" conaffinity="0" rgba="0.461124 0.307416 0.18445 1"/>
    <geom name="box_174" size="0.0283283 0.116762 0.102139" pos="6.00577 0.303238 0.222139" type="box" contype="0" conaffinity="0" rgba="0.898671 0.898671 0.848745 1"/>
    <geom name="box_175" size="0.0200875 0.125199 0.0850896" pos="6.09507 0.294801 0.20509" type="box" contype="0" conaffinity="0" rgba="0.508947 0.203579 0.458052 1"/>
    <geom name="box_176" size="0.0197457 0.126094 0.132226" pos="6.30532 0.293906 0.252226" type="box" contype="0" conaffinity="0" rgba="0.84921 0.84921 0.802032 1"/>
    <geom name="box_177" size="0.0185163 0.149196 0.139568" pos="6.34558 0.270804 0.259568" type="box" contype="0" conaffinity="0" rgba="0.874999 0.772058 0.205882 1"/>
    <geom name="box_178" size="0.0296107 0.0989923 0.108175" pos="6.83962 0.321008 0.228175" type="box" contype="0" conaffinity="0" rgba="0.534792 0.291705 0.145852 1"/>
    <geom name="box_179" size="0.535951 0.17 0.018" pos="6.40945 0.26 0.44" type="box" contype="0" conaffinity="0" rgba="0.461124 0.307416 0.18445 1"/>
    <geom name="box_180" size="0.0193796 0.136203 0.0870069" pos="6.2871 0.283797 0.545007" type="box" contype="0" conaffinity="0" rgba="0.841002 0.742061 0.197883 1"/>
    <geom name="box_181" size="0.0126197 0.119444 0.137176" pos="6.42114 0.300556 0.595176" type="box" contype="0" conaffinity="0" rgba="0.91571 0.807979 0.215461 1"/>
    <geom name="box_182" size="0.0187039 0.158195 0.128236" pos="6.58179 0.261805 0.586236" type="box" contype="0" conaffinity="0" rgba="0.151754 0.151754 0.151754 1"/>
    <geom name="box_183" size="0.0279406 0.150763 0.120757" pos="6.63043 0.269237 0.578757" type="box" contype="0" conaffinity="0" rgba="0.528299 0.21132 0.475469 1"/>
    <geom name="box_184" size="0.0270433 0.105099 0.100778" pos="6.68742 0.314901 0.558778" type="box" contype="0" conaffinity="0" rgba="0.516672 0.206669 0.465005 1"/>
    <geom name="box_185" size="0.535951 0.17 0.018" pos="6.40945 0.26 0.82" type="box" contype="0" conaffinity="0" rgba="0.461124 0.307416 0.18445 1"/>
    <geom name="box_186" size="0.0254271 0.103533 0.103886" pos="5.93753 0.316467 0.941886" type="box" contype="0" conaffinity="0" rgba="0.850958 0.850958 0.803683 1"/>
    <geom name="box_187" size="0.0286218 0.148873 0.110993" pos="6.02636 0.271127 0.948994" type="box" contype="0" conaffinity="0" rgba="0.473239 0.189296 0.425915 1"/>
    <geom name="box_188" size="0.0212232 0.10753 0.0984722" pos="6.805 0.31247 0.936472" type="box" contype="0" conaffinity="0" rgba="0.198928 0.547051 0.696247 1"/>
    <geom name="box_189" size="0.0247586 0.113034 0.113872" pos="6.89833 0.306966 0.951872" type="box" contype="0" conaffinity="0" rgba="0.145269 0.145269 0.145269 1"/>
    <geom name="box_190" size="0.535951 0.17 0.018" pos="6.40945 0.26 1.2" type="box" contype="0" conaffinity="0" rgba="0.461124 0.307416 0.18445 1"/>
    <geom name="box_191" size="0.0180015 0.145632 0.100783" pos="6.52355 0.274368 1.31878" type="box" contype="0" conaffinity="0" rgba="0.18647 0.512793 0.652646 1"/>
    <geom name="box_192" size="0.0168042 0.153954 0.0774889" pos="6.88267 0.266046 1.29549" type="box" contype="0" conaffinity="0" rgba="0.157671 0.473012 0.210228 1"/>
    <geom name="box_193" size="0.981788 0.659615 0.02" pos="7.60947 7.10559 0.72" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.20694 0.331104 0.641514 1"/>
    <geom name="box_194" size="0.03 0.03 0.35" pos="8.20909 6.1838 0.35" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_195" size="0.03 0.03 0.35" pos="7.00986 6.1838 0.35" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_196" size="0.03 0.03 0.35" pos="8.20909 8.02738 0.35" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_197" size="0.03 0.03 0.35" pos="7.00986 8.02738 0.35" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_198" size="0.23 0.22 0.04" pos="8.51909 7.10559 0.46" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12737 0.265353 0.827902 1"/>
    <geom name="box_199" size="0.22 0.03 0.22" pos="8.71909 7.10559 0.75" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12737 0.265353 0.827902 1"/>
    <geom name="box_200" size="0.23 0.22 0.04" pos="6.69986 7.10559 0.46" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.418224 0.418224 0.446105 1"/>
    <geom name="box_201" size="0.22 0.03 0.22" pos="6.49986 7.10559 0.75" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.418224 0.418224 0.446105 1"/>
    <geom name="box_202" size="0.15 0.105 0.01" pos="7.52379 7.77266 0.75" quat="0.982346 0 0 -0.187073" type="box" contype="0" conaffinity="0" rgba="0.95 0.95 0.93 1"/>
    <geom name="box_203" size="0.12 0.09 0.0164143" pos="7.99243 6.34994 0.756414" quat="0.999591 0 0 -0.0286001" type="box" contype="0" conaffinity="0" rgba="0.909328 0.481409 0.16047 1"/>
    <geom name="box_204" size="0.12 0.09 0.0193108" pos="7.99243 6.34994 0.792139" quat="0.998882 0 0 0.0472661" type="box" contype="0" conaffinity="0" rgba="0.849109 0.449528 0.149843 1"/>
    <geom name="box_205" size="0.12 0.09 0.0289327" pos="7.99243 6.34994 0.840383" quat="0.993743 0 0 -0.111687" type="box" contype="0" conaffinity="0" rgba="0.157802 0.473405 0.210402 1"/>
    <geom name="box_206" size="0.12 0.09 0.0264923" pos="7.97359 7.11558 0.766492" quat="0.992122 0 0 0.125274" type="box" contype="0" conaffinity="0" rgba="0.125041 0.312604 0.781509 1"/>
    <geom name="box_207" size="0.12 0.09 0.0278725" pos="7.97359 7.11558 0.820857" quat="0.989058 0 0 -0.14753" type="box" contype="0" conaffinity="0" rgba="0.123556 0.308889 0.772223 1"/>
    <geom name="box_208" size="0.12 0.09 0.0286313" pos="7.97359 7.11558 0.877361" quat="0.999848 0 0 -0.0174305" type="box" contype="0" conaffinity="0" rgba="0.727862 0.116458 0.0970483 1"/>
    <geom name="box_209" size="0.12 0.09 0.0228776" pos="7.97359 7.11558 0.92887" quat="0.99911 0 0 0.0421717" type="box" contype="0" conaffinity="0" rgba="0.883379 0.779452 0.207854 1"/>
    <geom name="box_210" size="1.37865 0.557301 0.02" pos="2.83628 4.56859 0.72" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.202984 0.324774 0.62925 1"/>
    <geom name="box_211" size="0.03 0.03 0.35" pos="3.33358 3.24994 0.35" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_212" size="0.03 0.03 0.35" pos="2.33898 3.24994 0.35" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_213" size="0.03 0.03 0.35" pos="3.33358 5.88725 0.35" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_214" size="0.03 0.03 0.35" pos="2.33898 5.88725 0.35" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_215" size="0.23 0.22 0.04" pos="3.64358 4.56859 0.46" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.114503 0.238547 0.744267 1"/>
    <geom name="box_216" size="0.22 0.03 0.22" pos="3.84358 4.56859 0.75" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.114503 0.238547 0.744267 1"/>
    <geom name="box_217" size="0.23 0.22 0.04" pos="2.02898 4.56859 0.46" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.112144 0.233633 0.728935 1"/>
    <geom name="box_218" size="0.22 0.03 0.22" pos="1.82898 4.56859 0.75" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.112144 0.233633 0.728935 1"/>
    <geom name="box_219" size="0.358054 0.230777 0.404046" pos="9.75896 11.518 0.404046" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.57351 0.57351 0.592627 1"/>
    <geom name="box_220" size="0.338054 0.005 0.187023" pos="9.75896 11.2823 0.202023" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.592225 0.592225 0.611966 1"/>
    <geom name="box_221" size="0.06 0.008 0.01" pos="9.75896 11.2723 0.202023" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_222" size="0.338054 0.005 0.187023" pos="9.75896 11.2823 0.60607" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.570414 0.570414 0.589428 1"/>
    <geom name="box_223" size="0.06 0.008 0.01" pos="9.75896 11.2723 0.60607" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_224" size="0.29546 0.219629 0.23301" pos="8.02529 2.25905 0.23301" quat="0.689699 0 0 0.724097" type="box" contype="0" conaffinity="0" rgba="0.72484 0.554289 0.35176 1"/>
    <geom name="box_225" size="0.265914 0.03 0.003" pos="8.02529 2.25905 0.46802" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_226" size="0.32682 0.238049 0.199839" pos="8.00664 2.30177 0.669859" quat="0.753966 0 0 0.656913" type="box" contype="0" conaffinity="0" rgba="0.684903 0.523749 0.332379 1"/>
    <geom name="box_227" size="0.294138 0.03 0.003" pos="8.00664 2.30177 0.871698" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_228" size="0.2032 0.211467 0.205829" pos="7.97963 2.27171 1.07953" quat="0.736546 0 0 0.676388" type="box" contype="0" conaffinity="0" rgba="0.723545 0.553299 0.351132 1"/>
    <geom name="box_229" size="0.18288 0.03 0.003" pos="7.97963 2.27171 1.28736" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_230" size="0.210613 0.185857 0.12811" pos="3.77269 7.9204 0.12811" quat="0.998314 0 0 -0.0580394" type="box" contype="0" conaffinity="0" rgba="0.663252 0.507193 0.321872 1"/>
    <geom name="box_231" size="0.189552 0.03 0.003" pos="3.77269 7.9204 0.258221" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_232" size="0.18 0.18 0.2" pos="6.28456 3.59968 0.2" type="box" contype="0" conaffinity="0" rgba="0.937284 0.937284 0.916455 1"/>
    <geom name="box_233" size="1.04608 0.551994 0.02" pos="6.66663 17.2773 0.72" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.189577 0.303324 0.58769 1"/>
    <geom name="box_234" size="0.03 0.03 0.35" pos="7.65271 17.7693 0.35" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_235" size="0.03 0.03 0.35" pos="7.65271 16.7853 0.35" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_236" size="0.03 0.03 0.35" pos="5.68055 17.7693 0.35" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_237" size="0.03 0.03 0.35" pos="5.68055 16.7853 0.35" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_238" size="0.23 0.22 0.04" pos="6.92815 18.0793 0.46" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.125959 0.262415 0.818734 1"/>
    <geom name="box_239" size="0.22 0.03 0.22" pos="6.92815 18.2793 0.75" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.125959 0.262415 0.818734 1"/>
    <geom name="box_240" size="0.23 0.22 0.04" pos="6.92815 16.4753 0.46" quat="-1 0 0 0" type="box" contype="0" conaffinity="0" rgba="0.117266 0.117266 0.127038 1"/>
    <geom name="box_241" size="0.22 0.03 0.22" pos="6.92815 16.2753 0.75" quat="-1 0 0 0" type="box" contype="0" conaffinity="0" rgba="0.117266 0.117266 0.127038 1"/>
    <geom name="box_242" size="0.23 0.22 0.04" pos="6.23077 18.0793 0.46" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.126547 0.263639 0.822554 1"/>
    <geom name="box_243" size="0.22 0.03 0.22" pos="6.23077 18.2793 0.75" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.126547 0.263639 0.822554 1"/>
    <geom name="box_244" size="0.23 0.22 0.04" pos="6.23077 16.4753 0.46" quat="-1 0 0 0" type="box" contype="0" conaffinity="0" rgba="0.515341 0.103068 0.103068 1"/>
    <geom name="box_245" size="0.22 0.03 0.22" pos="6.23077 16.2753 0.75" quat="-1 0 0 0" type="box" contype="0" conaffinity="0" rgba="0.515341 0.103068 0.103068 1"/>
    <geom name="box_246" size="0.23 0.22 0.04" pos="5.53338 18.0793 0.46" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.124761 0.259918 0.810945 1"/>
    <geom name="box_247" size="0.22 0.03 0.22" pos="5.53338 18.2793 0.75" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.124761 0.259918 0.810945 1"/>
    <geom name="box_248" size="0.23 0.22 0.04" pos="5.53338 16.4753 0.46" quat="-1 0 0 0" type="box" contype="0" conaffinity="0" rgba="0.124668 0.259725 0.810341 1"/>
    <geom name="box_249" size="0.22 0.03 0.22" pos="5.53338 16.2753 0.75" quat="-1 0 0 0" type="box" contype="0" conaffinity="0" rgba="0.124668 0.259725 0.810341 1"/>
    <geom name="box_250" size="0.15 0.105 0.01" pos="6.83767 17.6127 0.75" quat="0.989926 0 0 0.141585" type="box" contype="0" conaffinity="0" rgba="0.95 0.95 0.93 1"/>
    <geom name="box_251" size="0.22 0.07 0.012" pos="6.2568 17.3648 0.752" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_252" size="0.389587 0.248648 0.400542" pos="1.91479 19.6614 0.400542" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.83755 0.83755 0.80799 1"/>
    <geom name="box_253" size="0.369587 0.005 0.185271" pos="1.91479 19.4077 0.200271" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.774218 0.774218 0.746892 1"/>
    <geom name="box_254" size="0.06 0.008 0.01" pos="1.91479 19.3977 0.200271" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_255" size="0.369587 0.005 0.185271" pos="1.91479 19.4077 0.600814" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.812637 0.812637 0.783956 1"/>
    <geom name="box_256" size="0.06 0.008 0.01" pos="1.91479 19.3977 0.600814" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_257" size="0.18 0.18 0.2" pos="6.62489 13.6835 0.2" type="box" contype="0" conaffinity="0" rgba="0.959426 0.959426 0.938105 1"/>
    <geom name="box_258" size="0.399639 0.233202 0.497464" pos="5.52145 12.162 0.497464" type="box" contype="0" conaffinity="0" rgba="0.599466 0.599466 0.619448 1"/>
    <geom name="box_259" size="0.379639 0.005 0.233732" pos="5.52145 12.4002 0.248732" type="box" contype="0" conaffinity="0" rgba="0.613047 0.613047 0.633481 1"/>
    <geom name="box_260" size="0.06 0.008 0.01" pos="5.52145 12.4102 0.248732" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_261" size="0.379639 0.005 0.233732" pos="5.52145 12.4002 0.746196" type="box" contype="0" conaffinity="0" rgba="0.60844 0.60844 0.628722 1"/>
    <geom name="box_262" size="0.06 0.008 0.01" pos="5.52145 12.4102 0.746196" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_263" size="0.18 0.18 0.2" pos="3.16587 16.339 0.2" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.486063 0.486063 0.505506 1"/>
    <geom name="box_264" size="0.270315 0.199735 0.240536" pos="0.569365 12.5351 0.240536" quat="-0.699882 0 0 0.714258" type="box" contype="0" conaffinity="0" rgba="0.684234 0.523238 0.332055 1"/>
    <geom name="box_265" size="0.243284 0.03 0.003" pos="0.569365 12.5351 0.483072" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_266" size="0.25907 0.22972 0.220293" pos="0.571604 12.5418 0.705365" quat="-0.732468 0 0 0.680801" type="box" contype="0" conaffinity="0" rgba="0.733806 0.561146 0.356112 1"/>
    <geom name="box_267" size="0.233163 0.03 0.003" pos="0.571604 12.5418 0.927658" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_268" size="0.290733 0.274182 0.131003" pos="0.5604 12.5247 1.06066" quat="-0.721225 0 0 0.692701" type="box" contype="0" conaffinity="0" rgba="0.673567 0.515081 0.326878 1"/>
    <geom name="box_269" size="0.26166 0.03 0.003" pos="0.5604 12.5247 1.19366" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_270" size="0.302254 0.269456 0.18662" pos="0.513688 15.0068 0.18662" quat="-0.0478638 0 0 0.998854" type="box" contype="0" conaffinity="0" rgba="0.631272 0.482738 0.306353 1"/>
    <geom name="box_271" size="0.272029 0.03 0.003" pos="0.513688 15.0068 0.37524" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_272" size="0.262405 0.246252 0.249967" pos="0.517841 15.0226 0.627207" quat="0.0735002 0 0 0.997295" type="box" contype="0" conaffinity="0" rgba="0.712567 0.544904 0.345804 1"/>
    <geom name="box_273" size="0.236164 0.03 0.003" pos="0.517841 15.0226 0.879174" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_274" size="0.28446 0.266195 0.124394" pos="0.522809 15.025 1.00557" quat="0.0380824 0 0 0.999275" type="box" contype="0" conaffinity="0" rgba="0.716578 0.547972 0.347751 1"/>
    <geom name="box_275" size="0.256014 0.03 0.003" pos="0.522809 15.025 1.13196" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_276" size="0.21927 0.203395 0.214846" pos="10.3437 12.4701 0.214846" quat="0.675861 0 0 0.737029" type="box" contype="0" conaffinity="0" rgba="0.686405 0.524898 0.333108 1"/>
    <geom name="box_277" size="0.197343 0.03 0.003" pos="10.3437 12.4701 0.431692" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_278" size="0.248918 0.231271 0.231611" pos="10.3556 12.4441 0.665303" quat="0.709732 0 0 0.704472" type="box" contype="0" conaffinity="0" rgba="0.723759 0.553463 0.351236 1"/>
    <geom name="box_279" size="0.224026 0.03 0.003" pos="10.3556 12.4441 0.898914" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_280" size="0.018 0.17 0.61" pos="4.7881 19.74 0.61" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.422529 0.281686 0.169012 1"/>
    <geom name="box_281" size="0.018 0.17 0.61" pos="3.80599 19.74 0.61" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.422529 0.281686 0.169012 1"/>
    <geom name="box_282" size="0.473057 0.005 0.61" pos="4.29704 19.905 0.61" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.452126 0.301418 0.180851 1"/>
    <geom name="box_283" size="0.473057 0.17 0.018" pos="4.29704 19.74 1.202" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.422529 0.281686 0.169012 1"/>
    <geom name="box_284" size="0.473057 0.17 0.06" pos="4.29704 19.74 0.06" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.422529 0.281686 0.169012 1"/>
    <geom name="box_285" size="0.473057 0.17 0.018" pos="4.29704 19.74 0.44" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.422529 0.281686 0.169012 1"/>
    <geom name="box_286" size="0.0147368 0.137798 0.125054" pos="4.28729 19.7178 0.583054" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.141534 0.141534 0.141534 1"/>
    <geom name="box_287" size="0.0120968 0.124558 0.13368" pos="4.25845 19.7046 0.59168" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.726901 0.116304 0.0969201 1"/>
    <geom name="box_288" size="0.0198872 0.156348 0.10213" pos="4.17342 19.7363 0.56013" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.19817 0.544967 0.693594 1"/>
    <geom name="box_289" size="0.0250529 0.150346 0.0855706" pos="4.12648 19.7303 0.543571" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.203252 0.558943 0.711382 1"/>
    <geom name="box_290" size="0.024892 0.104239 0.132698" pos="4.07453 19.6842 0.590698" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.768293 0.122927 0.102439 1"/>
    <geom name="box_291" size="0.0174611 0.110773 0.104917" pos="4.03018 19.6908 0.562917" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.853907 0.753448 0.200919 1"/>
    <geom name="box_292" size="0.0190769 0.128077 0.128235" pos="3.88034 19.7081 0.586235" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.807575 0.129212 0.107677 1"/>
    <geom name="box_293" size="0.473057 0.17 0.018" pos="4.29704 19.74 0.82" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.422529 0.281686 0.169012 1"/>
    <geom name="box_294" size="0.0168647 0.155087 0.136361" pos="4.03846 19.7351 0.974361" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.0921057 0.184211 0.552634 1"/>
    <geom name="box_295" size="0.9 0.4 0.2" pos="15.7251 7.82109 0.22" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.112132 0.336396 0.224264 1"/>
    <geom name="box_296" size="0.9 0.09 0.2" pos="15.7251 8.14109 0.6" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.118017 0.35405 0.236033 1"/>
    <geom name="box_297" size="0.08 0.4 0.3" pos="16.7051 7.82109 0.32" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.112132 0.336396 0.224264 1"/>
    <geom name="box_298" size="0.08 0.4 0.3" pos="14.7451 7.82109 0.32" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.112132 0.336396 0.224264 1"/>
    <geom name="box_299" size="0.28 0.32 0.06" pos="16.1751 7.80109 0.47" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.112937 0.338811 0.225874 1"/>
    <geom name="box_300" size="0.28 0.32 0.06" pos="15.7251 7.80109 0.47" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.112835 0.338505 0.22567 1"/>
    <geom name="box_301" size="0.28 0.32 0.06" pos="15.2751 7.80109 0.47" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.114104 0.342313 0.228208 1"/>
    <geom name="box_302" size="0.7 0.4 0.2" pos="17.0751 6.52109 0.22" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.112132 0.336396 0.224264 1"/>
    <geom name="box_303" size="0.7 0.09 0.2" pos="17.3951 6.52109 0.6" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.103906 0.311719 0.207812 1"/>
    <geom name="box_304" size="0.08 0.4 0.3" pos="17.0751 5.74109 0.32" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.112132 0.336396 0.224264 1"/>
    <geom name="box_305" size="0.08 0.4 0.3" pos="17.0751 7.30109 0.32" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.112132 0.336396 0.224264 1"/>
    <geom name="box_306" size="0.33 0.32 0.06" pos="17.0551 6.17109 0.47" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.105554 0.316662 0.211108 1"/>
    <geom name="box_307" size="0.33 0.32 0.06" pos="17.0551 6.87109 0.47" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.109353 0.328058 0.218705 1"/>
    <geom name="box_308" size="0.7 0.4 0.2" pos="14.3751 6.52109 0.22" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.112132 0.336396 0.224264 1"/>
    <geom name="box_309" size="0.7 0.09 0.2" pos="14.0551 6.52109 0.6" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.118927 0.35678 0.237853 1"/>
    <geom name="box_310" size="0.08 0.4 0.3" pos="14.3751 7.30109 0.32" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.112132 0.336396 0.224264 1"/>
    <geom name="box_311" size="0.08 0.4 0.3" pos="14.3751 5.74109 0.32" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.112132 0.336396 0.224264 1"/>
    <geom name="box_312" size="0.33 0.32 0.06" pos="14.3951 6.87109 0.47" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.112157 0.33647 0.224313 1"/>
    <geom name="box_313" size="0.33 0.32 0.06" pos="14.3951 6.17109 0.47" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.113262 0.339786 0.226524 1"/>
    <geom name="box_314" size="0.55 0.35 0.025" pos="15.7251 6.62109 0.43" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.573215 0.416043 0.258871 1"/>
    <geom name="box_315" size="0.025 0.025 0.2" pos="16.2251 6.92109 0.2" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.573215 0.416043 0.258871 1"/>
    <geom name="box_316" size="0.025 0.025 0.2" pos="16.2251 6.32109 0.2" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.573215 0.416043 0.258871 1"/>
    <geom name="box_317" size="0.025 0.025 0.2" pos="15.2251 6.92109 0.2" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.573215 0.416043 0.258871 1"/>
    <geom name="box_318" size="0.025 0.025 0.2" pos="15.2251 6.32109 0.2" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.573215 0.416043 0.258871 1"/>
    <geom name="box_319" size="0.12 0.09 0.0166325" pos="15.6744 6.63508 0.471632" quat="0.989786 0 0 -0.142561" type="box" contype="0" conaffinity="0" rgba="0.816883 0.432467 0.144156 1"/>
    <geom name="box_320" size="0.12 0.09 0.0297458" pos="15.6744 6.63508 0.518011" quat="0.999416 0 0 -0.0341653" type="box" contype="0" conaffinity="0" rgba="0.897831 0.792203 0.211254 1"/>
    <geom name="box_321" size="0.12 0.09 0.0178381" pos="15.6744 6.63508 0.565595" quat="0.996998 0 0 -0.0774337" type="box" contype="0" conaffinity="0" rgba="0.900182 0.900182 0.850172 1"/>
    <geom name="box_322" size="0.12 0.09 0.0239662" pos="15.6744 6.63508 0.607399" quat="0.997106 0 0 -0.0760243" type="box" contype="0" conaffinity="0" rgba="0.849927 0.449961 0.149987 1"/>
    <geom name="box_323" size="0.018 0.17 0.61" pos="18.7944 0.26 0.61" type="box" contype="0" conaffinity="0" rgba="0.513267 0.354621 0.205307 1"/>
    <geom name="box_324" size="0.018 0.17 0.61" pos="19.8219 0.26 0.61" type="box" contype="0" conaffinity="0" rgba="0.513267 0.354621 0.205307 1"/>
    <geom name="box_325" size="0.495713 0.005 0.61" pos="19.3082 0.095 0.61" type="box" contype="0" conaffinity="0" rgba="0.508848 0.351568 0.203539 1"/>
    <geom name="box_326" size="0.495713 0.17 0.018" pos="19.3082 0.26 1.202" type="box" contype="0" conaffinity="0" rgba="0.513267 0.354621 0.205307 1"/>
    <geom name="box_327" size="0.495713 0.17 0.06" pos="19.3082 0.26 0.06" type="box" contype="0" conaffinity="0" rgba="0.513267 0.354621 0.205307 1"/>
    <geom name="box_328" size="0.0250608 0.129453 0.108343" pos="18.8917 0.290547 0.228343" type="box" contype="0" conaffinity="0" rgba="0.530489 0.212196 0.47744 1"/>
    <geom name="box_329" size="0.0225792 0.107065 0.119717" pos="18.9876 0.312935 0.239717" type="box" contype="0" conaffinity="0" rgba="0.184315 0.506866 0.645102 1"/>
    <geom name="box_330" size="0.0211693 0.131105 0.0775623" pos="19.3462 0.288895 0.197562" type="box" contype="0" conaffinity="0" rgba="0.566 0.308727 0.154364 1"/>
    <geom name="box_331" size="0.495713 0.17 0.018" pos="19.3082 0.26 0.44" type="box" contype="0" conaffinity="0" rgba="0.513267 0.354621 0.205307 1"/>
    <geom name="box_332" size="0.13 0.11 0.09" pos="19.56 0.260793 0.548" type="box" contype="0" conaffinity="0" rgba="0.118385 0.246635 0.769503 1"/>
    <geom name="box_333" size="0.495713 0.17 0.018" pos="19.3082 0.26 0.82" type="box" contype="0" conaffinity="0" rgba="0.513267 0.354621 0.205307 1"/>
    <geom name="box_334" size="0.13 0.11 0.09" pos="19.5553 0.284402 0.928" type="box" contype="0" conaffinity="0" rgba="0.116014 0.241695 0.754089 1"/>
    <geom name="box_335" size="0.018 0.17 0.61" pos="12.1556 0.26 0.61" type="box" contype="0" conaffinity="0" rgba="0.596624 0.433033 0.269443 1"/>
    <geom name="box_336" size="0.018 0.17 0.61" pos="13.1284 0.26 0.61" type="box" contype="0" conaffinity="0" rgba="0.596624 0.433033 0.269443 1"/>
    <geom name="box_337" size="0.468401 0.005 0.61" pos="12.642 0.095 0.61" type="box" contype="0" conaffinity="0" rgba="0.551169 0.400042 0.248915 1"/>
    <geom name="box_338" size="0.468401 0.17 0.018" pos="12.642 0.26 1.202" type="box" contype="0" conaffinity="0" rgba="0.596624 0.433033 0.269443 1"/>
    <geom name="box_339" size="0.468401 0.17 0.06" pos="12.642 0.26 0.06" type="box" contype="0" conaffinity="0" rgba="0.596624 0.433033 0.269443 1"/>
    <geom name="box_340" size="0.0238123 0.142378 0.122141" pos="12.9457 0.277622 0.242141" type="box" contype="0" conaffinity="0" rgba="0.538666 0.215466 0.484799 1"/>
    <geom name="box_341" size="0.016428 0.142447 0.108833" pos="12.9879 0.277553 0.228833" type="box" contype="0" conaffinity="0" rgba="0.885994 0.469056 0.156352 1"/>
    <geom name="box_342" size="0.468401 0.17 0.018" pos="12.642 0.26 0.44" type="box" contype="0" conaffinity="0" rgba="0.596624 0.433033 0.269443 1"/>
    <geom name="box_343" size="0.13 0.11 0.09" pos="12.541 0.278313 0.548" type="box" contype="0" conaffinity="0" rgba="0.115039 0.239665 0.747754 1"/>
    <geom name="box_344" size="0.468401 0.17 0.018" pos="12.642 0.26 0.82" type="box" contype="0" conaffinity="0" rgba="0.596624 0.433033 0.269443 1"/>
    <geom name="box_345" size="0.0121671 0.137436 0.133509" pos="12.1957 0.282564 0.971509" type="box" contype="0" conaffinity="0" rgba="0.153042 0.459127 0.204056 1"/>
    <geom name="box_346" size="0.18 0.18 0.2" pos="11.4756 8.12634 0.2" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.525453 0.525453 0.546471 1"/>
    <geom name="box_347" size="0.16 0.16 0.2" pos="11.4533 9.61543 0.2" type="box" contype="0" conaffinity="0" rgba="0.12306 0.256375 0.799891 1"/>
    <geom name="box_348" size="0.17 0.17 0.012" pos="11.4533 9.61543 0.41" type="box" contype="0" conaffinity="0" rgba="0.103632 0.186537 0.621791 1"/>
    <geom name="box_349" size="0.622038 0.366358 0.015" pos="14.7996 13.2232 0.725" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.527652 0.36456 0.211061 1"/>
    <geom name="box_350" size="0.025 0.025 0.355" pos="14.4732 13.8053 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_351" size="0.025 0.025 0.355" pos="15.1259 13.8053 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_352" size="0.025 0.025 0.355" pos="14.4732 12.6412 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_353" size="0.025 0.025 0.355" pos="15.1259 12.6412 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_354" size="0.552038 0.01 0.25" pos="15.1359 13.2232 0.45" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.490913 0.339177 0.196365 1"/>
    <geom name="box_355" size="0.2 0.306358 0.3" pos="14.7996 12.8512 0.33" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.552955 0.552955 0.571386 1"/>
    <geom name="box_356" size="0.23 0.22 0.04" pos="14.2832 13.4122 0.46" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.47908 0.47908 0.511019 1"/>
    <geom name="box_357" size="0.22 0.03 0.22" pos="14.0832 13.4122 0.75" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.47908 0.47908 0.511019 1"/>
    <geom name="box_358" size="0.12 0.09 0.01" pos="14.7343 13.4646 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_359" size="0.02 0.02 0.1" pos="14.7343 13.4646 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_360" size="0.27 0.02 0.17" pos="14.7343 13.4646 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_361" size="0.22 0.07 0.012" pos="14.7807 13.0762 0.752" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_362" size="0.649812 0.36402 0.015" pos="18.1905 13.6767 0.725" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.907424 0.907424 0.887697 1"/>
    <geom name="box_363" size="0.025 0.025 0.355" pos="17.8665 14.2865 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_364" size="0.025 0.025 0.355" pos="18.5145 14.2865 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_365" size="0.025 0.025 0.355" pos="17.8665 13.0669 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_366" size="0.025 0.025 0.355" pos="18.5145 13.0669 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_367" size="0.579812 0.01 0.25" pos="18.5245 13.6767 0.45" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.911143 0.911143 0.891336 1"/>
    <geom name="box_368" size="0.2 0.30402 0.3" pos="18.1905 14.0765 0.33" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.561399 0.561399 0.580112 1"/>
    <geom name="box_369" size="0.23 0.22 0.04" pos="17.6765 13.6769 0.46" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.473806 0.473806 0.505393 1"/>
    <geom name="box_370" size="0.22 0.03 0.22" pos="17.4765 13.6769 0.75" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.473806 0.473806 0.505393 1"/>
    <geom name="box_371" size="0.12 0.09 0.01" pos="18.1821 14.1994 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_372" size="0.02 0.02 0.1" pos="18.1821 14.1994 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_373" size="0.27 0.02 0.17" pos="18.1821 14.1994 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_374" size="0.22 0.07 0.012" pos="18.1413 13.3874 0.752" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_375" size="0.658478 0.411699 0.015" pos="18.8789 16.6624 0.725" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.559998 0.570179 0.590543 1"/>
    <geom name="box_376" size="0.025 0.025 0.355" pos="19.4974 17.034 0.355" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_377" size="0.025 0.025 0.355" pos="19.4974 16.2907 0.355" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_378" size="0.025 0.025 0.355" pos="18.2605 17.034 0.355" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_379" size="0.025 0.025 0.355" pos="18.2605 16.2907 0.355" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_380" size="0.588478 0.01 0.25" pos="18.8789 16.2807 0.45" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.602686 0.613644 0.63556 1"/>
    <geom name="box_381" size="0.2 0.351699 0.3" pos="19.2874 16.6624 0.33" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.616615 0.616615 0.637169 1"/>
    <geom name="box_382" size="0.23 0.22 0.04" pos="18.9941 17.2241 0.46" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.11062 0.11062 0.119838 1"/>
    <geom name="box_383" size="0.22 0.03 0.22" pos="18.9941 17.4241 0.75" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.11062 0.11062 0.119838 1"/>
    <geom name="box_384" size="0.12 0.09 0.01" pos="19.0713 16.6542 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_385" size="0.02 0.02 0.1" pos="19.0713 16.6542 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_386" size="0.27 0.02 0.17" pos="19.0713 16.6542 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_387" size="0.22 0.07 0.012" pos="18.9745 16.9009 0.752" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_388" size="0.704959 0.394909 0.015" pos="15.4588 18.5284 0.725" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.584522 0.59515 0.616405 1"/>
    <geom name="box_389" size="0.025 0.025 0.355" pos="15.1039 19.1934 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_390" size="0.025 0.025 0.355" pos="15.8137 19.1934 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_391" size="0.025 0.025 0.355" pos="15.1039 17.8634 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_392" size="0.025 0.025 0.355" pos="15.8137 17.8634 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_393" size="0.634959 0.01 0.25" pos="15.8237 18.5284 0.45" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.562668 0.572898 0.593359 1"/>
    <geom name="box_394" size="0.2 0.334909 0.3" pos="15.4588 18.9834 0.33" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.554682 0.554682 0.573172 1"/>
    <geom name="box_395" size="0.23 0.22 0.04" pos="14.9139 18.6011 0.46" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.122983 0.256214 0.799389 1"/>
    <geom name="box_396" size="0.22 0.03 0.22" pos="14.7139 18.6011 0.75" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.122983 0.256214 0.799389 1"/>
    <geom name="box_397" size="0.12 0.09 0.01" pos="15.4527 18.3923 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_398" size="0.02 0.02 0.1" pos="15.4527 18.3923 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_399" size="0.27 0.02 0.17" pos="15.4527 18.3923 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_400" size="0.22 0.07 0.012" pos="15.4675 18.7154 0.752" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_401" size="0.745642 0.375012 0.015" pos="15.2266 16.2069 0.725" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.876294 0.876294 0.857245 1"/>
    <geom name="box_402" size="0.025 0.025 0.355" pos="15.5617 15.5012 0.355" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_403" size="0.025 0.025 0.355" pos="14.8916 15.5012 0.355" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_404" size="0.025 0.025 0.355" pos="15.5617 16.9125 0.355" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_405" size="0.025 0.025 0.355" pos="14.8916 16.9125 0.355" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_406" size="0.675642 0.01 0.25" pos="14.8816 16.2069 0.45" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.867934 0.867934 0.849066 1"/>
    <geom name="box_407" size="0.2 0.315012 0.3" pos="15.2266 15.7112 0.33" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.641065 0.641065 0.662434 1"/>
    <geom name="box_408" size="0.23 0.22 0.04" pos="15.7517 16.3615 0.46" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.489587 0.0979174 0.0979174 1"/>
    <geom name="box_409" size="0.22 0.03 0.22" pos="15.9517 16.3615 0.75" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.489587 0.0979174 0.0979174 1"/>
    <geom name="box_410" size="0.12 0.09 0.01" pos="15.1758 16.5193 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_411" size="0.02 0.02 0.1" pos="15.1758 16.5193 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_412" size="0.27 0.02 0.17" pos="15.1758 16.5193 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_413" size="0.22 0.07 0.012" pos="15.1241 16.2353 0.752" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_414" size="0.15 0.105 0.01" pos="15.0546 15.6749 0.75" quat="0.998605 0 0 -0.0528003" type="box" contype="0" conaffinity="0" rgba="0.95 0.95 0.93 1"/>
    <geom name="box_415" size="0.636424 0.370859 0.015" pos="11.999 12.7478 0.725" type="box" contype="0" conaffinity="0" rgba="0.956701 0.956701 0.935903 1"/>
    <geom name="box_416" size="0.025 0.025 0.355" pos="11.4026 12.417 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_417" size="0.025 0.025 0.355" pos="11.4026 13.0787 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_418" size="0.025 0.025 0.355" pos="12.5955 12.417 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_419" size="0.025 0.025 0.355" pos="12.5955 13.0787 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_420" size="0.566424 0.01 0.25" pos="11.999 13.0887 0.45" type="box" contype="0" conaffinity="0" rgba="0.953411 0.953411 0.932684 1"/>
    <geom name="box_421" size="0.2 0.310859 0.3" pos="12.3855 12.7478 0.33" type="box" contype="0" conaffinity="0" rgba="0.563462 0.563462 0.582244 1"/>
    <geom name="box_422" size="0.23 0.22 0.04" pos="12.1181 12.227 0.46" type="box" contype="0" conaffinity="0" rgba="0.526513 0.105302 0.105302 1"/>
    <geom name="box_423" size="0.22 0.03 0.22" pos="12.1181 12.027 0.75" type="box" contype="0" conaffinity="0" rgba="0.526513 0.105302 0.105302 1"/>
    <geom name="box_424" size="0.12 0.09 0.01" pos="12.1741 12.5662 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_425" size="0.02 0.02 0.1" pos="12.1741 12.5662 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_426" size="0.27 0.02 0.17" pos="12.1741 12.5662 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_427" size="0.22 0.07 0.012" pos="11.9999 13.0023 0.752" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_428" size="0.692972 0.386507 0.015" pos="12.4603 19.0231 0.725" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.190354 0.304566 0.590097 1"/>
    <geom name="box_429" size="0.025 0.025 0.355" pos="12.1138 19.676 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_430" size="0.025 0.025 0.355" pos="12.8068 19.676 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_431" size="0.025 0.025 0.355" pos="12.1138 18.3701 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_432" size="0.025 0.025 0.355" pos="12.8068 18.3701 0.355" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_433" size="0.622972 0.01 0.25" pos="12.8168 19.0231 0.45" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.201791 0.322866 0.625553 1"/>
    <geom name="box_434" size="0.2 0.326507 0.3" pos="12.4603 18.5801 0.33" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.604025 0.604025 0.624159 1"/>
    <geom name="box_435" size="0.23 0.22 0.04" pos="11.9238 19.0854 0.46" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.113132 0.113132 0.122559 1"/>
    <geom name="box_436" size="0.22 0.03 0.22" pos="11.7238 19.0854 0.75" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.113132 0.113132 0.122559 1"/>
    <geom name="box_437" size="0.12 0.09 0.01" pos="12.5364 18.8812 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_438" size="0.02 0.02 0.1" pos="12.5364 18.8812 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_439" size="0.27 0.02 0.17" pos="12.5364 18.8812 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_440" size="0.22 0.07 0.012" pos="12.3492 18.5378 0.752" type="box" contype="0" conaffinity="0" rgba="0.85 0.85 0.85 1"/>
    <geom name="box_441" size="0.15 0.105 0.01" pos="12.6223 19.5179 0.75" quat="0.985258 0 0 0.171076" type="box" contype="0" conaffinity="0" rgba="0.95 0.95 0.93 1"/>
    <geom name="box_442" size="0.359615 0.252995 0.39358" pos="14.9349 11.0077 0.39358" type="box" contype="0" conaffinity="0" rgba="0.830547 0.830547 0.801234 1"/>
    <geom name="box_443" size="0.339615 0.005 0.116193" pos="14.9349 11.2656 0.131193" type="box" contype="0" conaffinity="0" rgba="0.828295 0.828295 0.799061 1"/>
    <geom name="box_444" size="0.06 0.008 0.01" pos="14.9349 11.2756 0.131193" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_445" size="0.339615 0.005 0.116193" pos="14.9349 11.2656 0.39358" type="box" contype="0" conaffinity="0" rgba="0.767209 0.767209 0.740131 1"/>
    <geom name="box_446" size="0.06 0.008 0.01" pos="14.9349 11.2756 0.39358" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_447" size="0.339615 0.005 0.116193" pos="14.9349 11.2656 0.655966" type="box" contype="0" conaffinity="0" rgba="0.799843 0.799843 0.771614 1"/>
    <geom name="box_448" size="0.06 0.008 0.01" pos="14.9349 11.2756 0.655966" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_449" size="0.35206 0.279532 0.501279" pos="19.4976 11.0342 0.501279" type="box" contype="0" conaffinity="0" rgba="0.607495 0.440924 0.274352 1"/>
    <geom name="box_450" size="0.33206 0.005 0.152093" pos="19.4976 11.3187 0.167093" type="box" contype="0" conaffinity="0" rgba="0.560343 0.4067 0.253058 1"/>
    <geom name="box_451" size="0.06 0.008 0.01" pos="19.4976 11.3287 0.167093" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_452" size="0.33206 0.005 0.152093" pos="19.4976 11.3187 0.501279" type="box" contype="0" conaffinity="0" rgba="0.59897 0.434736 0.270503 1"/>
    <geom name="box_453" size="0.06 0.008 0.01" pos="19.4976 11.3287 0.501279" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_454" size="0.33206 0.005 0.152093" pos="19.4976 11.3187 0.835464" type="box" contype="0" conaffinity="0" rgba="0.61315 0.445028 0.276906 1"/>
    <geom name="box_455" size="0.06 0.008 0.01" pos="19.4976 11.3287 0.835464" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_456" size="0.13 0.11 0.09" pos="19.3152 10.9972 1.09256" type="box" contype="0" conaffinity="0" rgba="0.118908 0.247725 0.772902 1"/>
    <geom name="box_457" size="0.18 0.18 0.2" pos="18.2009 19.1254 0.2" type="box" contype="0" conaffinity="0" rgba="0.684865 0.342432 0.195676 1"/>
    <geom name="box_458" size="0.16 0.16 0.2" pos="13.4156 15.1747 0.2" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.127228 0.265059 0.826983 1"/>
    <geom name="box_459" size="0.17 0.17 0.012" pos="13.4156 15.1747 0.41" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.100334 0.180601 0.602005 1"/>
    <geom name="capsule_0" size="0.03 0.16" pos="8.51909 7.10559 0.24" quat="0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_1" size="0.03 0.16" pos="6.69986 7.10559 0.24" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_2" size="0.032 0.068" pos="7.57167 7.2377 0.84" type="capsule" contype="0" conaffinity="0" rgba="0.336154 0.172879 0.048022 1"/>
    <geom name="capsule_3" size="0.013 0.035" pos="7.57167 7.2377 0.955" type="capsule" contype="0" conaffinity="0" rgba="0.336154 0.172879 0.048022 1"/>
    <geom name="capsule_4" size="0.03 0.16" pos="3.64358 4.56859 0.24" quat="0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_5" size="0.03 0.16" pos="2.02898 4.56859 0.24" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_6" size="0.03 0.03" pos="2.46675 5.78867 0.96" type="capsule" contype="0" conaffinity="0" rgba="0.8361 0.8361 0.786917 1"/>
    <geom name="capsule_7" size="0.015 0.75" pos="5.45275 10.2874 0.8" quat="0 0 0 1" type="capsule" contype="0" conaffinity="0" rgba="0.787371 0.787371 0.741055 1"/>
    <geom name="capsule_8" size="0.02 0.2" pos="6.28456 3.59968 0.6" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="capsule_9" size="0.03 0.16" pos="6.92815 18.0793 0.24" quat="0 0 0 1" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_10" size="0.03 0.16" pos="6.92815 16.4753 0.24" quat="-1 0 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_11" size="0.03 0.16" pos="6.23077 18.0793 0.24" quat="0 0 0 1" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_12" size="0.03 0.16" pos="6.23077 16.4753 0.24" quat="-1 0 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_13" size="0.03 0.16" pos="5.53338 18.0793 0.24" quat="0 0 0 1" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_14" size="0.03 0.16" pos="5.53338 16.4753 0.24" quat="-1 0 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_15" size="0.03 0.03" pos="6.74692 17.0136 0.96" type="capsule" contype="0" conaffinity="0" rgba="0.121049 0.252186 0.786821 1"/>
    <geom name="capsule_16" size="0.032 0.068" pos="2.19633 19.6418 0.901085" type="capsule" contype="0" conaffinity="0" rgba="0.106921 0.320763 0.128305 1"/>
    <geom name="capsule_17" size="0.013 0.035" pos="2.19633 19.6418 1.01609" type="capsule" contype="0" conaffinity="0" rgba="0.106921 0.320763 0.128305 1"/>
    <geom name="capsule_18" size="0.032 0.068" pos="2.03037 19.716 0.901085" type="capsule" contype="0" conaffinity="0" rgba="0.369374 0.189964 0.0527676 1"/>
    <geom name="capsule_19" size="0.013 0.035" pos="2.03037 19.716 1.01609" type="capsule" contype="0" conaffinity="0" rgba="0.369374 0.189964 0.0527676 1"/>
    <geom name="capsule_20" size="0.02 0.2" pos="6.62489 13.6835 0.6" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="capsule_21" size="0.02 0.2" pos="3.16587 16.339 0.6" quat="0 0 0 1" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="capsule_22" size="0.03 0.03" pos="16.0731 6.61461 0.675" type="capsule" contype="0" conaffinity="0" rgba="0.119724 0.249424 0.778203 1"/>
    <geom name="capsule_23" size="0.03 0.03" pos="12.9918 0.303506 0.678" type="capsule" contype="0" conaffinity="0" rgba="0.896052 0.896052 0.843343 1"/>
    <geom name="capsule_24" size="0.02 0.2" pos="14.5382 1.54406 0.6" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="capsule_25" size="0.02 0.2" pos="11.4756 8.12634 0.6" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="capsule_26" size="0.02 0.2" pos="19.2781 7.52215 0.6" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="capsule_27" size="0.03 0.16" pos="14.2832 13.4122 0.24" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_28" size="0.032 0.068" pos="15.1044 12.7851 0.84" type="capsule" contype="0" conaffinity="0" rgba="0.10439 0.313171 0.125269 1"/>
    <geom name="capsule_29" size="0.013 0.035" pos="15.1044 12.7851 0.955" type="capsule" contype="0" conaffinity="0" rgba="0.10439 0.313171 0.125269 1"/>
    <geom name="capsule_30" size="0.03 0.16" pos="17.6765 13.6769 0.24" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_31" size="0.03 0.16" pos="18.9941 17.2241 0.24" quat="0 0 0 1" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_32" size="0.04 0.02" pos="18.5596 16.8108 0.8" type="capsule" contype="0" conaffinity="0" rgba="0.826157 0.728962 0.19439 1"/>
    <geom name="capsule_33" size="0.03 0.16" pos="14.9139 18.6011 0.24" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_34" size="0.012 0.17" pos="15.5591 18.0181 0.94" type="capsule" contype="0" conaffinity="0" rgba="0.88051 0.88051 0.860943 1"/>
    <geom name="capsule_35" size="0.03 0.16" pos="15.7517 16.3615 0.24" quat="0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_36" size="0.032 0.068" pos="15.0135 16.0276 0.84" type="capsule" contype="0" conaffinity="0" rgba="0.340797 0.175267 0.0486853 1"/>
    <geom name="capsule_37" size="0.013 0.035" pos="15.0135 16.0276 0.955" type="capsule" contype="0" conaffinity="0" rgba="0.340797 0.175267 0.0486853 1"/>
    <geom name="capsule_38" size="0.032 0.068" pos="15.483 16.0306 0.84" type="capsule" contype="0" conaffinity="0" rgba="0.100147 0.300442 0.120177 1"/>
    <geom name="capsule_39" size="0.013 0.035" pos="15.483 16.0306 0.955" type="capsule" contype="0" conaffinity="0" rgba="0.100147 0.300442 0.120177 1"/>
    <geom name="capsule_40" size="0.03 0.16" pos="12.1181 12.227 0.24" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_41" size="0.03 0.03" pos="12.541 12.8908 0.96" type="capsule" contype="0" conaffinity="0" rgba="0.112041 0.233418 0.728263 1"/>
    <geom name="capsule_42" size="0.03 0.16" pos="11.9238 19.0854 0.24" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_43" size="0.032 0.068" pos="12.4397 18.6972 0.84" type="capsule" contype="0" conaffinity="0" rgba="0.331268 0.170366 0.047324 1"/>
    <geom name="capsule_44" size="0.013 0.035" pos="12.4397 18.6972 0.955" type="capsule" contype="0" conaffinity="0" rgba="0.331268 0.170366 0.047324 1"/>
    <geom name="capsule_45" size="0.03 0.03" pos="19.6883 11.0364 1.22256" type="capsule" contype="0" conaffinity="0" rgba="0.128203 0.26709 0.833322 1"/>
    <geom name="capsule_46" size="0.02 0.2" pos="18.2009 19.1254 0.6" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="capsule_47" size="0.06 0.05" pos="12.1045 14.5682 0.55" quat="0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.122224 0.254633 0.794456 1"/>
    <geom name="ellipsoid_0" size="0.26 0.26 0.035" pos="8.51909 7.10559 0.04" quat="0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_1" size="0.26 0.26 0.035" pos="6.69986 7.10559 0.04" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_2" size="0.26 0.26 0.035" pos="3.64358 4.56859 0.04" quat="0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_3" size="0.26 0.26 0.035" pos="2.02898 4.56859 0.04" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_4" size="0.065 0.065 0.1" pos="2.46675 5.78867 0.84" type="ellipsoid" contype="0" conaffinity="0" rgba="0.8361 0.8361 0.786917 1"/>
    <geom name="ellipsoid_5" size="0.18 0.18 0.025" pos="5.45275 10.2874 0.025" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.787371 0.787371 0.741055 1"/>
    <geom name="ellipsoid_6" size="0.2 0.2 0.14" pos="5.45275 10.2874 1.6" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.904078 0.856495 0.713746 1"/>
    <geom name="ellipsoid_7" size="0.15 0.15 0.03" pos="6.28456 3.59968 0.38" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_8" size="0.154653 0.122912 0.149324" pos="6.14317 3.56551 0.842527" type="ellipsoid" contype="0" conaffinity="0" rgba="0.125168 0.31292 0.104307 1"/>
    <geom name="ellipsoid_9" size="0.0999292 0.0881908 0.098727" pos="6.37306 3.66509 1.06361" type="ellipsoid" contype="0" conaffinity="0" rgba="0.11444 0.286099 0.0953664 1"/>
    <geom name="ellipsoid_10" size="0.26 0.26 0.035" pos="6.92815 18.0793 0.04" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_11" size="0.26 0.26 0.035" pos="6.92815 16.4753 0.04" quat="-1 0 0 0" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_12" size="0.26 0.26 0.035" pos="6.23077 18.0793 0.04" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_13" size="0.26 0.26 0.035" pos="6.23077 16.4753 0.04" quat="-1 0 0 0" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_14" size="0.26 0.26 0.035" pos="5.53338 18.0793 0.04" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_15" size="0.26 0.26 0.035" pos="5.53338 16.4753 0.04" quat="-1 0 0 0" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_16" size="0.065 0.065 0.1" pos="6.74692 17.0136 0.84" type="ellipsoid" contype="0" conaffinity="0" rgba="0.121049 0.252186 0.786821 1"/>
    <geom name="ellipsoid_17" size="0.03 0.05 0.015" pos="6.5568 17.3648 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_18" size="0.15 0.15 0.03" pos="6.62489 13.6835 0.38" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_19" size="0.0884069 0.0923672 0.0856951" pos="6.59926 13.6133 0.940189" type="ellipsoid" contype="0" conaffinity="0" rgba="0.172756 0.335915 0.134366 1"/>
    <geom name="ellipsoid_20" size="0.144992 0.121422 0.131901" pos="6.71529 13.5877 0.897157" type="ellipsoid" contype="0" conaffinity="0" rgba="0.103049 0.257622 0.154573 1"/>
    <geom name="ellipsoid_21" size="0.15 0.15 0.03" pos="3.16587 16.339 0.38" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_22" size="0.138985 0.133762 0.0811222" pos="3.04748 16.344 1.08389" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.186077 0.361817 0.144727 1"/>
    <geom name="ellipsoid_23" size="0.111474 0.103515 0.128872" pos="3.19786 16.2788 0.771278" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.0959006 0.239752 0.143851 1"/>
    <geom name="ellipsoid_24" size="0.127321 0.115228 0.0951286" pos="3.13291 16.4411 0.831625" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.103577 0.258943 0.155366 1"/>
    <geom name="ellipsoid_25" size="0.138078 0.133189 0.112202" pos="3.34401 16.3248 0.781252" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.18217 0.35422 0.141688 1"/>
    <geom name="ellipsoid_26" size="0.065 0.065 0.1" pos="16.0731 6.61461 0.555" type="ellipsoid" contype="0" conaffinity="0" rgba="0.119724 0.249424 0.778203 1"/>
    <geom name="ellipsoid_27" size="0.065 0.065 0.1" pos="12.9918 0.303506 0.558" type="ellipsoid" contype="0" conaffinity="0" rgba="0.896052 0.896052 0.843343 1"/>
    <geom name="ellipsoid_28" size="0.18 0.18 0.2" pos="14.5382 1.54406 0.2" type="ellipsoid" contype="0" conaffinity="0" rgba="0.755708 0.377854 0.215917 1"/>
    <geom name="ellipsoid_29" size="0.15 0.15 0.03" pos="14.5382 1.54406 0.38" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_30" size="0.136876 0.0937302 0.140102" pos="14.6222 1.56683 0.911938" type="ellipsoid" contype="0" conaffinity="0" rgba="0.167322 0.325349 0.13014 1"/>
    <geom name="ellipsoid_31" size="0.15 0.15 0.03" pos="11.4756 8.12634 0.38" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_32" size="0.12611 0.0915136 0.152283" pos="11.4454 8.05645 0.822048" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.103276 0.258189 0.154913 1"/>
    <geom name="ellipsoid_33" size="0.140452 0.13299 0.126594" pos="11.575 8.23061 0.950567" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.107701 0.269253 0.161552 1"/>
    <geom name="ellipsoid_34" size="0.18 0.18 0.2" pos="19.2781 7.52215 0.2" type="ellipsoid" contype="0" conaffinity="0" rgba="0.936038 0.936038 0.915238 1"/>
    <geom name="ellipsoid_35" size="0.15 0.15 0.03" pos="19.2781 7.52215 0.38" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_36" size="0.133886 0.100461 0.152093" pos="19.3111 7.47256 0.769254" type="ellipsoid" contype="0" conaffinity="0" rgba="0.187949 0.365456 0.146182 1"/>
    <geom name="ellipsoid_37" size="0.148906 0.112357 0.0918096" pos="19.4235 7.57416 0.953146" type="ellipsoid" contype="0" conaffinity="0" rgba="0.0972697 0.243174 0.145904 1"/>
    <geom name="ellipsoid_38" size="0.133867 0.15019 0.132" pos="19.1408 7.47517 0.761187" type="ellipsoid" contype="0" conaffinity="0" rgba="0.112737 0.281843 0.0939477 1"/>
    <geom name="ellipsoid_39" size="0.0863826 0.110605 0.159431" pos="19.3087 7.6853 0.986544" type="ellipsoid" contype="0" conaffinity="0" rgba="0.0992469 0.248117 0.14887 1"/>
    <geom name="ellipsoid_40" size="0.26 0.26 0.035" pos="14.2832 13.4122 0.04" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_41" size="0.03 0.05 0.015" pos="15.0807 13.0762 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_42" size="0.26 0.26 0.035" pos="17.6765 13.6769 0.04" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_43" size="0.03 0.05 0.015" pos="18.4413 13.3874 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_44" size="0.26 0.26 0.035" pos="18.9941 17.2241 0.04" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_45" size="0.03 0.05 0.015" pos="19.2745 16.9009 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_46" size="0.26 0.26 0.035" pos="14.9139 18.6011 0.04" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_47" size="0.03 0.05 0.015" pos="15.7675 18.7154 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_48" size="0.08 0.08 0.015" pos="15.5591 18.0181 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.88051 0.88051 0.860943 1"/>
    <geom name="ellipsoid_49" size="0.09 0.09 0.05" pos="15.5591 18.0181 1.14" type="ellipsoid" contype="0" conaffinity="0" rgba="0.88051 0.88051 0.860943 1"/>
    <geom name="ellipsoid_50" size="0.26 0.26 0.035" pos="15.7517 16.3615 0.04" quat="0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_51" size="0.03 0.05 0.015" pos="15.4241 16.2353 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_52" size="0.26 0.26 0.035" pos="12.1181 12.227 0.04" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_53" size="0.03 0.05 0.015" pos="12.2999 13.0023 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_54" size="0.065 0.065 0.1" pos="12.541 12.8908 0.84" type="ellipsoid" contype="0" conaffinity="0" rgba="0.112041 0.233418 0.728263 1"/>
    <geom name="ellipsoid_55" size="0.26 0.26 0.035" pos="11.9238 19.0854 0.04" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_56" size="0.03 0.05 0.015" pos="12.6492 18.5378 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.85 0.85 0.85 1"/>
    <geom name="ellipsoid_57" size="0.065 0.065 0.1" pos="19.6883 11.0364 1.10256" type="ellipsoid" contype="0" conaffinity="0" rgba="0.128203 0.26709 0.833322 1"/>
    <geom name="ellipsoid_58" size="0.15 0.15 0.03" pos="18.2009 19.1254 0.38" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_59" size="0.1266 0.120317 0.151798" pos="18.3611 19.1831 0.91512" type="ellipsoid" contype="0" conaffinity="0" rgba="0.111163 0.277907 0.0926358 1"/>
    <geom name="ellipsoid_60" size="0.121207 0.139335 0.12753" pos="18.1733 19.2616 0.661962" type="ellipsoid" contype="0" conaffinity="0" rgba="0.124126 0.310316 0.103439 1"/>
    <geom name="ellipsoid_61" size="0.146109 0.151913 0.0913556" pos="18.3625 19.0464 0.801916" type="ellipsoid" contype="0" conaffinity="0" rgba="0.177301 0.344752 0.137901 1"/>
    <geom name="ellipsoid_62" size="0.156388 0.0957709 0.146781" pos="18.2637 19.1325 0.71133" type="ellipsoid" contype="0" conaffinity="0" rgba="0.181201 0.352336 0.140934 1"/>
    <geom name="ellipsoid_63" size="0.15 0.15 0.25" pos="12.1045 14.5682 0.25" quat="0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.125129 0.260685 0.813336 1"/>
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
    <key name="start" qpos="3.30733 18.5679 1.41492"/>
  </keyframe>
</mujoco>
