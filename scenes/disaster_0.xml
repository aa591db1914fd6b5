<mujoco model="avs_disaster">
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
    <geom name="floor" size="10 10 0.1" pos="10 10 0" type="plane" contype="0" conaffinity="0" rgba="0.52 0.5 0.47 1"/>
    <geom name="box_c_0" size="10 0.06 0.45" pos="10 -0.06 0.45" type="box" conaffinity="2" rgba="0.880508 0.87027 0.819078 1"/>
    <geom name="box_c_1" size="10 0.06 0.2" pos="10 -0.06 2.3" type="box" conaffinity="2" rgba="0.880508 0.87027 0.819078 1"/>
    <geom name="box_c_2" size="0.85 0.06 0.6" pos="0.85 -0.06 1.5" type="box" conaffinity="2" rgba="0.880508 0.87027 0.819078 1"/>
    <geom name="box_c_3" size="0.7 0.06 0.6" pos="4 -0.06 1.5" type="box" conaffinity="2" rgba="0.880508 0.87027 0.819078 1"/>
    <geom name="box_c_4" size="3.7 0.06 0.6" pos="10 -0.06 1.5" type="box" conaffinity="2" rgba="0.880508 0.87027 0.819078 1"/>
    <geom name="box_c_5" size="0.7 0.06 0.6" pos="16 -0.06 1.5" type="box" conaffinity="2" rgba="0.880508 0.87027 0.819078 1"/>
    <geom name="box_c_6" size="0.85 0.06 0.6" pos="19.15 -0.06 1.5" type="box" conaffinity="2" rgba="0.880508 0.87027 0.819078 1"/>
    <geom name="box_c_7" size="10 0.06 0.45" pos="10 20.06 0.45" type="box" conaffinity="2" rgba="0.865499 0.855435 0.805116 1"/>
    <geom name="box_c_8" size="10 0.06 0.2" pos="10 20.06 2.3" type="box" conaffinity="2" rgba="0.865499 0.855435 0.805116 1"/>
    <geom name="box_c_9" size="0.85 0.06 0.6" pos="0.85 20.06 1.5" type="box" conaffinity="2" rgba="0.865499 0.855435 0.805116 1"/>
    <geom name="box_c_10" size="0.7 0.06 0.6" pos="4 20.06 1.5" type="box" conaffinity="2" rgba="0.865499 0.855435 0.805116 1"/>
    <geom name="box_c_11" size="3.7 0.06 0.6" pos="10 20.06 1.5" type="box" conaffinity="2" rgba="0.865499 0.855435 0.805116 1"/>
    <geom name="box_c_12" size="0.7 0.06 0.6" pos="16 20.06 1.5" type="box" conaffinity="2" rgba="0.865499 0.855435 0.805116 1"/>
    <geom name="box_c_13" size="0.85 0.06 0.6" pos="19.15 20.06 1.5" type="box" conaffinity="2" rgba="0.865499 0.855435 0.805116 1"/>
    <geom name="box_c_14" size="0.06 10 1.25" pos="-0.06 10 1.25" type="box" conaffinity="2" rgba="0.814081 0.834433 0.854785 1"/>
    <geom name="box_c_15" size="0.06 10 1.25" pos="20.06 10 1.25" type="box" conaffinity="2" rgba="0.787446 0.807132 0.826818 1"/>
    <geom name="box_c_16" size="0.06 0.823581 0.431599" pos="10.0509 0.823581 0.431599" type="box" conaffinity="2" rgba="0.798374 0.818333 0.838292 1"/>
    <geom name="box_c_17" size="0.06 1.08704 1.25" pos="10.0509 2.7342 1.25" type="box" conaffinity="2" rgba="0.803939 0.824037 0.844136 1"/>
    <geom name="box_c_18" size="0.06 1.09642 0.666316" pos="10.0509 11.2913 0.666316" type="box" conaffinity="2" rgba="0.838568 0.859533 0.880497 1"/>
    <geom name="box_c_19" size="0.06 0.871921 0.688339" pos="10.0509 14.4596 0.688339" type="box" conaffinity="2" rgba="0.791815 0.811611 0.831406 1"/>
    <geom name="box_c_20" size="2.72508 0.06 0.562646" pos="2.84144 8.03177 0.562646" type="box" conaffinity="2" rgba="0.822543 0.843107 0.86367 1"/>
    <geom name="box_c_21" size="0.267474 0.06 1.25" pos="5.834 8.03177 1.25" type="box" conaffinity="2" rgba="0.78983 0.809576 0.829322 1"/>
    <geom name="box_c_22" size="1.19464 0.06 0.510935" pos="11.3056 10.7459 0.510935" type="box" conaffinity="2" rgba="0.828927 0.84965 0.870373 1"/>
    <geom name="box_c_23" size="0.239437 0.06 0.771411" pos="14.9666 10.7459 0.771411" type="box" conaffinity="2" rgba="0.838112 0.859065 0.880018 1"/>
    <geom name="box_c_24" size="0.816341 0.06 0.770341" pos="16.0224 10.7459 0.770341" type="box" conaffinity="2" rgba="0.802067 0.822119 0.842171 1"/>
    <geom name="box_c_25" size="0.129904 0.06 1.25" pos="18.3131 10.7459 1.25" type="box" conaffinity="2" rgba="0.813866 0.834213 0.85456 1"/>
    <geom name="box_c_26" size="0.478381 0.06 0.423951" pos="18.9214 10.7459 0.423951" type="box" conaffinity="2" rgba="0.789729 0.809472 0.829215 1"/>
    <geom name="box_c_27" size="0.529666 0.529666 0.207554" pos="7.86403 10.4649 0.207554" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_28" size="0.786089 0.786089 0.250066" pos="11.1765 17.0986 0.250066" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_29" size="0.710961 0.710961 0.213472" pos="15.4489 13.2449 0.213472" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_30" size="0.904753 0.904753 0.161484" pos="16.9345 16.3955 0.161484" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_31" size="0.500008 0.500008 0.176126" pos="5.18985 12.0998 0.176126" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_32" size="0.562553 0.380716 0.140782" pos="13.7448 9.60362 0.140782" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_33" size="0.373153 0.350024 0.0984401" pos="5.16481 16.6742 0.0984401" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_34" size="0.799793 0.3811 0.0975651" pos="1.80411 10.586 0.0975651" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_35" size="0.814341 0.329576 0.150505" pos="5.017 10.429 0.150505" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_36" size="0.72542 0.390451 0.375" pos="8.88461 19.5102 0.375" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_37" size="0.679051 0.352997 0.375" pos="17.8321 6.62744 0.375" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_38" size="0.792988 0.366536 0.375" pos="7.04466 13.1971 0.375" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_39" size="0.774097 0.416919 0.375" pos="13.0126 4.27234 0.375" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_40" size="0.515451 0.890593 0.17" pos="6.19289 3.40224 0.17" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_41" size="0.45 0.25 0.25" pos="12.1343 1.32696 0.25" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_42" size="0.45 0.25 0.25" pos="14.8006 3.63681 0.25" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_43" size="0.45 0.25 0.25" pos="5.39416 14.9033 0.25" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_44" size="0.45 0.25 0.25" pos="13.6242 13.1911 0.25" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_45" size="0.45 0.25 0.25" pos="18.7752 13.1466 0.25" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_46" size="0.45 0.25 0.25" pos="8.03579 0.87161 0.25" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_47" size="0.511019 0.348134 0.225915" pos="19.3925 18.2837 0.225915" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_48" size="0.536881 0.326933 0.250624" pos="1.6383 2.79353 0.250624" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_49" size="0.573405 0.364793 0.242083" pos="18.8381 16.4265 0.242083" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_50" size="0.92946 0.527356 0.11" pos="13.9759 16.3148 0.11" quat="0.469598 0 0 0.88288" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_51" size="0.12 0.1 0.1" pos="14.8399 16.2091 0.1" quat="0.469598 0 0 0.88288" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_52" size="0.12 0.1 0.1" pos="13.7497 15.4742 0.1" quat="0.469598 0 0 0.88288" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_53" size="0.929228 0.560029 0.11" pos="8.34156 16.5468 0.11" quat="0.942494 0 0 -0.334224" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_54" size="0.12 0.1 0.1" pos="7.46358 16.3706 0.1" quat="0.942494 0 0 -0.334224" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_55" size="0.12 0.1 0.1" pos="8.33303 17.4423 0.1" quat="0.942494 0 0 -0.334224" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_56" size="0.921614 0.840045 0.11" pos="2.52144 5.39426 0.11" quat="0.195865 0 0 -0.980631" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_57" size="0.92811 0.525292 0.11" pos="17.3131 4.15265 0.11" quat="0.47951 0 0 -0.877536" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="target0_0" size="0.1" pos="13.5123 17.0026 0.1" quat="0.469598 0 0 0.88288" contype="0" conaffinity="0" group="2" rgba="0.751489 0.563616 0.415296 1"/>
    <geom name="target0_1" size="0.27 0.19 0.11" pos="13.7247 16.6875 0.11" quat="0.469598 0 0 0.88288" type="ellipsoid" contype="0" conaffinity="0" group="2" rgba="0.186273 0.27941 0.55882 1"/>
    <geom name="target0_2" size="0.13 0.17 0.1" pos="13.9259 16.389 0.1" quat="0.469598 0 0 0.88288" type="ellipsoid" contype="0" conaffinity="0" group="2" rgba="0.155076 0.155076 0.25846 1"/>
    <geom name="target0_3" size="0.075 0.135" pos="14.1998 16.2308 0.075" quat="0.658839 0.25677 0.658839 -0.25677" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.155076 0.155076 0.25846 1"/>
    <geom name="target0_4" size="0.055 0.155" pos="14.4954 15.933 0.055" quat="0.646327 0.286813 0.646327 -0.286813" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.155076 0.155076 0.25846 1"/>
    <geom name="target0_5" size="0.075 0.135" pos="14.0006 16.0903 0.075" quat="-0.612057 -0.354099 -0.612057 0.354099" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.155076 0.155076 0.25846 1"/>
    <geom name="target0_6" size="0.055 0.155" pos="14.2208 15.7328 0.055" quat="-0.622486 -0.335426 -0.622486 0.335426" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.155076 0.155076 0.25846 1"/>
    <geom name="target0_7" size="0.05 0.09" pos="13.8972 16.8803 0.05" quat="0.657255 0.260798 0.657255 -0.260798" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.186273 0.27941 0.55882 1"/>
    <geom name="target0_8" size="0.043 0.087" pos="14.0672 16.6736 0.043" quat="-0.617249 -0.344969 -0.617249 0.344969" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.751489 0.563616 0.415296 1"/>
    <geom name="target0_9" size="0.05 0.09" pos="13.4646 16.5946 0.05" quat="-0.557719 -0.434683 -0.557719 0.434683" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.186273 0.27941 0.55882 1"/>
    <geom name="target0_10" size="0.043 0.087" pos="13.5451 16.3373 0.043" quat="-0.582192 -0.401313 -0.582192 0.401313" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.751489 0.563616 0.415296 1"/>
    <geom name="target0_11" size="0.045" pos="14.1563 16.5288 0.045" quat="0.469598 0 0 0.88288" contype="0" conaffinity="0" group="2" rgba="0.751489 0.563616 0.415296 1"/>
    <geom name="target0_12" size="0.045" pos="13.6056 16.1784 0.045" quat="0.469598 0 0 0.88288" contype="0" conaffinity="0" group="2" rgba="0.751489 0.563616 0.415296 1"/>
    <geom name="target1_0" size="0.1" pos="8.98553 16.0244 0.1" quat="0.942494 0 0 -0.334224" contype="0" conaffinity="0" group="2" rgba="0.904618 0.69666 0.540691 1"/>
    <geom name="target1_1" size="0.27 0.19 0.11" pos="8.69043 16.2638 0.11" quat="0.942494 0 0 -0.334224" type="ellipsoid" contype="0" conaffinity="0" group="2" rgba="0.290137 0.483562 0.290137 1"/>
    <geom name="target1_2" size="0.13 0.17 0.1" pos="8.41086 16.4906 0.1" quat="0.942494 0 0 -0.334224" type="ellipsoid" contype="0" conaffinity="0" group="2" rgba="0.158086 0.158086 0.263477 1"/>
    <geom name="target1_3" size="0.075 0.135" pos="8.1013 16.559 0.075" quat="-0.151467 0.690694 -0.151467 -0.690694" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.158086 0.158086 0.263477 1"/>
    <geom name="target1_4" size="0.055 0.155" pos="7.71803 16.7307 0.055" quat="-0.144168 0.692254 -0.144168 -0.692254" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.158086 0.158086 0.263477 1"/>
    <geom name="target1_5" size="0.075 0.135" pos="8.25421 16.7566 0.075" quat="0.264518 -0.655767 0.264518 0.655767" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.158086 0.158086 0.263477 1"/>
    <geom name="target1_6" size="0.055 0.155" pos="7.93816 17.0325 0.055" quat="-0.231909 0.667996 -0.231909 -0.667996" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.158086 0.158086 0.263477 1"/>
    <geom name="target1_7" size="0.05 0.09" pos="8.58218 16.0301 0.05" quat="-0.163843 0.687863 -0.163843 -0.687863" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.290137 0.483562 0.290137 1"/>
    <geom name="target1_8" size="0.043 0.087" pos="8.34523 16.1592 0.043" quat="-0.186162 0.682161 -0.186162 -0.682161" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.904618 0.69666 0.540691 1"/>
    <geom name="target1_9" size="0.05 0.09" pos="8.89012 16.4122 0.05" quat="0.285894 -0.646734 0.285894 0.646734" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.290137 0.483562 0.290137 1"/>
    <geom name="target1_10" size="0.043 0.087" pos="8.68395 16.5818 0.043" quat="-0.186341 0.682112 -0.186341 -0.682112" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.904618 0.69666 0.540691 1"/>
    <geom name="target1_11" size="0.045" pos="8.1988 16.2456 0.045" quat="0.942494 0 0 -0.334224" contype="0" conaffinity="0" group="2" rgba="0.904618 0.69666 0.540691 1"/>
    <geom name="target1_12" size="0.045" pos="8.53756 16.6683 0.045" quat="0.942494 0 0 -0.334224" contype="0" conaffinity="0" group="2" rgba="0.904618 0.69666 0.540691 1"/>
    <geom name="target2_0" size="0.1" pos="1.76286 5.07865 0.1" quat="0.195865 0 0 -0.980631" contype="0" conaffinity="0" group="2" rgba="0.8654 0.666457 0.51725 1"/>
    <geom name="target2_1" size="0.27 0.19 0.11" pos="2.11371 5.22462 0.11" quat="0.195865 0 0 -0.980631" type="ellipsoid" contype="0" conaffinity="0" group="2" rgba="0.818053 0.818053 0.769933 1"/>
    <geom name="target2_2" size="0.13 0.17 0.1" pos="2.44609 5.36291 0.1" quat="0.195865 0 0 -0.980631" type="ellipsoid" contype="0" conaffinity="0" group="2" rgba="0.184831 0.231039 0.369662 1"/>
    <geom name="target2_3" size="0.075 0.135" pos="2.65315 5.60304 0.075" quat="-0.670618 0.224213 -0.670618 -0.224213" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.184831 0.231039 0.369662 1"/>
    <geom name="target2_4" size="0.055 0.155" pos="2.99659 5.84441 0.055" quat="-0.677592 0.202162 -0.677592 -0.202162" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.184831 0.231039 0.369662 1"/>
    <geom name="target2_5" size="0.075 0.135" pos="2.76288 5.33672 0.075" quat="0.705727 -0.0441474 0.705727 0.0441474" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.184831 0.231039 0.369662 1"/>
    <geom name="target2_6" size="0.055 0.155" pos="3.18124 5.36159 0.055" quat="0.707103 0.00218505 0.707103 -0.00218505" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.184831 0.231039 0.369662 1"/>
    <geom name="target2_7" size="0.05 0.09" pos="1.95872 5.43192 0.05" quat="-0.673717 0.214721 -0.673717 -0.214721" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.818053 0.818053 0.769933 1"/>
    <geom name="target2_8" size="0.043 0.087" pos="2.1828 5.58238 0.043" quat="-0.679219 0.196624 -0.679219 -0.196624" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.8654 0.666457 0.51725 1"/>
    <geom name="target2_9" size="0.05 0.09" pos="2.04793 4.80896 0.05" quat="0.55801 0.434309 0.55801 -0.434309" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.818053 0.818053 0.769933 1"/>
    <geom name="target2_10" size="0.043 0.087" pos="2.1182 4.54829 0.043" quat="0.564824 0.425411 0.564824 -0.425411" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.8654 0.666457 0.51725 1"/>
    <geom name="target2_11" size="0.045" pos="2.32651 5.67319 0.045" quat="0.195865 0 0 -0.980631" contype="0" conaffinity="0" group="2" rgba="0.8654 0.666457 0.51725 1"/>
    <geom name="target2_12" size="0.045" pos="2.16513 4.3849 0.045" quat="0.195865 0 0 -0.980631" contype="0" conaffinity="0" group="2" rgba="0.8654 0.666457 0.51725 1"/>
    <geom name="target3_0" size="0.1" pos="16.8658 3.45573 0.1" quat="0.47951 0 0 -0.877536" contype="0" conaffinity="0" group="2" rgba="0.930277 0.775231 0.668637 1"/>
    <geom name="target3_1" size="0.27 0.19 0.11" pos="17.0711 3.77553 0.11" quat="0.47951 0 0 -0.877536" type="ellipsoid" contype="0" conaffinity="0" group="2" rgba="0.301178 0.501964 0.301178 1"/>
    <geom name="target3_2" size="0.13 0.17 0.1" pos="17.2655 4.0785 0.1" quat="0.47951 0 0 -0.877536" type="ellipsoid" contype="0" conaffinity="0" group="2" rgba="0.358107 0.306949 0.255791 1"/>
    <geom name="target3_3" size="0.075 0.135" pos="17.3141 4.38811 0.075" quat="-0.588761 0.391613 -0.588761 -0.391613" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.358107 0.306949 0.255791 1"/>
    <geom name="target3_4" size="0.055 0.155" pos="17.4608 4.78133 0.055" quat="-0.572638 0.414832 -0.572638 -0.414832" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.358107 0.306949 0.255791 1"/>
    <geom name="target3_5" size="0.075 0.135" pos="17.5125 4.26363 0.075" quat="0.63442 -0.312269 0.63442 0.312269" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.358107 0.306949 0.255791 1"/>
    <geom name="target3_6" size="0.055 0.155" pos="17.7787 4.58831 0.055" quat="0.643666 -0.292736 0.643666 0.292736" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.358107 0.306949 0.255791 1"/>
    <geom name="target3_7" size="0.05 0.09" pos="16.8261 3.85746 0.05" quat="-0.579826 0.404724 -0.579826 -0.404724" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.301178 0.501964 0.301178 1"/>
    <geom name="target3_8" size="0.043 0.087" pos="16.9447 4.09821 0.043" quat="0.62068 -0.338758 0.62068 0.338758" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.930277 0.775231 0.668637 1"/>
    <geom name="target3_9" size="0.05 0.09" pos="17.256 3.57773 0.05" quat="0.665193 -0.239829 0.665193 0.239829" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.301178 0.501964 0.301178 1"/>
    <geom name="target3_10" size="0.043 0.087" pos="17.4424 3.77054 0.043" quat="0.633503 -0.314124 0.633503 0.314124" type="capsule" contype="0" conaffinity="0" group="2" rgba="0.930277 0.775231 0.668637 1"/>
    <geom name="target3_11" size="0.045" pos="17.0367 4.24119 0.045" quat="0.47951 0 0 -0.877536" contype="0" conaffinity="0" group="2" rgba="0.930277 0.775231 0.668637 1"/>
    <geom name="target3_12" size="0.045" pos="17.5453 3.90586 0.045" quat="0.47951 0 0 -0.877536" contype="0" conaffinity="0" group="2" rgba="0.930277 0.775231 0.668637 1"/>
    <geom name="box_0" size="0.157763 0.189508 0.0746473" pos="7.5487 10.6114 0.212759" quat="0.330945 0.44862 -0.615712 -0.556879" type="box" contype="0" conaffinity="0" rgba="0.701693 0.680102 0.647717 1"/>
    <geom name="box_1" size="0.0832905 0.11889 0.100875" pos="7.85778 10.6213 0.292378" quat="-0.360878 0.299588 -0.66514 0.581037" type="box" contype="0" conaffinity="0" rgba="0.843711 0.744451 0.615413 1"/>
    <geom name="box_2" size="0.120464 0.114804 0.129569" pos="8.23738 10.3439 0.209521" quat="-0.437488 -0.229531 0.842051 0.216493" type="box" contype="0" conaffinity="0" rgba="0.86073 0.721902 0.601585 1"/>
    <geom name="box_3" size="0.171226 0.115491 0.0770569" pos="8.14845 10.1597 0.203662" quat="-0.791805 -0.240018 0.521937 -0.207407" type="box" contype="0" conaffinity="0" rgba="0.497074 0.497074 0.497074 1"/>
    <geom name="box_4" size="0.0684281 0.136682 0.0565569" pos="7.55097 10.2295 0.108163" quat="0.995558 0.0678366 -0.0639338 -0.0131998" type="box" contype="0" conaffinity="0" rgba="0.535715 0.535715 0.535715 1"/>
    <geom name="box_5" size="0.139015 0.121005 0.0946512" pos="8.21571 10.6561 0.196256" quat="0.71316 -0.0644094 0.625677 -0.309487" type="box" contype="0" conaffinity="0" rgba="1 0.841708 0.701423 1"/>
    <geom name="box_6" size="0.1095 0.0732659 0.202232" pos="7.5522 10.5129 0.167839" quat="-0.612776 0.227916 -0.680601 0.330669" type="box" contype="0" conaffinity="0" rgba="0.58393 0.424676 0.297274 1"/>
    <geom name="box_7" size="0.21619 0.168104 0.122244" pos="7.7417 10.3151 0.263541" quat="-0.601108 0.79049 -0.0982782 0.0643211" type="box" contype="0" conaffinity="0" rgba="0.432666 0.317288 0.211526 1"/>
    <geom name="box_8" size="0.175735 0.153054 0.149341" pos="7.79334 10.1994 0.250246" quat="-0.788482 -0.00248175 0.571703 0.226817" type="box" contype="0" conaffinity="0" rgba="0.560337 0.407518 0.285262 1"/>
    <geom name="box_9" size="0.102276 0.125393 0.0667899" pos="7.95333 10.132 0.163825" quat="-0.166886 -0.440362 0.480196 -0.740028" type="box" contype="0" conaffinity="0" rgba="0.651195 0.631159 0.601103 1"/>
    <geom name="box_10" size="0.240003 0.222461 0.187438" pos="7.83104 10.2787 0.362438" quat="-0.231644 -0.266626 0.289081 -0.889766" type="box" contype="0" conaffinity="0" rgba="0.925366 0.712638 0.553092 1"/>
    <geom name="box_11" size="0.0585599 0.146641 0.23079" pos="7.72059 10.6053 0.257773" quat="0.590712 0.803196 -0.0671899 0.0376999" type="box" contype="0" conaffinity="0" rgba="0.368812 0.359107 0.349401 1"/>
    <geom name="box_12" size="0.155767 0.161445 0.104505" pos="11.491 16.5977 0.136125" quat="0.0209751 -0.172013 0.979802 -0.0998023" type="box" contype="0" conaffinity="0" rgba="0.708329 0.531247 0.391445 1"/>
    <geom name="box_13" size="0.109388 0.111718 0.0557229" pos="11.7564 16.8866 0.162557" quat="-0.751505 -0.422545 -0.483055 -0.152822" type="box" contype="0" conaffinity="0" rgba="0.81197 0.62531 0.485315 1"/>
    <geom name="box_14" size="0.155642 0.0870515 0.12796" pos="11.2553 17.6484 0.169968" quat="0.845424 0.115621 0.148647 0.499794" type="box" contype="0" conaffinity="0" rgba="0.908103 0.801267 0.662381 1"/>
    <geom name="box_15" size="0.0976403 0.170851 0.0570099" pos="11.2243 16.4958 0.197934" quat="0.634742 0.453672 0.615467 0.111734" type="box" contype="0" conaffinity="0" rgba="0.771976 0.578982 0.426619 1"/>
    <geom name="box_16" size="0.0679494 0.0771167 0.180312" pos="11.4819 16.7371 0.199086" quat="-0.468844 0.396022 0.772214 0.164432" type="box" contype="0" conaffinity="0" rgba="0.826036 0.636143 0.493723 1"/>
    <geom name="box_17" size="0.168804 0.0839979 0.103637" pos="11.4636 16.5723 0.159217" quat="-0.215918 -0.464884 -0.833366 -0.206795" type="box" contype="0" conaffinity="0" rgba="0.414327 0.30384 0.20256 1"/>
    <geom name="box_18" size="0.199094 0.120447 0.0651188" pos="10.9733 17.3315 0.303441" quat="-0.627327 -0.444031 -0.242515 -0.592017" type="box" contype="0" conaffinity="0" rgba="0.764702 0.669114 0.525733 1"/>
    <geom name="box_19" size="0.0739638 0.0663426 0.171237" pos="11.5951 16.6319 0.143692" quat="-0.394754 0.606336 0.588749 0.360418" type="box" contype="0" conaffinity="0" rgba="0.806757 0.705913 0.554646 1"/>
    <geom name="box_20" size="0.172132 0.15225 0.0954413" pos="11.5797 17.0861 0.243513" quat="0.246012 0.10593 -0.830203 0.488897" type="box" contype="0" conaffinity="0" rgba="0.879107 0.737316 0.61443 1"/>
    <geom name="box_21" size="0.10599 0.221783 0.243464" pos="10.9976 17.3125 0.336504" quat="0.259021 0.0511791 -0.871048 -0.414203" type="box" contype="0" conaffinity="0" rgba="0.38784 0.377634 0.367427 1"/>
    <geom name="box_22" size="0.163927 0.0510859 0.155003" pos="11.1098 16.7402 0.26817" quat="-0.352995 0.829655 -0.219897 0.372442" type="box" contype="0" conaffinity="0" rgba="0.47543 0.348648 0.232432 1"/>
    <geom name="box_23" size="0.121467 0.0707756 0.126357" pos="10.9795 16.5802 0.177641" quat="-0.369057 -0.0516745 0.927968 -0.00162014" type="box" contype="0" conaffinity="0" rgba="0.381787 0.37174 0.361693 1"/>
    <geom name="box_24" size="0.226426 0.169048 0.16272" pos="15.6238 13.0232 0.270063" quat="0.473319 -0.647481 -0.276351 -0.529497" type="box" contype="0" conaffinity="0" rgba="0.814234 0.718442 0.593912 1"/>
    <geom name="box_25" size="0.143354 0.1082 0.155704" pos="15.7457 13.3025 0.245359" quat="0.372602 -0.261084 0.139805 0.879464" type="box" contype="0" conaffinity="0" rgba="0.675018 0.654249 0.623094 1"/>
    <geom name="box_26" size="0.144641 0.136728 0.101995" pos="15.8006 13.6524 0.124434" quat="0.110171 0.0597854 -0.0262567 0.991765" type="box" contype="0" conaffinity="0" rgba="0.626714 0.60743 0.578505 1"/>
    <geom name="box_27" size="0.245953 0.169087 0.240094" pos="15.3782 13.2419 0.384454" quat="-0.8687 9.31609e-05 -0.471772 0.150968" type="box" contype="0" conaffinity="0" rgba="0.516854 0.516854 0.516854 1"/>
    <geom name="box_28" size="0.152149 0.232476 0.26892" pos="15.503 13.2063 0.387055" quat="0.24224 -0.355492 -0.892834 0.13339" type="box" contype="0" conaffinity="0" rgba="0.699079 0.677568 0.645303 1"/>
    <geom name="box_29" size="0.136604 0.152005 0.0467847" pos="15.1475 12.9818 0.186723" quat="0.465565 -0.0339114 -0.867319 0.172792" type="box" contype="0" conaffinity="0" rgba="0.613504 0.594627 0.566311 1"/>
    <geom name="box_30" size="0.0638488 0.159504 0.0644394" pos="15.6303 13.6779 0.159059" quat="-0.122221 -0.661924 0.668815 0.315602" type="box" contype="0" conaffinity="0" rgba="0.703891 0.527919 0.388993 1"/>
    <geom name="box_31" size="0.106785 0.144384 0.0825434" pos="15.7261 13.7136 0.144986" quat="-0.114788 0.273526 0.040906 -0.954114" type="box" contype="0" conaffinity="0" rgba="0.937789 0.722205 0.560518 1"/>
    <geom name="box_32" size="0.123238 0.13609 0.100677" pos="17.3958 16.2677 0.203606" quat="-0.48076 0.517207 0.0146638 0.707921" type="box" contype="0" conaffinity="0" rgba="0.688585 0.667398 0.635617 1"/>
    <geom name="box_33" size="0.167823 0.126567 0.0698056" pos="16.679 16.6908 0.214117" quat="-0.119169 -0.284069 0.415789 -0.8557" type="box" contype="0" conaffinity="0" rgba="0.733981 0.550486 0.405621 1"/>
    <geom name="box_34" size="0.104031 0.237209 0.22052" pos="17.0884 16.7188 0.271856" quat="-0.173572 -0.100009 -0.0683843 -0.977341" type="box" contype="0" conaffinity="0" rgba="0.881763 0.739544 0.616286 1"/>
    <geom name="box_35" size="0.162301 0.189502 0.221121" pos="17.1783 16.1912 0.30653" quat="-0.975715 -0.16754 -0.141028 -0.00457868" type="box" contype="0" conaffinity="0" rgba="0.463247 0.463247 0.463247 1"/>
    <geom name="box_36" size="0.148127 0.191922 0.258478" pos="17.0178 16.4579 0.295544" quat="0.254896 0.368941 0.463198 -0.764434" type="box" contype="0" conaffinity="0" rgba="0.514976 0.374528 0.26217 1"/>
    <geom name="box_37" size="0.0611435 0.16483 0.0584871" pos="17.1355 16.5805 0.225451" quat="-0.772262 0.522589 -0.357636 -0.0510851" type="box" contype="0" conaffinity="0" rgba="0.435885 0.319649 0.213099 1"/>
    <geom name="box_38" size="0.100329 0.0415463 0.0459149" pos="16.3455 16.618 0.0981891" quat="0.374589 0.280212 0.306756 0.828894" type="box" contype="0" conaffinity="0" rgba="0.902984 0.695402 0.539715 1"/>
    <geom name="box_39" size="0.135982 0.0911272 0.197601" pos="17.2272 16.7272 0.210532" quat="0.817329 0.304062 -0.166116 -0.460354" type="box" contype="0" conaffinity="0" rgba="0.604616 0.586013 0.558107 1"/>
    <geom name="box_40" size="0.149662 0.055446 0.0603783" pos="17.3338 16.5474 0.17045" quat="0.0786861 0.282017 -0.945749 -0.14083" type="box" contype="0" conaffinity="0" rgba="0.539438 0.392319 0.274623 1"/>
    <geom name="box_41" size="0.0484609 0.143207 0.0680987" pos="16.8892 16.7627 0.190871" quat="-0.124539 0.388202 0.858116 -0.31213" type="box" contype="0" conaffinity="0" rgba="0.986003 0.826971 0.689142 1"/>
    <geom name="box_42" size="0.18657 0.0396322 0.0839178" pos="16.7714 15.7804 0.203045" quat="-0.63327 0.142317 0.570246 0.503523" type="box" contype="0" conaffinity="0" rgba="0.761884 0.571413 0.421041 1"/>
    <geom name="box_43" size="0.182136 0.142538 0.146065" pos="16.8771 16.0461 0.237198" quat="-0.12038 -0.555334 0.165007 -0.806154" type="box" contype="0" conaffinity="0" rgba="0.492458 0.492458 0.492458 1"/>
    <geom name="box_44" size="0.160138 0.0738692 0.0911436" pos="16.586 16.1928 0.179062" quat="-0.480522 -0.824528 0.298746 0.00195288" type="box" contype="0" conaffinity="0" rgba="0.827537 0.73018 0.603616 1"/>
    <geom name="box_45" size="0.075772 0.120167 0.0512227" pos="4.88389 12.1487 0.133969" quat="0.703018 0.706179 0.0355042 0.0762679" type="box" contype="0" conaffinity="0" rgba="0.376506 0.366598 0.35669 1"/>
    <geom name="box_46" size="0.154076 0.0952965 0.0438844" pos="4.98008 11.8989 0.147659" quat="0.229382 -0.640984 0.731248 0.042423" type="box" contype="0" conaffinity="0" rgba="0.717383 0.538037 0.396449 1"/>
    <geom name="box_47" size="0.139338 0.186882 0.218017" pos="5.04633 11.9746 0.285337" quat="-0.75504 0.0861637 -0.458283 -0.460941" type="box" contype="0" conaffinity="0" rgba="0.744597 0.651523 0.511911 1"/>
    <geom name="box_48" size="0.0688387 0.128268 0.141239" pos="4.80698 11.9867 0.192335" quat="-0.748629 0.521729 0.0648676 0.403913" type="box" contype="0" conaffinity="0" rgba="0.648564 0.628608 0.598674 1"/>
    <geom name="box_49" size="0.0628381 0.130712 0.172143" pos="5.34266 12.1231 0.243347" quat="0.181046 0.93662 -0.170408 0.246832" type="box" contype="0" conaffinity="0" rgba="0.513872 0.373725 0.261608 1"/>
    <geom name="box_50" size="0.0761001 0.183994 0.177361" pos="5.21651 11.767 0.205652" quat="0.921728 -0.0770666 -0.0223708 0.379445" type="box" contype="0" conaffinity="0" rgba="0.526931 0.526931 0.526931 1"/>
    <geom name="box_51" size="0.208051 0.0696691 0.0756181" pos="5.36185 12.1235 0.229926" quat="-0.757324 0.477386 0.340084 0.287932" type="box" contype="0" conaffinity="0" rgba="0.503124 0.503124 0.503124 1"/>
    <geom name="box_52" size="0.178808 0.202182 0.216147" pos="4.99964 11.9961 0.2722" quat="0.419499 0.428347 0.281609 -0.749157" type="box" contype="0" conaffinity="0" rgba="0.929923 0.779935 0.649946 1"/>
    <geom name="box_53" size="0.178053 0.172092 0.120037" pos="5.39495 12.3711 0.154862" quat="-0.0578721 -0.99723 -0.00987777 0.0456695" type="box" contype="0" conaffinity="0" rgba="0.674131 0.653388 0.622275 1"/>
    <geom name="box_54" size="0.206713 0.163642 0.188807" pos="5.15882 12.0471 0.309196" quat="0.0798982 -0.113492 -0.437091 -0.888643" type="box" contype="0" conaffinity="0" rgba="0.913351 0.766037 0.638364 1"/>
    <geom name="box_55" size="0.128696 0.0965418 0.161182" pos="5.09571 11.9607 0.233952" quat="-0.471879 0.766418 0.339943 0.272714" type="box" contype="0" conaffinity="0" rgba="0.742636 0.649807 0.510562 1"/>
    <geom name="box_56" size="0.512553 0.06 0.330716" pos="13.7448 9.60362 0.140782" quat="0 0 0.612362 0.790578" type="box" contype="0" conaffinity="0" rgba="0.394615 0.38423 0.373846 1"/>
    <geom name="box_57" size="0.323153 0.06 0.300024" pos="5.16481 16.6742 0.0984401" quat="0.751604 0.659615 0 0" type="box" contype="0" conaffinity="0" rgba="0.845121 0.835294 0.786159 1"/>
    <geom name="box_58" size="0.749793 0.06 0.3311" pos="1.80411 10.586 0.0975651" quat="0 0 0.665338 0.746542" type="box" contype="0" conaffinity="0" rgba="0.620256 0.601172 0.572544 1"/>
    <geom name="box_59" size="0.764341 0.06 0.279576" pos="5.017 10.429 0.150505" quat="0.817378 0.576101 0 0" type="box" contype="0" conaffinity="0" rgba="0.517712 0.517712 0.517712 1"/>
    <geom name="box_60" size="0.72542 0.390451 0.015" pos="8.88461 19.5102 0.015" type="box" contype="0" conaffinity="0" rgba="0.527557 0.537149 0.556333 1"/>
    <geom name="box_61" size="0.025 0.025 0.355" pos="8.19919 19.1598 0.385" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_62" size="0.025 0.025 0.355" pos="8.19919 19.8607 0.385" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_63" size="0.025 0.025 0.355" pos="9.57003 19.8607 0.385" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_64" size="0.679051 0.352997 0.015" pos="17.8321 6.62744 0.015" type="box" contype="0" conaffinity="0" rgba="0.546329 0.377463 0.218531 1"/>
    <geom name="box_65" size="0.025 0.025 0.355" pos="18.4711 6.94043 0.385" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_66" size="0.792988 0.366536 0.015" pos="7.04466 13.1971 0.015" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.912513 0.912513 0.892676 1"/>
    <geom name="box_67" size="0.025 0.025 0.355" pos="7.3712 12.4441 0.385" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_68" size="0.025 0.025 0.355" pos="6.71813 12.4441 0.385" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_69" size="0.025 0.025 0.355" pos="7.3712 13.9501 0.385" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_70" size="0.774097 0.416919 0.015" pos="13.0126 4.27234 0.015" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.950293 0.950293 0.929634 1"/>
    <geom name="box_71" size="0.025 0.025 0.355" pos="12.6357 5.00644 0.385" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_72" size="0.025 0.025 0.355" pos="13.3895 5.00644 0.385" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_73" size="0.025 0.025 0.355" pos="12.6357 3.53824 0.385" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_74" size="0.515451 0.890593 0.17" pos="6.19289 3.40224 0.17" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.445109 0.296739 0.178043 1"/>
    <geom name="box_75" size="0.105578 0.0872617 0.0124148" pos="7.35731 3.42347 0.0124148" quat="0.614329 0 0 0.78905" type="box" contype="0" conaffinity="0" rgba="0.211765 0.317648 0.635296 1"/>
    <geom name="box_76" size="0.100716 0.0758242 0.0242579" pos="7.40427 3.83046 0.0242579" quat="0.760469 0 0 0.649375" type="box" contype="0" conaffinity="0" rgba="0.512727 0.372892 0.261025 1"/>
    <geom name="box_77" size="0.0893048 0.0702108 0.0281023" pos="4.97847 4.47064 0.0281023" quat="0.923202 0 0 0.384316" type="box" contype="0" conaffinity="0" rgba="0.467106 0.467106 0.467106 1"/>
    <geom name="box_78" size="0.0878337 0.0623824 0.0219193" pos="5.09671 3.08567 0.0219193" quat="0.0105357 0 0 0.999944" type="box" contype="0" conaffinity="0" rgba="0.66285 0.142039 0.142039 1"/>
    <geom name="box_79" size="0.107632 0.0897984 0.0207982" pos="4.97964 3.28697 0.0207982" quat="0.939401 0 0 -0.34282" type="box" contype="0" conaffinity="0" rgba="0.203061 0.304591 0.609182 1"/>
    <geom name="box_80" size="0.0950816 0.0825198 0.0163499" pos="4.9782 3.7722 0.0163499" quat="0.985973 0 0 0.166907" type="box" contype="0" conaffinity="0" rgba="0.930646 0.716704 0.556248 1"/>
    <geom name="box_81" size="0.0805184 0.0833341 0.0201303" pos="4.97609 3.24996 0.0201303" quat="0.858027 0 0 -0.513604" type="box" contype="0" conaffinity="0" rgba="0.485674 0.356161 0.237441 1"/>
    <geom name="box_82" size="0.0875443 0.0658468 0.0196509" pos="4.98292 4.13296 0.0196509" quat="-0.133917 0 0 0.990992" type="box" contype="0" conaffinity="0" rgba="0.213355 0.320033 0.640066 1"/>
    <geom name="box_83" size="0.0815591 0.0667997 0.018524" pos="5.02133 3.77405 0.018524" quat="0.808176 0 0 -0.588941" type="box" contype="0" conaffinity="0" rgba="0.533556 0.388041 0.271629 1"/>
    <geom name="box_84" size="0.0941202 0.0634323 0.0225316" pos="4.96606 3.64223 0.0225316" quat="0.96889 0 0 -0.24749" type="box" contype="0" conaffinity="0" rgba="0.754481 0.538915 0.409575 1"/>
    <geom name="box_85" size="0.04 0.22 0.23" pos="12.0843 1.32696 0.23" type="box" contype="0" conaffinity="0" rgba="0.431052 0.431052 0.459789 1"/>
    <geom name="box_86" size="0.22 0.22 0.03" pos="12.4043 1.32696 0.03" type="box" contype="0" conaffinity="0" rgba="0.431052 0.431052 0.459789 1"/>
    <geom name="box_87" size="0.04 0.22 0.23" pos="14.8006 3.68681 0.23" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.429226 0.429226 0.457841 1"/>
    <geom name="box_88" size="0.22 0.22 0.03" pos="14.8006 3.36681 0.03" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.429226 0.429226 0.457841 1"/>
    <geom name="box_89" size="0.04 0.22 0.23" pos="5.39416 14.8533 0.23" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.127743 0.127743 0.138389 1"/>
    <geom name="box_90" size="0.22 0.22 0.03" pos="5.39416 15.1733 0.03" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.127743 0.127743 0.138389 1"/>
    <geom name="box_91" size="0.04 0.22 0.23" pos="13.6242 13.1411 0.23" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.126015 0.262532 0.735088 1"/>
    <geom name="box_92" size="0.22 0.22 0.03" pos="13.6242 13.4611 0.03" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.126015 0.262532 0.735088 1"/>
    <geom name="box_93" size="0.04 0.22 0.23" pos="18.7252 13.1466 0.23" type="box" contype="0" conaffinity="0" rgba="0.119465 0.119465 0.12942 1"/>
    <geom name="box_94" size="0.22 0.22 0.03" pos="19.0452 13.1466 0.03" type="box" contype="0" conaffinity="0" rgba="0.119465 0.119465 0.12942 1"/>
    <geom name="box_95" size="0.04 0.22 0.23" pos="8.08579 0.87161 0.23" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.463142 0.463142 0.494018 1"/>
    <geom name="box_96" size="0.22 0.22 0.03" pos="7.76579 0.87161 0.03" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.463142 0.463142 0.494018 1"/>
    <geom name="box_97" size="0.411019 0.348134 0.225915" pos="19.3925 18.3337 0.225915" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.665954 0.483354 0.300754 1"/>
    <geom name="box_98" size="0.12 0.298134 0.1" pos="19.3925 17.8027 0.1" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.6512 0.472645 0.29409 1"/>
    <geom name="box_99" size="0.436881 0.326933 0.250624" pos="1.6883 2.79353 0.250624" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.644346 0.644346 0.665824 1"/>
    <geom name="box_100" size="0.12 0.276933 0.1" pos="1.13142 2.79353 0.1" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.645372 0.645372 0.666884 1"/>
    <geom name="box_101" size="0.473405 0.364793 0.242083" pos="18.8381 16.3765 0.242083" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.638853 0.638853 0.660148 1"/>
    <geom name="box_102" size="0.12 0.314793 0.1" pos="18.8381 16.9699 0.1" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.663881 0.663881 0.68601 1"/>
    <geom name="box_103" size="0.12 0.1 0.1" pos="14.8399 16.2091 0.1" quat="0.469598 0 0 0.88288" type="box" contype="0" conaffinity="0" rgba="0.863166 0.75527 0.593426 1"/>
    <geom name="box_104" size="0.12 0.1 0.1" pos="13.7497 15.4742 0.1" quat="0.469598 0 0 0.88288" type="box" contype="0" conaffinity="0" rgba="0.615503 0.596564 0.568157 1"/>
    <geom name="box_105" size="0.13 0.757356 0.02" pos="14.2948 15.8417 0.22" quat="0.469598 0 0 0.88288" type="box" contype="0" conaffinity="0" rgba="0.517155 0.357307 0.206862 1"/>
    <geom name="box_106" size="0.12 0.1 0.1" pos="7.46358 16.3706 0.1" quat="0.942494 0 0 -0.334224" type="box" contype="0" conaffinity="0" rgba="0.809651 0.623524 0.483929 1"/>
    <geom name="box_107" size="0.12 0.1 0.1" pos="8.33303 17.4423 0.1" quat="0.942494 0 0 -0.334224" type="box" contype="0" conaffinity="0" rgba="0.653207 0.633108 0.60296 1"/>
    <geom name="box_108" size="0.13 0.790029 0.02" pos="7.89831 16.9064 0.22" quat="0.942494 0 0 -0.334224" type="box" contype="0" conaffinity="0" rgba="0.568734 0.392944 0.227494 1"/>
    <geom name="box_109" size="0.0537928 0.0468961 0.0721657" pos="12.5129 8.12201 0.0711618" quat="0.59896 0.290255 0.589315 -0.457937" type="box" contype="0" conaffinity="0" rgba="0.851236 0.744832 0.585225 1"/>
    <geom name="box_110" size="0.0633127 0.0201548 0.0610847" pos="19.1954 3.78811 0.0518537" quat="0.232854 -0.30485 -0.799521 0.462181" type="box" contype="0" conaffinity="0" rgba="0.353452 0.344151 0.33485 1"/>
    <geom name="box_111" size="0.0650023 0.0771861 0.0236606" pos="3.76804 18.2226 0.079071" quat="-0.0832914 -0.0605111 -0.913555 -0.393469" type="box" contype="0" conaffinity="0" rgba="0.761473 0.666289 0.523513 1"/>
    <geom name="box_112" size="0.0618899 0.0436753 0.0502966" pos="4.18886 7.60689 0.0873852" quat="0.922864 0.10373 0.346466 0.132373" type="box" contype="0" conaffinity="0" rgba="0.832099 0.728086 0.572068 1"/>
    <geom name="box_113" size="0.0580253 0.0405447 0.0355139" pos="9.61234 10.3472 0.0730586" quat="0.00519208 -0.725255 -0.592721 0.350229" type="box" contype="0" conaffinity="0" rgba="0.527568 0.383686 0.26858 1"/>
    <geom name="box_114" size="0.0706754 0.0654566 0.0459177" pos="16.2857 18.3058 0.099353" quat="0.759376 0.319949 -0.566454 0.0105615" type="box" contype="0" conaffinity="0" rgba="0.68188 0.487057 0.370163 1"/>
    <geom name="box_115" size="0.0505345 0.0651438 0.0750273" pos="1.44892 7.56956 0.108295" quat="0.640255 0.323631 -0.163436 -0.677219" type="box" contype="0" conaffinity="0" rgba="0.819035 0.716655 0.563086 1"/>
    <geom name="box_116" size="0.0220233 0.0247825 0.0345529" pos="1.64275 9.33433 0.0420155" quat="0.438197 -0.831615 -0.255886 0.225659" type="box" contype="0" conaffinity="0" rgba="0.445528 0.326721 0.217814 1"/>
    <geom name="box_117" size="0.0350618 0.0503918 0.0743633" pos="18.6425 9.18658 0.0810073" quat="0.422957 0.157711 -0.834532 0.315897" type="box" contype="0" conaffinity="0" rgba="0.476549 0.476549 0.476549 1"/>
    <geom name="box_118" size="0.0211135 0.0376792 0.056266" pos="15.4106 0.494219 0.0449827" quat="-0.164642 0.788262 0.0438327 -0.591282" type="box" contype="0" conaffinity="0" rgba="0.352114 0.342848 0.333581 1"/>
    <geom name="box_119" size="0.0460426 0.0286539 0.0564165" pos="3.4659 1.31488 0.0623372" quat="-0.0936348 -0.0829662 0.855444 -0.502558" type="box" contype="0" conaffinity="0" rgba="0.582125 0.423364 0.296355 1"/>
    <geom name="box_120" size="0.0588528 0.0511346 0.0513987" pos="11.4034 5.32836 0.0879735" quat="-0.911436 0.089338 0.389426 -0.0982341" type="box" contype="0" conaffinity="0" rgba="0.858827 0.757789 0.626439 1"/>
    <geom name="box_121" size="0.0687607 0.0767383 0.03634" pos="10.4783 10.0762 0.10741" quat="0.767458 0.527452 0.36366 -0.0235309" type="box" contype="0" conaffinity="0" rgba="0.639295 0.619624 0.590118 1"/>
    <geom name="box_122" size="0.0210393 0.0436972 0.0484188" pos="4.12938 1.33628 0.0601609" quat="0.763225 0.533568 0.209279 -0.298321" type="box" contype="0" conaffinity="0" rgba="0.958383 0.803805 0.669838 1"/>
    <geom name="box_123" size="0.0201589 0.0213716 0.0382308" pos="19.3778 9.33876 0.0383733" quat="0.467365 0.832762 -0.254513 -0.152646" type="box" contype="0" conaffinity="0" rgba="0.38177 0.371723 0.361676 1"/>
    <geom name="box_124" size="0.058632 0.0392892 0.0414317" pos="5.08877 6.88363 0.0598314" quat="0.426377 0.608888 0.350071 0.570007" type="box" contype="0" conaffinity="0" rgba="0.671031 0.650384 0.619414 1"/>
    <geom name="box_125" size="0.0437017 0.0484166 0.0203258" pos="8.60155 7.69392 0.05391" quat="-0.0886146 -0.0404314 0.561026 0.822048" type="box" contype="0" conaffinity="0" rgba="0.700469 0.525352 0.387101 1"/>
    <geom name="box_126" size="0.0745403 0.0328789 0.0587882" pos="14.2858 14.6364 0.0900242" quat="-0.238696 -0.469913 -0.846797 0.0716942" type="box" contype="0" conaffinity="0" rgba="0.668967 0.648383 0.617508 1"/>
    <geom name="box_127" size="0.033714 0.0323686 0.0226754" pos="12.499 6.66057 0.0427929" quat="0.272951 -0.672392 0.474911 0.497841" type="box" contype="0" conaffinity="0" rgba="0.981857 0.823493 0.686244 1"/>
    <geom name="box_128" size="0.0568375 0.05187 0.0357144" pos="9.14914 9.6725 0.0566947" quat="0.434485 -0.114891 0.218169 -0.866271" type="box" contype="0" conaffinity="0" rgba="0.721444 0.541083 0.398693 1"/>
    <geom name="box_129" size="0.0702141 0.0495209 0.0714781" pos="10.5205 4.26787 0.0903673" quat="0.575954 0.0408048 -0.731051 0.363562" type="box" contype="0" conaffinity="0" rgba="0.732265 0.549199 0.404673 1"/>
    <geom name="box_130" size="0.0681341 0.0240236 0.0611618" pos="9.31766 0.830582 0.0887986" quat="0.11272 0.278781 0.0180755 -0.953545" type="box" contype="0" conaffinity="0" rgba="0.390669 0.380388 0.370107 1"/>
    <geom name="box_131" size="0.0276977 0.0578243 0.0349502" pos="0.571087 5.70808 0.0522994" quat="0.708591 -0.138259 0.554155 0.414362" type="box" contype="0" conaffinity="0" rgba="0.431781 0.31664 0.211093 1"/>
    <geom name="box_132" size="0.0766661 0.0529555 0.0770672" pos="9.16979 10.7894 0.0929566" quat="-0.559889 0.119785 -0.705058 0.418413" type="box" contype="0" conaffinity="0" rgba="0.909055 0.802107 0.663075 1"/>
    <geom name="box_133" size="0.0384721 0.052505 0.0203839" pos="8.8224 7.7092 0.0479017" quat="0.283545 0.943246 -0.17186 -0.0187937" type="box" contype="0" conaffinity="0" rgba="0.67729 0.483779 0.367672 1"/>
    <geom name="box_134" size="0.0419453 0.0416643 0.042939" pos="8.4203 8.71864 0.0707625" quat="-0.104739 0.460763 0.185413 -0.861597" type="box" contype="0" conaffinity="0" rgba="0.538262 0.391463 0.274024 1"/>
    <geom name="box_135" size="0.0218751 0.0743384 0.05647" pos="17.1153 12.435 0.081118" quat="0.629613 -0.17811 -0.0750742 0.752481" type="box" contype="0" conaffinity="0" rgba="0.350255 0.341038 0.331821 1"/>
    <geom name="box_136" size="0.0675016 0.0686658 0.0260607" pos="6.66638 17.4873 0.0826482" quat="-0.382038 0.910926 0.118011 0.10166" type="box" contype="0" conaffinity="0" rgba="0.757495 0.662808 0.520778 1"/>
    <geom name="box_137" size="0.0639112 0.0438118 0.0623877" pos="11.5586 5.91788 0.0970008" quat="0.403635 -0.137391 -0.838753 -0.338667" type="box" contype="0" conaffinity="0" rgba="0.6995 0.677976 0.645692 1"/>
    <geom name="box_138" size="0.0206854 0.0770496 0.0374863" pos="19.5611 9.10549 0.0460674" quat="-0.148972 0.351155 -0.923995 -0.027032" type="box" contype="0" conaffinity="0" rgba="0.999909 0.838634 0.698861 1"/>
    <geom name="box_139" size="0.0418801 0.0404755 0.0599382" pos="0.659459 16.8211 0.0760687" quat="0.35058 0.789998 0.352965 -0.358347" type="box" contype="0" conaffinity="0" rgba="0.357674 0.348262 0.338849 1"/>
    <geom name="box_140" size="0.0414614 0.0211918 0.0212251" pos="14.8824 11.1718 0.0479866" quat="-0.892121 -0.0109889 0.413596 0.181489" type="box" contype="0" conaffinity="0" rgba="0.894878 0.750543 0.625452 1"/>
    <geom name="box_141" size="0.0692322 0.0565572 0.028114" pos="17.4098 11.9175 0.0728388" quat="0.758306 0.372709 -0.314819 -0.432376" type="box" contype="0" conaffinity="0" rgba="0.365308 0.355695 0.346081 1"/>
    <geom name="box_142" size="0.0277047 0.0640115 0.0660066" pos="0.703072 18.7281 0.0749745" quat="-0.325679 0.37452 -0.740115 -0.453759" type="box" contype="0" conaffinity="0" rgba="0.908271 0.761776 0.634813 1"/>
    <geom name="box_143" size="0.0241596 0.0359282 0.0605107" pos="5.23916 8.96588 0.049516" quat="0.179358 0.5875 -0.0176503 -0.7889" type="box" contype="0" conaffinity="0" rgba="0.98281 0.824292 0.68691 1"/>
    <geom name="box_144" size="0.067195 0.0708016 0.0313306" pos="19.5941 1.92561 0.0869057" quat="0.339355 -0.821209 -0.366253 0.276247" type="box" contype="0" conaffinity="0" rgba="0.837801 0.733076 0.575988 1"/>
    <geom name="box_145" size="0.0382515 0.0501601 0.0262662" pos="5.33054 5.99208 0.0603753" quat="-0.337744 -0.778219 0.447885 0.282318" type="box" contype="0" conaffinity="0" rgba="0.830392 0.726593 0.570895 1"/>
    <geom name="box_146" size="0.0535618 0.0625593 0.0227647" pos="15.1981 9.29449 0.0823435" quat="-0.284319 0.836671 -0.237676 0.403305" type="box" contype="0" conaffinity="0" rgba="0.466967 0.466967 0.466967 1"/>
    <geom name="box_147" size="0.0589935 0.0295806 0.03643" pos="17.5278 8.27755 0.0675003" quat="0.0276866 0.336769 -0.447243 -0.828127" type="box" contype="0" conaffinity="0" rgba="0.74039 0.555292 0.409163 1"/>
    <geom name="box_148" size="0.0393206 0.0424429 0.003" pos="15.3747 14.6566 0.003" quat="0.787913 0 0 0.615787" type="box" contype="0" conaffinity="0" rgba="0.817344 0.901174 0.943089 1"/>
    <geom name="box_149" size="0.052625 0.0368225 0.003" pos="19.4522 10.906 0.003" quat="0.980693 0 0 0.195555" type="box" contype="0" conaffinity="0" rgba="0.786817 0.867516 0.907865 1"/>
    <geom name="box_150" size="0.045638 0.0397403 0.003" pos="8.30756 14.2666 0.003" quat="0.781288 0 0 0.62417" type="box" contype="0" conaffinity="0" rgba="0.81862 0.902581 0.944561 1"/>
    <geom name="box_151" size="0.0601685 0.0351294 0.003" pos="18.6266 11.923 0.003" quat="0.993793 0 0 -0.111242" type="box" contype="0" conaffinity="0" rgba="0.799298 0.881277 0.922267 1"/>
    <geom name="box_152" size="0.0640236 0.0213686 0.003" pos="2.21178 9.1225 0.003" quat="0.890043 0 0 -0.455877" type="box" contype="0" conaffinity="0" rgba="0.7957 0.87731 0.918115 1"/>
    <geom name="box_153" size="0.0387839 0.0250553 0.003" pos="0.842018 8.98313 0.003" quat="0.598249 0 0 -0.801311" type="box" contype="0" conaffinity="0" rgba="0.804606 0.88713 0.928392 1"/>
    <geom name="box_154" size="0.053355 0.0270802 0.003" pos="9.69111 18.2133 0.003" quat="0.0174903 0 0 0.999847" type="box" contype="0" conaffinity="0" rgba="0.804412 0.886916 0.928168 1"/>
    <geom name="box_155" size="0.042899 0.0487758 0.003" pos="6.39998 15.4076 0.003" quat="0.0160841 0 0 -0.999871" type="box" contype="0" conaffinity="0" rgba="0.766264 0.844855 0.884151 1"/>
    <geom name="box_156" size="0.0356184 0.027909 0.003" pos="5.14051 6.49866 0.003" quat="0.602441 0 0 0.798163" type="box" contype="0" conaffinity="0" rgba="0.803033 0.885395 0.926576 1"/>
    <geom name="box_157" size="0.064408 0.0287386 0.003" pos="16.0681 1.89991 0.003" quat="0.994647 0 0 -0.103333" type="box" contype="0" conaffinity="0" rgba="0.755542 0.833033 0.871779 1"/>
    <geom name="box_158" size="0.0675 0.0292476 0.003" pos="16.2874 9.02927 0.003" quat="0.758701 0 0 -0.651439" type="box" contype="0" conaffinity="0" rgba="0.762327 0.840514 0.879608 1"/>
    <geom name="box_159" size="0.0402615 0.0361765 0.003" pos="12.1943 12.2213 0.003" quat="0.650486 0 0 0.759518" type="box" contype="0" conaffinity="0" rgba="0.805178 0.88776 0.929051 1"/>
    <geom name="box_160" size="0.0442695 0.0281678 0.003" pos="19.4742 10.595 0.003" quat="0.977319 0 0 -0.211774" type="box" contype="0" conaffinity="0" rgba="0.746158 0.822687 0.860951 1"/>
    <geom name="box_161" size="0.0548319 0.0327313 0.003" pos="10.6779 11.2822 0.003" quat="0.139287 0 0 -0.990252" type="box" contype="0" conaffinity="0" rgba="0.802896 0.885244 0.926418 1"/>
    <geom name="box_162" size="0.0695432 0.0201726 0.003" pos="17.0316 12.7768 0.003" quat="0.974716 0 0 -0.223448" type="box" contype="0" conaffinity="0" rgba="0.762638 0.840857 0.879967 1"/>
    <geom name="box_163" size="0.0759024 0.0491124 0.003" pos="11.8666 2.66509 0.003" quat="0.946029 0 0 0.324081" type="box" contype="0" conaffinity="0" rgba="0.817288 0.901113 0.943025 1"/>
    <geom name="box_164" size="0.0444157 0.0284886 0.003" pos="9.27329 11.3241 0.003" quat="0.0920597 0 0 -0.995753" type="box" contype="0" conaffinity="0" rgba="0.770887 0.849952 0.889484 1"/>
    <geom name="box_165" size="0.0538289 0.03882 0.003" pos="4.5467 18.5524 0.003" quat="0.0134944 0 0 0.999909" type="box" contype="0" conaffinity="0" rgba="0.783173 0.863498 0.903661 1"/>
    <geom name="box_166" size="0.0612777 0.043168 0.003" pos="11.582 14.5626 0.003" quat="0.998995 0 0 0.0448196" type="box" contype="0" conaffinity="0" rgba="0.744551 0.820915 0.859097 1"/>
    <geom name="box_167" size="0.0392306 0.0222289 0.003" pos="12.9095 2.4642 0.003" quat="0.539488 0 0 0.841993" type="box" contype="0" conaffinity="0" rgba="0.757935 0.835672 0.874541 1"/>
    <geom name="box_168" size="0.0361462 0.0449535 0.003" pos="11.891 11.706 0.003" quat="0.297357 0 0 0.954766" type="box" contype="0" conaffinity="0" rgba="0.75564 0.833142 0.871893 1"/>
    <geom name="box_169" size="0.0655119 0.0354421 0.003" pos="10.8786 3.64354 0.003" quat="0.477457 0 0 0.878655" type="box" contype="0" conaffinity="0" rgba="0.796567 0.878266 0.919115 1"/>
    <geom name="box_170" size="0.0457918 0.045965 0.003" pos="17.2522 12.0524 0.003" quat="0.985239 0 0 0.171185" type="box" contype="0" conaffinity="0" rgba="0.763928 0.84228 0.881455 1"/>
    <geom name="box_171" size="0.050404 0.0355962 0.003" pos="12.7872 18.267 0.003" quat="0.999944 0 0 0.0105686" type="box" contype="0" conaffinity="0" rgba="0.745345 0.82179 0.860013 1"/>
    <geom name="box_172" size="0.0661398 0.0379397 0.003" pos="0.318122 16.5802 0.003" quat="0.559019 0 0 0.829155" type="box" contype="0" conaffinity="0" rgba="0.741368 0.817405 0.855424 1"/>
    <geom name="box_173" size="0.043183 0.0356473 0.003" pos="12.047 15.436 0.003" quat="0.105878 0 0 -0.994379" type="box" contype="0" conaffinity="0" rgba="0.778402 0.858238 0.898156 1"/>
    <geom name="box_174" size="0.0580412 0.0388084 0.003" pos="0.313833 13.6152 0.003" quat="0.533316 0 0 0.845916" type="box" contype="0" conaffinity="0" rgba="0.766321 0.844918 0.884216 1"/>
    <geom name="box_175" size="0.0369975 0.0402031 0.003" pos="5.65522 17.6517 0.003" quat="0.964999 0 0 0.262254" type="box" contype="0" conaffinity="0" rgba="0.789396 0.870359 0.910841 1"/>
    <geom name="box_176" size="0.0559331 0.0353986 0.003" pos="4.07941 1.66758 0.003" quat="0.661365 0 0 0.750064" type="box" contype="0" conaffinity="0" rgba="0.780228 0.860251 0.900263 1"/>
    <geom name="box_177" size="0.0543971 0.0470271 0.003" pos="3.94186 2.19733 0.003" quat="0.992608 0 0 0.121364" type="box" contype="0" conaffinity="0" rgba="0.762719 0.840947 0.880061 1"/>
    <geom name="box_178" size="0.0377004 0.0376345 0.003" pos="10.3654 14.7842 0.003" quat="0.863519 0 0 0.504316" type="box" contype="0" conaffinity="0" rgba="0.768868 0.847726 0.887155 1"/>
    <geom name="box_179" size="0.0466119 0.0461933 0.003" pos="11.1271 3.43518 0.003" quat="0.527296 0 0 0.849682" type="box" contype="0" conaffinity="0" rgba="0.748179 0.824916 0.863284 1"/>
    <geom name="box_180" size="0.0502072 0.028614 0.003" pos="0.312115 5.91875 0.003" quat="0.999774 0 0 0.0212417" type="box" contype="0" conaffinity="0" rgba="0.748346 0.825099 0.863476 1"/>
    <geom name="box_181" size="0.0632497 0.0296842 0.003" pos="5.36542 9.26772 0.003" quat="0.873729 0 0 -0.486414" type="box" contype="0" conaffinity="0" rgba="0.810714 0.893864 0.935439 1"/>
    <geom name="box_182" size="0.0417226 0.0225347 0.003" pos="18.2461 8.5846 0.003" quat="0.509139 0 0 -0.860684" type="box" contype="0" conaffinity="0" rgba="0.745434 0.821889 0.860116 1"/>
    <geom name="box_183" size="0.0698936 0.0323062 0.003" pos="4.6247 8.72376 0.003" quat="0.981066 0 0 -0.193672" type="box" contype="0" conaffinity="0" rgba="0.801194 0.883367 0.924454 1"/>
    <geom name="box_184" size="0.0368904 0.0372929 0.003" pos="3.77276 8.84939 0.003" quat="0.251537 0 0 -0.967848" type="box" contype="0" conaffinity="0" rgba="0.802605 0.884924 0.926083 1"/>
    <geom name="box_185" size="0.0366462 0.0270826 0.003" pos="4.64589 13.4167 0.003" quat="0.0919973 0 0 0.995759" type="box" contype="0" conaffinity="0" rgba="0.808171 0.89106 0.932505 1"/>
    <geom name="box_186" size="0.0720113 0.0475901 0.003" pos="9.22453 4.15813 0.003" quat="0.901796 0 0 0.432163" type="box" contype="0" conaffinity="0" rgba="0.779571 0.859527 0.899505 1"/>
    <geom name="box_187" size="0.0451184 0.0296237 0.003" pos="10.7233 3.17811 0.003" quat="0.334572 0 0 0.94237" type="box" contype="0" conaffinity="0" rgba="0.793932 0.875361 0.916076 1"/>
    <geom name="box_188" size="0.0341928 0.0499628 0.003" pos="0.568764 16.0353 0.003" quat="0.999904 0 0 -0.0138773" type="box" contype="0" conaffinity="0" rgba="0.762778 0.841012 0.880129 1"/>
    <geom name="box_189" size="0.0563837 0.0388745 0.003" pos="0.667844 7.53692 0.003" quat="0.239409 0 0 -0.970919" type="box" contype="0" conaffinity="0" rgba="0.755718 0.833227 0.871982 1"/>
    <geom name="box_190" size="0.0616324 0.0322488 0.003" pos="4.17184 19.2355 0.003" quat="0.998703 0 0 -0.0509063" type="box" contype="0" conaffinity="0" rgba="0.785634 0.866212 0.906501 1"/>
    <geom name="box_191" size="0.0525635 0.0484253 0.003" pos="4.98451 7.73139 0.003" quat="0.0284292 0 0 -0.999596" type="box" contype="0" conaffinity="0" rgba="0.812776 0.896138 0.937819 1"/>
    <geom name="box_192" size="0.0568782 0.0340553 0.003" pos="8.53344 11.9921 0.003" quat="0.930653 0 0 -0.365902" type="box" contype="0" conaffinity="0" rgba="0.763183 0.841458 0.880596 1"/>
    <geom name="box_193" size="0.0392374 0.0296529 0.003" pos="2.82652 7.10054 0.003" quat="0.639055 0 0 -0.769161" type="box" contype="0" conaffinity="0" rgba="0.769136 0.848022 0.887465 1"/>
    <geom name="box_194" size="0.040932 0.0377464 0.003" pos="11.1738 9.83022 0.003" quat="0.443554 0 0 -0.896248" type="box" contype="0" conaffinity="0" rgba="0.775946 0.855531 0.895323 1"/>
    <geom name="box_195" size="0.0317175 0.0353367 0.003" pos="12.5409 9.31312 0.003" quat="0.0028008 0 0 -0.999996" type="box" contype="0" conaffinity="0" rgba="0.742537 0.818694 0.856773 1"/>
    <geom name="box_196" size="0.0557884 0.0398486 0.003" pos="1.42314 18.9892 0.003" quat="0.934635 0 0 0.355608" type="box" contype="0" conaffinity="0" rgba="0.749752 0.82665 0.865099 1"/>
    <geom name="capsule_0" size="0.03 0.16" pos="11.8843 1.32696 0.2" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
    <geom name="capsule_1" size="0.03 0.16" pos="14.8006 3.88681 0.2" quat="-0.5 -0.5 -0.5 0.5" type="capsule" contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
    <geom name="capsule_2" size="0.03 0.16" pos="5.39416 14.6533 0.2" quat="0.5 -0.5 0.5 0.5" type="capsule" contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
    <geom name="capsule_3" size="0.03 0.16" pos="13.6242 12.9411 0.2" quat="0.5 -0.5 0.5 0.5" type="capsule" contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
    <geom name="capsule_4" size="0.03 0.16" pos="18.5252 13.1466 0.2" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
    <geom name="capsule_5" size="0.03 0.16" pos="8.28579 0.87161 0.2" quat="0 -0.707107 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
    <geom name="ellipsoid_0" size="0.203391 0.132331 0.212868" pos="7.75731 10.694 0.21701" quat="0.297064 -0.148071 -0.933956 -0.132493" type="ellipsoid" contype="0" conaffinity="0" rgba="0.563795 0.410033 0.287023 1"/>
    <geom name="ellipsoid_1" size="0.149846 0.171194 0.0516886" pos="8.05547 10.471 0.264993" quat="-0.449117 -0.871719 0.103957 -0.166109" type="ellipsoid" contype="0" conaffinity="0" rgba="0.940201 0.788556 0.65713 1"/>
    <geom name="ellipsoid_2" size="0.19438 0.125016 0.0760625" pos="7.87224 10.7111 0.222045" quat="-0.330218 0.783947 0.457356 0.259246" type="ellipsoid" contype="0" conaffinity="0" rgba="0.673547 0.652823 0.621736 1"/>
    <geom name="ellipsoid_3" size="0.123618 0.0625096 0.03867" pos="11.0128 17.6439 0.137917" quat="0.297855 0.218092 -0.866951 -0.334834" type="ellipsoid" contype="0" conaffinity="0" rgba="0.899458 0.692686 0.537607 1"/>
    <geom name="ellipsoid_4" size="0.227649 0.122612 0.140211" pos="10.9909 16.9747 0.358136" quat="0.184886 -0.384904 -0.435582 0.792423" type="ellipsoid" contype="0" conaffinity="0" rgba="0.353894 0.344581 0.335268 1"/>
    <geom name="ellipsoid_5" size="0.177138 0.0801554 0.0762736" pos="15.2991 13.7861 0.129649" quat="0.263127 -0.787925 -0.253505 0.495654" type="ellipsoid" contype="0" conaffinity="0" rgba="0.902215 0.694809 0.539255 1"/>
    <geom name="ellipsoid_6" size="0.0992459 0.130369 0.10844" pos="15.4296 13.0816 0.328189" quat="0.539991 -0.151879 -0.823073 -0.0888397" type="ellipsoid" contype="0" conaffinity="0" rgba="0.43587 0.319638 0.213092 1"/>
    <geom name="ellipsoid_7" size="0.0892516 0.249194 0.157988" pos="15.5495 13.3638 0.333379" quat="-0.591457 -0.474126 -0.622827 0.193572" type="ellipsoid" contype="0" conaffinity="0" rgba="0.901838 0.694519 0.53903 1"/>
    <geom name="ellipsoid_8" size="0.120536 0.0494997 0.0550515" pos="15.7866 13.1663 0.218714" quat="0.0561631 -0.0355804 0.787598 0.612592" type="ellipsoid" contype="0" conaffinity="0" rgba="0.602904 0.584353 0.556527 1"/>
    <geom name="ellipsoid_9" size="0.150577 0.158029 0.0859805" pos="15.7621 13.5524 0.16336" quat="-0.112682 -0.886148 0.215768 -0.394321" type="ellipsoid" contype="0" conaffinity="0" rgba="0.900389 0.693403 0.538164 1"/>
    <geom name="ellipsoid_10" size="0.212783 0.120785 0.222665" pos="15.6641 13.2638 0.29719" quat="0.504552 -0.472946 -0.444415 -0.569425" type="ellipsoid" contype="0" conaffinity="0" rgba="0.793624 0.694421 0.545617 1"/>
    <geom name="ellipsoid_11" size="0.0908477 0.130266 0.111109" pos="16.6543 16.4836 0.218087" quat="-0.515525 -0.662339 0.0185548 -0.543319" type="ellipsoid" contype="0" conaffinity="0" rgba="0.630232 0.610841 0.581753 1"/>
    <geom name="ellipsoid_12" size="0.0607106 0.0573266 0.143945" pos="5.49242 11.9478 0.129825" quat="0.838827 -0.220561 0.101331 -0.487292" type="ellipsoid" contype="0" conaffinity="0" rgba="0.666042 0.475744 0.361566 1"/>
    <geom name="ellipsoid_13" size="0.103906 0.0602746 0.245666" pos="5.23089 12.1065 0.322952" quat="-0.235903 0.956829 0.0169288 -0.168942" type="ellipsoid" contype="0" conaffinity="0" rgba="0.649917 0.464227 0.352812 1"/>
    <geom name="ellipsoid_14" size="0.116046 0.0943691 0.215409" pos="5.05755 11.9062 0.206799" quat="0.138186 0.94766 -0.274255 0.087347" type="ellipsoid" contype="0" conaffinity="0" rgba="0.735746 0.55181 0.406597 1"/>
    <geom name="ellipsoid_15" size="0.0541292 0.0425543 0.0548003" pos="18.1124 2.22008 0.0469668" quat="-0.485028 0.667556 -0.143685 0.546325" type="ellipsoid" contype="0" conaffinity="0" rgba="0.60911 0.590368 0.562255 1"/>
    <geom name="ellipsoid_16" size="0.0469353 0.0318663 0.0487839" pos="5.23818 18.0925 0.0431867" quat="-0.461515 -0.118074 -0.772298 0.420261" type="ellipsoid" contype="0" conaffinity="0" rgba="0.383757 0.373658 0.36356 1"/>
    <geom name="ellipsoid_17" size="0.0612436 0.0405834 0.0341375" pos="10.8208 3.90562 0.0381614" quat="0.358345 -0.747576 0.533548 -0.167467" type="ellipsoid" contype="0" conaffinity="0" rgba="0.695613 0.67421 0.642104 1"/>
    <geom name="ellipsoid_18" size="0.0774807 0.0765768 0.0323779" pos="16.0293 10.4216 0.0557674" quat="0.928499 0.0838474 -0.333867 -0.139259" type="ellipsoid" contype="0" conaffinity="0" rgba="0.427496 0.313497 0.208998 1"/>
    <geom name="ellipsoid_19" size="0.0655517 0.0307757 0.0571764" pos="8.72767 18.3239 0.0530648" quat="-0.796219 0.476594 -0.243847 -0.281838" type="ellipsoid" contype="0" conaffinity="0" rgba="0.452978 0.332184 0.221456 1"/>
    <geom name="ellipsoid_20" size="0.0358598 0.029158 0.0448151" pos="0.502981 0.454306 0.0431734" quat="-0.0492221 -0.0146722 0.179496 -0.982417" type="ellipsoid" contype="0" conaffinity="0" rgba="0.634121 0.61461 0.585343 1"/>
    <geom name="ellipsoid_21" size="0.0435605 0.0496553 0.0584971" pos="6.65334 18.9221 0.052362" quat="-0.450673 -0.759924 0.45216 0.122319" type="ellipsoid" contype="0" conaffinity="0" rgba="0.897847 0.792218 0.6549 1"/>
    <geom name="ellipsoid_22" size="0.0302226 0.0609602 0.0640329" pos="8.28063 8.77689 0.04241" quat="-0.558308 0.596841 -0.543823 -0.190602" type="ellipsoid" contype="0" conaffinity="0" rgba="0.693465 0.495332 0.376452 1"/>
    <geom name="ellipsoid_23" size="0.0365151 0.0248232 0.0564306" pos="19.4799 9.56474 0.0268252" quat="-0.424022 -0.238922 0.697945 0.525352" type="ellipsoid" contype="0" conaffinity="0" rgba="0.405952 0.395269 0.384586 1"/>
    <geom name="ellipsoid_24" size="0.0286837 0.0489313 0.0216391" pos="6.65758 10.9688 0.0408864" quat="-0.244908 -0.158047 0.412831 0.862909" type="ellipsoid" contype="0" conaffinity="0" rgba="0.937723 0.722154 0.560478 1"/>
    <geom name="ellipsoid_25" size="0.0693446 0.0691497 0.0277473" pos="5.13756 13.3726 0.0344246" quat="0.945361 -0.157852 0.0407286 -0.282342" type="ellipsoid" contype="0" conaffinity="0" rgba="0.499626 0.499626 0.499626 1"/>
    <geom name="ellipsoid_26" size="0.0559365 0.0632113 0.0213822" pos="6.49218 5.22564 0.0568474" quat="-0.454284 0.804835 -0.285772 0.253378" type="ellipsoid" contype="0" conaffinity="0" rgba="0.856522 0.718374 0.598645 1"/>
    <geom name="ellipsoid_27" size="0.0794175 0.0221855 0.0623144" pos="9.59556 11.6597 0.0513949" quat="0.559514 0.109186 0.632103 0.52485" type="ellipsoid" contype="0" conaffinity="0" rgba="0.513678 0.373584 0.261509 1"/>
    <geom name="ellipsoid_28" size="0.0215881 0.0278383 0.0746036" pos="11.6503 15.4968 0.0439284" quat="0.183488 -0.475866 0.0757684 0.856821" type="ellipsoid" contype="0" conaffinity="0" rgba="0.418256 0.306721 0.204481 1"/>
    <geom name="ellipsoid_29" size="0.0420169 0.0796832 0.0493807" pos="19.0574 0.782793 0.0492203" quat="-0.135727 0.525283 -0.839407 -0.0324479" type="ellipsoid" contype="0" conaffinity="0" rgba="0.749324 0.655659 0.51516 1"/>
    <geom name="ellipsoid_30" size="0.023443 0.0369597 0.0756177" pos="8.88713 8.30273 0.0473187" quat="-0.768433 0.420602 -0.310278 0.369231" type="ellipsoid" contype="0" conaffinity="0" rgba="0.925273 0.776035 0.646696 1"/>
    <geom name="ellipsoid_31" size="0.0376702 0.0288083 0.0441418" pos="10.4894 11.0511 0.0413114" quat="0.0750792 0.136071 -0.228129 0.961148" type="ellipsoid" contype="0" conaffinity="0" rgba="0.639874 0.620186 0.590653 1"/>
    <geom name="ellipsoid_32" size="0.0289122 0.0514319 0.0391158" pos="0.664111 3.94433 0.0356083" quat="-0.355078 -0.22736 -0.86152 0.282863" type="ellipsoid" contype="0" conaffinity="0" rgba="0.426839 0.313015 0.208677 1"/>
    <geom name="ellipsoid_33" size="0.0203198 0.0395439 0.0302661" pos="13.7756 2.56013 0.0357442" quat="0.0379997 -0.0723272 -0.909394 0.407833" type="ellipsoid" contype="0" conaffinity="0" rgba="0.779499 0.682062 0.535906 1"/>
    <geom name="ellipsoid_34" size="0.0636524 0.0265067 0.0620144" pos="3.15482 8.79297 0.0581998" quat="-0.316781 0.156802 -0.154865 0.92254" type="ellipsoid" contype="0" conaffinity="0" rgba="0.51689 0.51689 0.51689 1"/>
    <geom name="ellipsoid_35" size="0.0744568 0.0372633 0.0543316" pos="9.85815 1.49532 0.0563532" quat="-0.636817 -0.063171 -0.186192 0.745524" type="ellipsoid" contype="0" conaffinity="0" rgba="0.478916 0.478916 0.478916 1"/>
    <geom name="ellipsoid_36" size="0.048935 0.0232724 0.0779774" pos="15.5496 19.0443 0.0426485" quat="0.15021 0.605066 -0.576817 -0.52784" type="ellipsoid" contype="0" conaffinity="0" rgba="0.448921 0.329208 0.219472 1"/>
    <geom name="ellipsoid_37" size="0.0605813 0.0554212 0.0230575" pos="1.4019 19.4072 0.0404378" quat="-0.4604 -0.307805 0.0665199 -0.829978" type="ellipsoid" contype="0" conaffinity="0" rgba="0.474644 0.348072 0.232048 1"/>
    <geom name="ellipsoid_38" size="0.0597583 0.0335237 0.0478738" pos="11.4078 10.0763 0.0485336" quat="0.293476 -0.915686 0.0703906 0.265399" type="ellipsoid" contype="0" conaffinity="0" rgba="0.802029 0.601522 0.443227 1"/>
    <geom name="ellipsoid_39" size="0.048208 0.043284 0.0268551" pos="7.09105 18.5964 0.0450143" quat="0.639266 0.28346 -0.455356 0.551035" type="ellipsoid" contype="0" conaffinity="0" rgba="0.853057 0.746425 0.586477 1"/>
    <geom name="ellipsoid_40" size="0.0229418 0.0560987 0.0335289" pos="0.398807 12.5509 0.0532786" quat="0.107089 -0.104582 -0.767438 -0.623404" type="ellipsoid" contype="0" conaffinity="0" rgba="0.484749 0.484749 0.484749 1"/>
    <geom name="ellipsoid_41" size="0.0575957 0.0496331 0.0322191" pos="15.7949 11.1929 0.0489853" quat="-0.179222 -0.403577 0.30193 0.844893" type="ellipsoid" contype="0" conaffinity="0" rgba="0.636071 0.6165 0.587142 1"/>
    <geom name="ellipsoid_42" size="0.0588303 0.0264633 0.0341501" pos="3.71625 19.5208 0.0286808" quat="-0.496097 -0.868146 0.00878074 -0.0115037" type="ellipsoid" contype="0" conaffinity="0" rgba="0.365623 0.356002 0.34638 1"/>
    <geom name="ellipsoid_43" size="0.0440143 0.0439216 0.0752219" pos="14.9474 9.8032 0.0508531" quat="0.717659 -0.0489332 0.537067 -0.440602" type="ellipsoid" contype="0" conaffinity="0" rgba="0.798748 0.698904 0.549139 1"/>
    <geom name="ellipsoid_44" size="0.05092 0.0245296 0.0372228" pos="16.6141 0.438462 0.039641" quat="-0.0595827 0.325655 0.355308 0.87416" type="ellipsoid" contype="0" conaffinity="0" rgba="0.422897 0.310125 0.20675 1"/>
    <geom name="ellipsoid_45" size="0.0771015 0.0724147 0.0381753" pos="3.7912 0.658816 0.0505506" quat="0.258919 0.650909 -0.707812 -0.090999" type="ellipsoid" contype="0" conaffinity="0" rgba="0.914666 0.767139 0.639283 1"/>
    <geom name="ellipsoid_46" size="0.0781073 0.0378656 0.0238237" pos="9.53133 2.74579 0.0366392" quat="0.501566 0.0233671 0.290274 -0.814633" type="ellipsoid" contype="0" conaffinity="0" rgba="0.737668 0.526906 0.400448 1"/>
    <geom name="ellipsoid_47" size="0.0297444 0.0586713 0.0381118" pos="3.96036 2.66993 0.0442423" quat="-0.157 0.26896 -0.254135 0.915656" type="ellipsoid" contype="0" conaffinity="0" rgba="0.529396 0.529396 0.529396 1"/>
    <geom name="ellipsoid_48" size="0.0500688 0.0438304 0.0794903" pos="0.546177 6.08336 0.0596424" quat="-0.684748 0.304715 -0.380375 -0.541835" type="ellipsoid" contype="0" conaffinity="0" rgba="0.947262 0.794477 0.662065 1"/>
    <geom name="ellipsoid_49" size="0.0665193 0.0698826 0.0768673" pos="3.77859 3.17537 0.0699234" quat="-0.662053 -0.710349 0.194681 0.138528" type="ellipsoid" contype="0" conaffinity="0" rgba="0.626422 0.607148 0.578236 1"/>
    <geom name="ellipsoid_50" size="0.0439941 0.0411472 0.0336002" pos="1.47127 1.46542 0.0429228" quat="0.346862 -0.573354 0.115457 0.733227" type="ellipsoid" contype="0" conaffinity="0" rgba="0.421059 0.308776 0.205851 1"/>
    <geom name="ellipsoid_51" size="0.0644071 0.0717166 0.0700185" pos="0.879208 7.79615 0.0696084" quat="0.143156 -0.948448 -0.256269 -0.119495" type="ellipsoid" contype="0" conaffinity="0" rgba="0.549426 0.399583 0.279708 1"/>
    <geom name="ellipsoid_52" size="0.0503797 0.0667511 0.0201575" pos="6.67021 15.9269 0.0395184" quat="0.101597 0.227988 0.241758 -0.937685" type="ellipsoid" contype="0" conaffinity="0" rgba="0.642283 0.62252 0.592876 1"/>
    <geom name="ellipsoid_53" size="0.0367229 0.0447201 0.0743066" pos="15.3135 2.25045 0.0639104" quat="-0.566952 0.249914 0.180787 0.763822" type="ellipsoid" contype="0" conaffinity="0" rgba="0.888463 0.745163 0.620969 1"/>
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
    <key name="start" qpos="2.5 1 1.5708"/>
  </keyframe>
</mujoco>
