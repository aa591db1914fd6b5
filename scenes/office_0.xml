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
    <geom name="box_c_0" size="10 0.06 0.45" pos="10 -0.06 0.45" type="box" conaffinity="2" rgba="0.835761 0.826043 0.777452 1"/>
    <geom name="box_c_1" size="10 0.06 0.2" pos="10 -0.06 2.3" type="box" conaffinity="2" rgba="0.835761 0.826043 0.777452 1"/>
    <geom name="box_c_2" size="0.85 0.06 0.6" pos="0.85 -0.06 1.5" type="box" conaffinity="2" rgba="0.835761 0.826043 0.777452 1"/>
    <geom name="box_c_3" size="0.7 0.06 0.6" pos="4 -0.06 1.5" type="box" conaffinity="2" rgba="0.835761 0.826043 0.777452 1"/>
    <geom name="box_c_4" size="3.7 0.06 0.6" pos="10 -0.06 1.5" type="box" conaffinity="2" rgba="0.835761 0.826043 0.777452 1"/>
    <geom name="box_c_5" size="0.7 0.06 0.6" pos="16 -0.06 1.5" type="box" conaffinity="2" rgba="0.835761 0.826043 0.777452 1"/>
    <geom name="box_c_6" size="0.85 0.06 0.6" pos="19.15 -0.06 1.5" type="box" conaffinity="2" rgba="0.835761 0.826043 0.777452 1"/>
    <geom name="box_c_7" size="10 0.06 0.45" pos="10 20.06 0.45" type="box" conaffinity="2" rgba="0.864425 0.854374 0.804117 1"/>
    <geom name="box_c_8" size="10 0.06 0.2" pos="10 20.06 2.3" type="box" conaffinity="2" rgba="0.864425 0.854374 0.804117 1"/>
    <geom name="box_c_9" size="0.85 0.06 0.6" pos="0.85 20.06 1.5" type="box" conaffinity="2" rgba="0.864425 0.854374 0.804117 1"/>
    <geom name="box_c_10" size="0.7 0.06 0.6" pos="4 20.06 1.5" type="box" conaffinity="2" rgba="0.864425 0.854374 0.804117 1"/>
    <geom name="box_c_11" size="3.7 0.06 0.6" pos="10 20.06 1.5" type="box" conaffinity="2" rgba="0.864425 0.854374 0.804117 1"/>
    <geom name="box_c_12" size="0.7 0.06 0.6" pos="16 20.06 1.5" type="box" conaffinity="2" rgba="0.864425 0.854374 0.804117 1"/>
    <geom name="box_c_13" size="0.85 0.06 0.6" pos="19.15 20.06 1.5" type="box" conaffinity="2" rgba="0.864425 0.854374 0.804117 1"/>
    <geom name="box_c_14" size="0.06 10 1.25" pos="-0.06 10 1.25" type="box" conaffinity="2" rgba="0.823217 0.843797 0.864377 1"/>
    <geom name="box_c_15" size="0.06 10 1.25" pos="20.06 10 1.25" type="box" conaffinity="2" rgba="0.818891 0.839363 0.859836 1"/>
    <geom name="box_c_16" size="0.06 1.70778 1.25" pos="10.4814 1.70778 1.25" type="box" conaffinity="2" rgba="0.885713 0.875414 0.823919 1"/>
    <geom name="box_c_17" size="0.06 2.22413 1.25" pos="10.4814 6.83969 1.25" type="box" conaffinity="2" rgba="0.842406 0.832611 0.783634 1"/>
    <geom name="box_c_18" size="0.06 4.86809 1.25" pos="10.4814 15.1319 1.25" type="box" conaffinity="2" rgba="0.88382 0.873543 0.822158 1"/>
    <geom name="box_c_19" size="3.64588 0.06 1.25" pos="3.64588 8.96103 1.25" type="box" conaffinity="2" rgba="0.873132 0.862979 0.812216 1"/>
    <geom name="box_c_20" size="0.964831 0.06 1.25" pos="9.4566 8.96103 1.25" type="box" conaffinity="2" rgba="0.871369 0.861237 0.810576 1"/>
    <geom name="box_c_21" size="0.742482 0.06 1.25" pos="11.2839 8.12381 1.25" type="box" conaffinity="2" rgba="0.867872 0.85778 0.807323 1"/>
    <geom name="box_c_22" size="3.3868 0.06 1.25" pos="16.6132 8.12381 1.25" type="box" conaffinity="2" rgba="0.867027 0.856945 0.806536 1"/>
    <geom name="box_c_23" size="0.53225 0.17 0.99" pos="0.26 6.15428 0.99" quat="0.707107 0 0 -0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_24" size="0.412183 0.17 0.99" pos="0.26 2.99723 0.99" quat="0.707107 0 0 -0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_25" size="0.497158 0.17 0.99" pos="8.73268 0.26 0.99" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_26" size="0.426735 0.17 0.8" pos="1.62191 0.26 0.8" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_27" size="0.456307 0.17 0.99" pos="4.51515 8.70103 0.99" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_28" size="1.28667 0.660816 0.37" pos="6.11029 3.18924 0.37" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_29" size="0.25 0.25 0.25" pos="6.11029 2.27843 0.25" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_30" size="0.25 0.25 0.25" pos="6.11029 4.10006 0.25" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_31" size="0.360844 0.242565 0.40166" pos="0.476991 8.64846 0.40166" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_32" size="0.38 0.33 0.19671" pos="9.55728 1.93697 0.19671" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_33" size="0.38 0.33 0.143407" pos="2.66888 6.25198 0.143407" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_34" size="0.18 0.18 0.8" pos="1.97506 3.01561 0.8" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_35" size="0.22 0.22 0.225" pos="5.48582 6.97515 0.225" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_36" size="1.24088 0.542791 0.37" pos="9.20568 14.66 0.37" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_37" size="0.25 0.25 0.25" pos="9.99847 14.3498 0.25" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_38" size="0.25 0.25 0.25" pos="8.41289 14.3498 0.25" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_39" size="0.25 0.25 0.25" pos="9.99847 15.5906 0.25" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_40" size="0.25 0.25 0.25" pos="8.41289 15.5906 0.25" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_41" size="0.25 0.25 0.25" pos="9.99847 16.8315 0.25" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_42" size="0.428295 0.274908 0.484264" pos="8.4661 19.6551 0.484264" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_43" size="0.22 0.22 0.225" pos="3.81772 13.4753 0.225" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_44" size="0.383551 0.290093 0.515281" pos="0.360093 12.3835 0.515281" quat="0.707107 0 0 -0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_45" size="0.22 0.22 0.225" pos="5.76243 15.1787 0.225" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_46" size="0.38 0.33 0.267711" pos="6.31368 19.4055 0.267711" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_47" size="0.38 0.33 0.562037" pos="2.01068 12.7416 0.562037" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_48" size="0.38 0.33 0.206177" pos="6.0851 10.7239 0.206177" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_49" size="0.479331 0.17 0.61" pos="0.26 15.9302 0.61" quat="0.707107 0 0 -0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_50" size="0.17 0.17 0.225" pos="2.12316 9.77246 0.225" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_51" size="0.17 0.17 0.225" pos="1.08529 18.0095 0.225" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_52" size="0.673243 0.367398 0.37" pos="1.98639 16.1279 0.37" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_53" size="0.28 0.25 0.25" pos="1.98639 15.5905 0.25" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_54" size="0.67363 0.394568 0.37" pos="18.3684 1.88621 0.37" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_55" size="0.28 0.25 0.25" pos="18.3684 1.32164 0.25" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_56" size="0.70475 0.389778 0.37" pos="16.8375 6.84198 0.37" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_57" size="0.28 0.25 0.25" pos="16.8375 6.2822 0.25" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_58" size="0.747699 0.400861 0.37" pos="14.7415 0.892524 0.37" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_59" size="0.28 0.25 0.25" pos="14.7415 1.46339 0.25" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_60" size="0.636963 0.415614 0.37" pos="11.7537 1.43276 0.37" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_61" size="0.28 0.25 0.25" pos="12.3393 1.43276 0.25" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_62" size="0.611169 0.377988 0.37" pos="14.26 4.67098 0.37" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_63" size="0.28 0.25 0.25" pos="14.26 4.12299 0.25" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_64" size="0.706996 0.362314 0.37" pos="19.1208 5.38366 0.37" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_65" size="0.28 0.25 0.25" pos="19.1208 4.85135 0.25" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_66" size="0.353497 0.263062 0.538958" pos="19.6669 7.2737 0.538958" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_67" size="0.22 0.22 0.225" pos="15.9916 4.51385 0.225" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_68" size="0.17 0.17 0.225" pos="11.3623 5.85376 0.225" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_69" size="0.17 0.17 0.225" pos="14.8032 6.95937 0.225" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_70" size="0.38 0.33 0.548955" pos="17.1895 3.94764 0.548955" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_71" size="1.06 0.42 0.4" pos="12.8309 13.2981 0.4" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_72" size="0.86 0.42 0.4" pos="14.1309 14.6481 0.4" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_73" size="0.86 0.42 0.4" pos="14.1309 11.9481 0.4" quat="-1 0 0 0" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_74" size="0.55 0.35 0.225" pos="14.0309 13.2981 0.225" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_75" size="0.569429 0.17 0.61" pos="10.7414 15.3374 0.61" quat="0.707107 0 0 -0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_76" size="0.596485 0.17 0.61" pos="10.7414 17.5885 0.61" quat="0.707107 0 0 -0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_77" size="0.22 0.22 0.225" pos="16.7544 19.2345 0.225" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_78" size="0.22 0.22 0.225" pos="16.731 9.35688 0.225" quat="-0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_79" size="0.22 0.22 0.225" pos="19.0557 9.92486 0.225" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_80" size="0.18 0.18 0.8" pos="17.9913 11.5549 0.8" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_81" size="0.17 0.17 0.225" pos="11.0825 12.9117 0.225" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_82" size="0.17 0.17 0.225" pos="19.105 16.3766 0.225" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_83" size="1.17258 0.519819 0.37" pos="13.6868 18.5193 0.37" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_84" size="0.25 0.25 0.25" pos="13.6868 19.2891 0.25" quat="0 0 0 1" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="box_c_85" size="0.25 0.25 0.25" pos="13.6868 17.7494 0.25" quat="-1 0 0 0" type="box" conaffinity="2" rgba="0 0 0 0"/>
    <geom name="target0_0" size="0.09 0.035 0.12" pos="4.77114 8.64637 0.24" quat="0.99282 0 0 -0.119615" type="box" contype="0" conaffinity="0" group="2" rgba="0.86 0.1 0.07 1"/>
    <geom name="target0_1" size="0.092 0.037 0.025" pos="4.77114 8.64637 0.29" quat="0.99282 0 0 -0.119615" type="box" contype="0" conaffinity="0" group="2" rgba="0.95 0.82 0.3 1"/>
    <geom name="box_0" size="0.018 0.17 0.99" pos="0.26 6.66853 0.99" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.82941 0.82941 0.810979 1"/>
    <geom name="box_1" size="0.018 0.17 0.99" pos="0.26 5.64003 0.99" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.82941 0.82941 0.810979 1"/>
    <geom name="box_2" size="0.49625 0.005 0.99" pos="0.095 6.15428 0.99" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.824328 0.824328 0.80601 1"/>
    <geom name="box_3" size="0.49625 0.17 0.018" pos="0.26 6.15428 1.962" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.82941 0.82941 0.810979 1"/>
    <geom name="box_4" size="0.49625 0.17 0.06" pos="0.26 6.15428 0.06" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.82941 0.82941 0.810979 1"/>
    <geom name="box_5" size="0.0143134 0.157383 0.135409" pos="0.262617 6.62622 0.255409" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.125317 0.313292 0.78323 1"/>
    <geom name="box_6" size="0.0127793 0.15405 0.0996084" pos="0.26595 6.21238 0.219608" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.913505 0.48362 0.161207 1"/>
    <geom name="box_7" size="0.0256842 0.10067 0.103506" pos="0.31933 6.17192 0.223506" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.584417 0.318773 0.159387 1"/>
    <geom name="box_8" size="0.0166273 0.1577 0.141911" pos="0.2623 6.12761 0.261911" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.911885 0.804605 0.214561 1"/>
    <geom name="box_9" size="0.49625 0.17 0.018" pos="0.26 6.15428 0.44" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.82941 0.82941 0.810979 1"/>
    <geom name="box_10" size="0.0236461 0.15717 0.116512" pos="0.26283 6.61689 0.574512" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.148589 0.445767 0.198119 1"/>
    <geom name="box_11" size="0.0274275 0.119236 0.0920357" pos="0.300764 6.56381 0.550036" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.492749 0.197099 0.443474 1"/>
    <geom name="box_12" size="0.0246992 0.127849 0.133739" pos="0.292151 6.47029 0.591739" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.144437 0.43331 0.192582 1"/>
    <geom name="box_13" size="0.0242704 0.101873 0.080175" pos="0.318127 5.95075 0.538175" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.0963857 0.192771 0.578314 1"/>
    <geom name="box_14" size="0.0299874 0.106982 0.0801519" pos="0.313018 5.89449 0.538152" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.871352 0.76884 0.205024 1"/>
    <geom name="box_15" size="0.0299152 0.11742 0.0902336" pos="0.30258 5.83259 0.548234" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.113825 0.284561 0.711403 1"/>
    <geom name="box_16" size="0.0234337 0.155478 0.0780644" pos="0.264522 5.72579 0.536064" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.148837 0.148837 0.148837 1"/>
    <geom name="box_17" size="0.49625 0.17 0.018" pos="0.26 6.15428 0.82" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.82941 0.82941 0.810979 1"/>
    <geom name="box_18" size="0.0177289 0.105974 0.1108" pos="0.314026 6.58273 0.9488" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.581727 0.317306 0.158653 1"/>
    <geom name="box_19" size="0.0255869 0.135704 0.0962581" pos="0.284296 6.4916 0.934258" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.76694 0.12271 0.102259 1"/>
    <geom name="box_20" size="0.0249032 0.13115 0.116141" pos="0.28885 6.40784 0.954141" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.102369 0.204738 0.614215 1"/>
    <geom name="box_21" size="0.0236509 0.130567 0.0910926" pos="0.289433 6.32728 0.929093" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.143934 0.431801 0.191911 1"/>
    <geom name="box_22" size="0.0253954 0.124044 0.120439" pos="0.295956 6.16943 0.958439" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.531577 0.212631 0.478419 1"/>
    <geom name="box_23" size="0.0230767 0.146279 0.128402" pos="0.273721 6.11895 0.966402" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.160023 0.48007 0.213364 1"/>
    <geom name="box_24" size="0.0260785 0.148668 0.087565" pos="0.271332 6.0678 0.925565" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.765673 0.122508 0.10209 1"/>
    <geom name="box_25" size="0.0228031 0.148075 0.104196" pos="0.271925 6.01692 0.942196" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.148942 0.446825 0.198589 1"/>
    <geom name="box_26" size="0.028784 0.123712 0.084138" pos="0.296288 5.96333 0.922138" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.189187 0.520264 0.662155 1"/>
    <geom name="box_27" size="0.49625 0.17 0.018" pos="0.26 6.15428 1.2" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.82941 0.82941 0.810979 1"/>
    <geom name="box_28" size="0.0225684 0.144829 0.0884501" pos="0.275171 6.55726 1.30645" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.902073 0.795947 0.212253 1"/>
    <geom name="box_29" size="0.0250915 0.128142 0.0975404" pos="0.291858 6.19539 1.31554" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.159385 0.159385 0.159385 1"/>
    <geom name="box_30" size="0.0261109 0.157952 0.142387" pos="0.262048 6.14219 1.36039" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.125394 0.313485 0.783711 1"/>
    <geom name="box_31" size="0.0228827 0.110485 0.0770053" pos="0.309515 6.0912 1.29501" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.736578 0.117853 0.0982105 1"/>
    <geom name="box_32" size="0.0142406 0.113135 0.0932073" pos="0.306865 6.05208 1.31121" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.139786 0.419357 0.186381 1"/>
    <geom name="box_33" size="0.0209643 0.122042 0.0876179" pos="0.297958 6.01487 1.30562" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.84226 0.445902 0.148634 1"/>
    <geom name="box_34" size="0.0253719 0.121827 0.125671" pos="0.298173 5.96654 1.34367" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.867117 0.765103 0.204027 1"/>
    <geom name="box_35" size="0.0122 0.151827 0.0906328" pos="0.268173 5.90093 1.30863" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.0925051 0.18501 0.555031 1"/>
    <geom name="box_36" size="0.49625 0.17 0.018" pos="0.26 6.15428 1.58" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.82941 0.82941 0.810979 1"/>
    <geom name="box_37" size="0.0186871 0.120214 0.112048" pos="0.299786 6.30217 1.71005" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.813989 0.718226 0.191527 1"/>
    <geom name="box_38" size="0.0188117 0.14854 0.0773903" pos="0.27146 6.26267 1.67539" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.854356 0.854356 0.806892 1"/>
    <geom name="box_39" size="0.0205339 0.122963 0.135083" pos="0.297037 6.02407 1.73308" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.124887 0.312217 0.780542 1"/>
    <geom name="box_40" size="0.0144192 0.126527 0.113642" pos="0.293473 5.98711 1.71164" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.465909 0.186363 0.419318 1"/>
    <geom name="box_41" size="0.0187305 0.151479 0.0898049" pos="0.268521 5.69862 1.6878" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.745528 0.119285 0.0994038 1"/>
    <geom name="box_42" size="0.018 0.17 0.99" pos="0.26 3.39142 0.99" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.900282 0.900282 0.880276 1"/>
    <geom name="box_43" size="0.018 0.17 0.99" pos="0.26 2.60305 0.99" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.900282 0.900282 0.880276 1"/>
    <geom name="box_44" size="0.376183 0.005 0.99" pos="0.095 2.99723 0.99" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.912421 0.912421 0.892145 1"/>
    <geom name="box_45" size="0.376183 0.17 0.018" pos="0.26 2.99723 1.962" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.900282 0.900282 0.880276 1"/>
    <geom name="box_46" size="0.376183 0.17 0.06" pos="0.26 2.99723 0.06" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.900282 0.900282 0.880276 1"/>
    <geom name="box_47" size="0.0184763 0.141622 0.111521" pos="0.278378 3.34494 0.231521" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.540907 0.29504 0.14752 1"/>
    <geom name="box_48" size="0.0127194 0.140912 0.085453" pos="0.279088 3.02766 0.205453" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.886543 0.469346 0.156449 1"/>
    <geom name="box_49" size="0.0269829 0.111037 0.0860472" pos="0.308963 2.98596 0.206047" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.160391 0.481174 0.213855 1"/>
    <geom name="box_50" size="0.0145326 0.102671 0.130499" pos="0.317329 2.94244 0.250499" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.502523 0.201009 0.452271 1"/>
    <geom name="box_51" size="0.0223255 0.103329 0.132347" pos="0.316671 2.90358 0.252347" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.870603 0.460908 0.153636 1"/>
    <geom name="box_52" size="0.017395 0.135014 0.112895" pos="0.284986 2.86186 0.232895" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.796159 0.702493 0.187332 1"/>
    <geom name="box_53" size="0.0138712 0.139022 0.0882197" pos="0.280979 2.8286 0.20822" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.552006 0.301094 0.150547 1"/>
    <geom name="box_54" size="0.0158714 0.140905 0.0990864" pos="0.279095 2.72719 0.219086" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.589641 0.321622 0.160811 1"/>
    <geom name="box_55" size="0.376183 0.17 0.018" pos="0.26 2.99723 0.44" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.900282 0.900282 0.880276 1"/>
    <geom name="box_56" size="0.0273425 0.150776 0.107073" pos="0.269224 3.23208 0.565073" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.146824 0.440472 0.195765 1"/>
    <geom name="box_57" size="0.0132698 0.131671 0.114449" pos="0.288329 3.14521 0.572449" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.125004 0.312511 0.781278 1"/>
    <geom name="box_58" size="0.0168849 0.127123 0.127931" pos="0.292877 2.97496 0.585931" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.704464 0.112714 0.0939286 1"/>
    <geom name="box_59" size="0.376183 0.17 0.018" pos="0.26 2.99723 0.82" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.900282 0.900282 0.880276 1"/>
    <geom name="box_60" size="0.0192827 0.136462 0.108029" pos="0.283538 3.03763 0.946029" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.151125 0.151125 0.151125 1"/>
    <geom name="box_61" size="0.376183 0.17 0.018" pos="0.26 2.99723 1.2" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.900282 0.900282 0.880276 1"/>
    <geom name="box_62" size="0.0133429 0.139138 0.102486" pos="0.280862 3.23993 1.32049" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.744148 0.119064 0.0992197 1"/>
    <geom name="box_63" size="0.0277718 0.126304 0.140541" pos="0.293696 3.15682 1.35854" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.121262 0.303156 0.75789 1"/>
    <geom name="box_64" size="0.376183 0.17 0.018" pos="0.26 2.99723 1.58" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.900282 0.900282 0.880276 1"/>
    <geom name="box_65" size="0.0180204 0.151719 0.0813638" pos="0.268281 2.83615 1.67936" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.80685 0.129096 0.10758 1"/>
    <geom name="box_66" size="0.0207332 0.123577 0.0922507" pos="0.296423 2.76171 1.69025" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.0967344 0.193469 0.580407 1"/>
    <geom name="box_67" size="0.0287316 0.107903 0.0782313" pos="0.312097 2.71025 1.67623" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.500273 0.200109 0.450246 1"/>
    <geom name="box_68" size="0.018 0.17 0.99" pos="8.25352 0.26 0.99" type="box" contype="0" conaffinity="0" rgba="0.574974 0.417319 0.259665 1"/>
    <geom name="box_69" size="0.018 0.17 0.99" pos="9.21184 0.26 0.99" type="box" contype="0" conaffinity="0" rgba="0.574974 0.417319 0.259665 1"/>
    <geom name="box_70" size="0.461158 0.005 0.99" pos="8.73268 0.095 0.99" type="box" contype="0" conaffinity="0" rgba="0.597239 0.43348 0.269721 1"/>
    <geom name="box_71" size="0.461158 0.17 0.018" pos="8.73268 0.26 1.962" type="box" contype="0" conaffinity="0" rgba="0.574974 0.417319 0.259665 1"/>
    <geom name="box_72" size="0.461158 0.17 0.06" pos="8.73268 0.26 0.06" type="box" contype="0" conaffinity="0" rgba="0.574974 0.417319 0.259665 1"/>
    <geom name="box_73" size="0.0225367 0.145499 0.119334" pos="8.30406 0.274501 0.239334" type="box" contype="0" conaffinity="0" rgba="0.150359 0.150359 0.150359 1"/>
    <geom name="box_74" size="0.0233827 0.105039 0.0837286" pos="8.35198 0.314961 0.203729" type="box" contype="0" conaffinity="0" rgba="0.139938 0.419814 0.186584 1"/>
    <geom name="box_75" size="0.0132371 0.147343 0.0778715" pos="8.42577 0.272657 0.197871" type="box" contype="0" conaffinity="0" rgba="0.533244 0.29086 0.14543 1"/>
    <geom name="box_76" size="0.0266291 0.10779 0.139462" pos="8.58908 0.31221 0.259462" type="box" contype="0" conaffinity="0" rgba="0.476779 0.190712 0.429101 1"/>
    <geom name="box_77" size="0.0265897 0.102973 0.0999095" pos="9.08873 0.317027 0.219909" type="box" contype="0" conaffinity="0" rgba="0.791051 0.126568 0.105473 1"/>
    <geom name="box_78" size="0.0252824 0.098727 0.10412" pos="9.1426 0.321273 0.22412" type="box" contype="0" conaffinity="0" rgba="0.15114 0.15114 0.15114 1"/>
    <geom name="box_79" size="0.461158 0.17 0.018" pos="8.73268 0.26 0.44" type="box" contype="0" conaffinity="0" rgba="0.574974 0.417319 0.259665 1"/>
    <geom name="box_80" size="0.0238401 0.126539 0.104331" pos="8.35155 0.293461 0.562331" type="box" contype="0" conaffinity="0" rgba="0.095778 0.191556 0.574668 1"/>
    <geom name="box_81" size="0.0132245 0.156561 0.0805881" pos="8.43177 0.263439 0.538588" type="box" contype="0" conaffinity="0" rgba="0.965915 0.965915 0.912253 1"/>
    <geom name="box_82" size="0.0219957 0.112748 0.114453" pos="8.46899 0.307252 0.572453" type="box" contype="0" conaffinity="0" rgba="0.198481 0.545822 0.694682 1"/>
    <geom name="box_83" size="0.0120989 0.128062 0.100171" pos="8.50508 0.291938 0.55817" type="box" contype="0" conaffinity="0" rgba="0.854108 0.452175 0.150725 1"/>
    <geom name="box_84" size="0.021285 0.150477 0.128322" pos="8.54046 0.269524 0.586322" type="box" contype="0" conaffinity="0" rgba="0.964105 0.964105 0.910544 1"/>
    <geom name="box_85" size="0.018889 0.158594 0.134302" pos="8.58264 0.261406 0.592302" type="box" contype="0" conaffinity="0" rgba="0.149631 0.448894 0.199509 1"/>
    <geom name="box_86" size="0.0205235 0.15148 0.0850511" pos="8.62405 0.26852 0.543051" type="box" contype="0" conaffinity="0" rgba="0.102406 0.204811 0.614434 1"/>
    <geom name="box_87" size="0.0215704 0.147421 0.10823" pos="8.66814 0.272579 0.56623" type="box" contype="0" conaffinity="0" rgba="0.738011 0.118082 0.0984015 1"/>
    <geom name="box_88" size="0.0127994 0.150097 0.116218" pos="8.80791 0.269903 0.574218" type="box" contype="0" conaffinity="0" rgba="0.92334 0.92334 0.872043 1"/>
    <geom name="box_89" size="0.018038 0.110204 0.0883766" pos="8.87108 0.309796 0.546377" type="box" contype="0" conaffinity="0" rgba="0.800382 0.128061 0.106718 1"/>
    <geom name="box_90" size="0.461158 0.17 0.018" pos="8.73268 0.26 0.82" type="box" contype="0" conaffinity="0" rgba="0.574974 0.417319 0.259665 1"/>
    <geom name="box_91" size="0.0176421 0.114062 0.0873169" pos="8.67828 0.305938 0.925317" type="box" contype="0" conaffinity="0" rgba="0.808335 0.713237 0.190197 1"/>
    <geom name="box_92" size="0.0250702 0.0988815 0.122788" pos="8.723 0.321118 0.960788" type="box" contype="0" conaffinity="0" rgba="0.772952 0.123672 0.10306 1"/>
    <geom name="box_93" size="0.0256595 0.126536 0.121027" pos="8.82164 0.293464 0.959027" type="box" contype="0" conaffinity="0" rgba="0.88499 0.88499 0.835824 1"/>
    <geom name="box_94" size="0.017573 0.100034 0.114184" pos="8.89653 0.319966 0.952184" type="box" contype="0" conaffinity="0" rgba="0.787973 0.417162 0.139054 1"/>
    <geom name="box_95" size="0.0220922 0.142056 0.0860188" pos="8.93819 0.277944 0.924019" type="box" contype="0" conaffinity="0" rgba="0.474788 0.189915 0.427309 1"/>
    <geom name="box_96" size="0.0284177 0.145984 0.12334" pos="9.03732 0.274016 0.96134" type="box" contype="0" conaffinity="0" rgba="0.517617 0.282336 0.141168 1"/>
    <geom name="box_97" size="0.024866 0.110863 0.0869482" pos="9.0926 0.309137 0.924948" type="box" contype="0" conaffinity="0" rgba="0.820811 0.724245 0.193132 1"/>
    <geom name="box_98" size="0.461158 0.17 0.018" pos="8.73268 0.26 1.2" type="box" contype="0" conaffinity="0" rgba="0.574974 0.417319 0.259665 1"/>
    <geom name="box_99" size="0.0122331 0.0996513 0.113768" pos="8.29375 0.320349 1.33177" type="box" contype="0" conaffinity="0" rgba="0.490245 0.196098 0.44122 1"/>
    <geom name="box_100" size="0.0234727 0.146509 0.11723" pos="8.39214 0.273491 1.33523" type="box" contype="0" conaffinity="0" rgba="0.701411 0.112226 0.0935214 1"/>
    <geom name="box_101" size="0.0278909 0.155569 0.0894502" pos="8.53784 0.264431 1.30745" type="box" contype="0" conaffinity="0" rgba="0.104042 0.208085 0.624255 1"/>
    <geom name="box_102" size="0.0261515 0.111164 0.0903641" pos="8.88494 0.308836 1.30836" type="box" contype="0" conaffinity="0" rgba="0.199566 0.548807 0.698481 1"/>
    <geom name="box_103" size="0.0251407 0.107704 0.09516" pos="8.93823 0.312296 1.31316" type="box" contype="0" conaffinity="0" rgba="0.124795 0.311987 0.779966 1"/>
    <geom name="box_104" size="0.0236522 0.144336 0.133339" pos="9.03269 0.275664 1.35134" type="box" contype="0" conaffinity="0" rgba="0.90114 0.90114 0.851076 1"/>
    <geom name="box_105" size="0.0218395 0.13458 0.114686" pos="9.08018 0.28542 1.33269" type="box" contype="0" conaffinity="0" rgba="0.0956962 0.191392 0.574177 1"/>
    <geom name="box_106" size="0.461158 0.17 0.018" pos="8.73268 0.26 1.58" type="box" contype="0" conaffinity="0" rgba="0.574974 0.417319 0.259665 1"/>
    <geom name="box_107" size="0.0240622 0.154589 0.14041" pos="8.30558 0.265411 1.73841" type="box" contype="0" conaffinity="0" rgba="0.147079 0.147079 0.147079 1"/>
    <geom name="box_108" size="0.029184 0.127862 0.0963639" pos="8.36083 0.292138 1.69436" type="box" contype="0" conaffinity="0" rgba="0.156922 0.470766 0.209229 1"/>
    <geom name="box_109" size="0.0229131 0.0982746 0.0898786" pos="8.50807 0.321725 1.68788" type="box" contype="0" conaffinity="0" rgba="0.795223 0.421001 0.140334 1"/>
    <geom name="box_110" size="0.0276048 0.131286 0.132061" pos="8.56059 0.288714 1.73006" type="box" contype="0" conaffinity="0" rgba="0.146937 0.44081 0.195916 1"/>
    <geom name="box_111" size="0.0273578 0.102399 0.0835295" pos="9.06102 0.317601 1.68153" type="box" contype="0" conaffinity="0" rgba="0.1182 0.295501 0.738752 1"/>
    <geom name="box_112" size="0.0291893 0.117642 0.129186" pos="9.11956 0.302358 1.72719" type="box" contype="0" conaffinity="0" rgba="0.141786 0.141786 0.141786 1"/>
    <geom name="box_113" size="0.018 0.17 0.8" pos="1.21318 0.26 0.8" type="box" contype="0" conaffinity="0" rgba="0.578834 0.399922 0.231534 1"/>
    <geom name="box_114" size="0.018 0.17 0.8" pos="2.03065 0.26 0.8" type="box" contype="0" conaffinity="0" rgba="0.578834 0.399922 0.231534 1"/>
    <geom name="box_115" size="0.390735 0.005 0.8" pos="1.62191 0.095 0.8" type="box" contype="0" conaffinity="0" rgba="0.616178 0.425723 0.246471 1"/>
    <geom name="box_116" size="0.390735 0.17 0.018" pos="1.62191 0.26 1.582" type="box" contype="0" conaffinity="0" rgba="0.578834 0.399922 0.231534 1"/>
    <geom name="box_117" size="0.390735 0.17 0.06" pos="1.62191 0.26 0.06" type="box" contype="0" conaffinity="0" rgba="0.578834 0.399922 0.231534 1"/>
    <geom name="box_118" size="0.0185382 0.157913 0.114951" pos="1.46551 0.262087 0.234951" type="box" contype="0" conaffinity="0" rgba="0.861629 0.861629 0.813761 1"/>
    <geom name="box_119" size="0.0194957 0.111279 0.0839698" pos="1.88342 0.308721 0.20397" type="box" contype="0" conaffinity="0" rgba="0.100484 0.200969 0.602906 1"/>
    <geom name="box_120" size="0.390735 0.17 0.018" pos="1.62191 0.26 0.44" type="box" contype="0" conaffinity="0" rgba="0.578834 0.399922 0.231534 1"/>
    <geom name="box_121" size="0.0212826 0.141737 0.102469" pos="1.32016 0.278263 0.560469" type="box" contype="0" conaffinity="0" rgba="0.160489 0.481468 0.213986 1"/>
    <geom name="box_122" size="0.0138775 0.122252 0.138322" pos="1.35732 0.297748 0.596322" type="box" contype="0" conaffinity="0" rgba="0.205668 0.565588 0.71984 1"/>
    <geom name="box_123" size="0.0231852 0.15977 0.0971327" pos="1.39639 0.26023 0.555133" type="box" contype="0" conaffinity="0" rgba="0.197691 0.543649 0.691917 1"/>
    <geom name="box_124" size="0.0298351 0.103452 0.0936991" pos="1.45141 0.316548 0.551699" type="box" contype="0" conaffinity="0" rgba="0.105552 0.211104 0.633312 1"/>
    <geom name="box_125" size="0.0188539 0.124756 0.138118" pos="1.5021 0.295244 0.596118" type="box" contype="0" conaffinity="0" rgba="0.146959 0.440878 0.195946 1"/>
    <geom name="box_126" size="0.0255695 0.111196 0.0868542" pos="1.54852 0.308804 0.544854" type="box" contype="0" conaffinity="0" rgba="0.499289 0.199716 0.44936 1"/>
    <geom name="box_127" size="0.390735 0.17 0.018" pos="1.62191 0.26 0.82" type="box" contype="0" conaffinity="0" rgba="0.578834 0.399922 0.231534 1"/>
    <geom name="box_128" size="0.0137509 0.128127 0.120182" pos="1.25493 0.291873 0.958183" type="box" contype="0" conaffinity="0" rgba="0.46064 0.184256 0.414576 1"/>
    <geom name="box_129" size="0.0244274 0.152817 0.141631" pos="1.39464 0.267183 0.979631" type="box" contype="0" conaffinity="0" rgba="0.799919 0.705811 0.188216 1"/>
    <geom name="box_130" size="0.0252707 0.116632 0.0871182" pos="1.66853 0.303368 0.925118" type="box" contype="0" conaffinity="0" rgba="0.10483 0.20966 0.628979 1"/>
    <geom name="box_131" size="0.0246128 0.145499 0.123301" pos="1.84774 0.274501 0.961301" type="box" contype="0" conaffinity="0" rgba="0.111079 0.277697 0.694242 1"/>
    <geom name="box_132" size="0.0193737 0.149197 0.129964" pos="1.89372 0.270803 0.967964" type="box" contype="0" conaffinity="0" rgba="0.106892 0.213784 0.641351 1"/>
    <geom name="box_133" size="0.0240487 0.135199 0.0777584" pos="1.93915 0.284801 0.915758" type="box" contype="0" conaffinity="0" rgba="0.71328 0.114125 0.095104 1"/>
    <geom name="box_134" size="0.0199599 0.145774 0.114812" pos="1.98515 0.274226 0.952812" type="box" contype="0" conaffinity="0" rgba="0.157913 0.473739 0.210551 1"/>
    <geom name="box_135" size="0.390735 0.17 0.018" pos="1.62191 0.26 1.2" type="box" contype="0" conaffinity="0" rgba="0.578834 0.399922 0.231534 1"/>
    <geom name="box_136" size="0.0270883 0.141165 0.141483" pos="1.31338 0.278835 1.35948" type="box" contype="0" conaffinity="0" rgba="0.138728 0.416185 0.184971 1"/>
    <geom name="box_137" size="0.018912 0.0974572 0.106588" pos="1.65024 0.322543 1.32459" type="box" contype="0" conaffinity="0" rgba="0.518465 0.282799 0.1414 1"/>
    <geom name="box_138" size="0.0290969 0.130086 0.113554" pos="1.74087 0.289914 1.33155" type="box" contype="0" conaffinity="0" rgba="0.153965 0.461896 0.205287 1"/>
    <geom name="box_139" size="0.0296175 0.157497 0.112756" pos="1.84628 0.262503 1.33076" type="box" contype="0" conaffinity="0" rgba="0.140415 0.140415 0.140415 1"/>
    <geom name="box_140" size="0.0214651 0.117787 0.1406" pos="1.949 0.302213 1.3586" type="box" contype="0" conaffinity="0" rgba="0.189705 0.52169 0.663969 1"/>
    <geom name="box_141" size="0.0130434 0.123966 0.098996" pos="1.98551 0.296034 1.317" type="box" contype="0" conaffinity="0" rgba="0.535715 0.292208 0.146104 1"/>
    <geom name="box_142" size="0.018 0.17 0.99" pos="4.95346 8.70103 0.99" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.525389 0.362996 0.210156 1"/>
    <geom name="box_143" size="0.018 0.17 0.99" pos="4.07684 8.70103 0.99" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.525389 0.362996 0.210156 1"/>
    <geom name="box_144" size="0.420307 0.005 0.99" pos="4.51515 8.86603 0.99" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.551978 0.381366 0.220791 1"/>
    <geom name="box_145" size="0.420307 0.17 0.018" pos="4.51515 8.70103 1.962" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.525389 0.362996 0.210156 1"/>
    <geom name="box_146" size="0.420307 0.17 0.06" pos="4.51515 8.70103 0.06" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.525389 0.362996 0.210156 1"/>
    <geom name="box_147" size="0.0274036 0.119616 0.107951" pos="4.48744 8.66064 0.227951" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.157647 0.157647 0.157647 1"/>
    <geom name="box_148" size="0.0217043 0.0977906 0.136792" pos="4.4088 8.63882 0.256792" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.155633 0.155633 0.155633 1"/>
    <geom name="box_149" size="0.0280564 0.0979345 0.131472" pos="4.32783 8.63896 0.251472" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.564052 0.307665 0.153832 1"/>
    <geom name="box_150" size="0.0287764 0.101871 0.0882411" pos="4.2404 8.6429 0.208241" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.588775 0.32115 0.160575 1"/>
    <geom name="box_151" size="0.0168128 0.100727 0.127892" pos="4.19282 8.64176 0.247892" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.155677 0.155677 0.155677 1"/>
    <geom name="box_152" size="0.420307 0.17 0.018" pos="4.51515 8.70103 0.44" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.525389 0.362996 0.210156 1"/>
    <geom name="box_153" size="0.0169785 0.115753 0.11329" pos="4.86238 8.65678 0.57129" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.193922 0.533285 0.678726 1"/>
    <geom name="box_154" size="0.0243906 0.130302 0.106313" pos="4.81901 8.67133 0.564313" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.507349 0.20294 0.456614 1"/>
    <geom name="box_155" size="0.028617 0.151427 0.116578" pos="4.72632 8.69246 0.574578" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.931972 0.931972 0.880195 1"/>
    <geom name="box_156" size="0.0265469 0.126587 0.0836273" pos="4.66915 8.66761 0.541627" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.516459 0.281705 0.140852 1"/>
    <geom name="box_157" size="0.0273679 0.102015 0.0929954" pos="4.57256 8.64304 0.550995" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.143896 0.431687 0.191861 1"/>
    <geom name="box_158" size="0.0299938 0.157153 0.0871868" pos="4.19039 8.69818 0.545187" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.734819 0.117571 0.0979759 1"/>
    <geom name="box_159" size="0.0243588 0.103446 0.101314" pos="4.13404 8.64447 0.559314" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.0996329 0.199266 0.597797 1"/>
    <geom name="box_160" size="0.420307 0.17 0.018" pos="4.51515 8.70103 0.82" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.525389 0.362996 0.210156 1"/>
    <geom name="box_161" size="0.0268289 0.158897 0.0762696" pos="4.54456 8.69992 0.91427" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.102127 0.204255 0.612765 1"/>
    <geom name="box_162" size="0.0298749 0.150313 0.109882" pos="4.45958 8.69134 0.947882" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.0984524 0.196905 0.590714 1"/>
    <geom name="box_163" size="0.0231118 0.119981 0.115513" pos="4.16573 8.66101 0.953513" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.117192 0.292981 0.732452 1"/>
    <geom name="box_164" size="0.420307 0.17 0.018" pos="4.51515 8.70103 1.2" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.525389 0.362996 0.210156 1"/>
    <geom name="box_165" size="0.0141644 0.135813 0.134668" pos="4.91129 8.67684 1.35267" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.507601 0.276873 0.138437 1"/>
    <geom name="box_166" size="0.0197627 0.132649 0.142401" pos="4.87537 8.67368 1.3604" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.143905 0.143905 0.143905 1"/>
    <geom name="box_167" size="0.0235858 0.150095 0.131283" pos="4.83002 8.69112 1.34928" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.103407 0.206815 0.620444 1"/>
    <geom name="box_168" size="0.0293367 0.148918 0.112997" pos="4.60177 8.68995 1.331" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.208001 0.572003 0.728004 1"/>
    <geom name="box_169" size="0.0227766 0.157739 0.10856" pos="4.51044 8.69877 1.32656" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.79251 0.419564 0.139855 1"/>
    <geom name="box_170" size="0.0229631 0.127433 0.120004" pos="4.4627 8.66846 1.338" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.186084 0.511731 0.651295 1"/>
    <geom name="box_171" size="0.021459 0.12036 0.13249" pos="4.37101 8.66139 1.35049" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.11925 0.298126 0.745315 1"/>
    <geom name="box_172" size="0.0250658 0.127996 0.0939272" pos="4.29331 8.66902 1.31193" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.710823 0.113732 0.0947764 1"/>
    <geom name="box_173" size="0.0157332 0.15483 0.0869226" pos="4.25051 8.69586 1.30492" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.0980123 0.196025 0.588074 1"/>
    <geom name="box_174" size="0.0188269 0.120226 0.10294" pos="4.21395 8.66125 1.32094" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.784899 0.692558 0.184682 1"/>
    <geom name="box_175" size="0.420307 0.17 0.018" pos="4.51515 8.70103 1.58" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.525389 0.362996 0.210156 1"/>
    <geom name="box_176" size="0.0193761 0.11776 0.0836091" pos="4.87013 8.65879 1.68161" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.717655 0.114825 0.0956873 1"/>
    <geom name="box_177" size="0.0278416 0.150888 0.117371" pos="4.82092 8.69191 1.71537" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.206947 0.569104 0.724315 1"/>
    <geom name="box_178" size="0.0272363 0.150765 0.0911205" pos="4.46479 8.69179 1.68912" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.118191 0.295478 0.738696 1"/>
    <geom name="box_179" size="0.0158389 0.138738 0.107218" pos="4.41971 8.67977 1.70522" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.106651 0.213302 0.639905 1"/>
    <geom name="box_180" size="0.0199267 0.109106 0.124766" pos="4.38195 8.65013 1.72277" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.761051 0.121768 0.101474 1"/>
    <geom name="box_181" size="0.0171847 0.106476 0.127328" pos="4.34284 8.6475 1.72533" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.50644 0.202576 0.455796 1"/>
    <geom name="box_182" size="0.0191409 0.119726 0.13575" pos="4.30451 8.66075 1.73375" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.832077 0.832077 0.785851 1"/>
    <geom name="box_183" size="1.28667 0.660816 0.02" pos="6.11029 3.18924 0.72" type="box" contype="0" conaffinity="0" rgba="0.545618 0.376972 0.218247 1"/>
    <geom name="box_184" size="0.03 0.03 0.35" pos="4.88362 2.58843 0.35" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_185" size="0.03 0.03 0.35" pos="4.88362 3.79006 0.35" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_186" size="0.03 0.03 0.35" pos="7.33696 2.58843 0.35" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_187" size="0.03 0.03 0.35" pos="7.33696 3.79006 0.35" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_188" size="0.23 0.22 0.04" pos="6.11029 2.27843 0.46" type="box" contype="0" conaffinity="0" rgba="0.53322 0.106644 0.106644 1"/>
    <geom name="box_189" size="0.22 0.03 0.22" pos="6.11029 2.07843 0.75" type="box" contype="0" conaffinity="0" rgba="0.53322 0.106644 0.106644 1"/>
    <geom name="box_190" size="0.23 0.22 0.04" pos="6.11029 4.10006 0.46" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.123376 0.257033 0.801943 1"/>
    <geom name="box_191" size="0.22 0.03 0.22" pos="6.11029 4.30006 0.75" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.123376 0.257033 0.801943 1"/>
    <geom name="box_192" size="0.22 0.07 0.012" pos="5.69788 3.64233 0.752" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_193" size="0.22 0.07 0.012" pos="6.81883 3.02336 0.752" type="box" contype="0" conaffinity="0" rgba="0.85 0.85 0.85 1"/>
    <geom name="box_194" size="0.15 0.105 0.01" pos="6.94154 3.4778 0.75" quat="0.98941 0 0 -0.145145" type="box" contype="0" conaffinity="0" rgba="0.95 0.95 0.93 1"/>
    <geom name="box_195" size="0.15 0.105 0.01" pos="5.93547 3.27911 0.75" quat="0.996742 0 0 -0.0806602" type="box" contype="0" conaffinity="0" rgba="0.95 0.95 0.93 1"/>
    <geom name="box_196" size="0.22 0.07 0.012" pos="6.16076 2.92769 0.752" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_197" size="0.360844 0.222565 0.40166" pos="0.476991 8.64846 0.40166" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.596862 0.433206 0.269551 1"/>
    <geom name="box_198" size="0.340844 0.005 0.118887" pos="0.476991 8.4209 0.133887" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.566531 0.411192 0.255853 1"/>
    <geom name="box_199" size="0.06 0.008 0.01" pos="0.476991 8.4109 0.133887" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_200" size="0.340844 0.005 0.118887" pos="0.476991 8.4209 0.40166" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.575217 0.417496 0.259775 1"/>
    <geom name="box_201" size="0.06 0.008 0.01" pos="0.476991 8.4109 0.40166" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_202" size="0.340844 0.005 0.118887" pos="0.476991 8.4209 0.669434" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.611127 0.44356 0.275993 1"/>
    <geom name="box_203" size="0.06 0.008 0.01" pos="0.476991 8.4109 0.669434" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_204" size="0.228593 0.215623 0.19471" pos="9.54542 1.92549 0.19471" quat="0.0383742 0 0 0.999263" type="box" contype="0" conaffinity="0" rgba="0.639287 0.488867 0.310242 1"/>
    <geom name="box_205" size="0.205733 0.03 0.003" pos="9.54542 1.92549 0.391419" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_206" size="0.226457 0.275791 0.141407" pos="2.64307 6.23951 0.141407" quat="0.69288 0 0 0.721053" type="box" contype="0" conaffinity="0" rgba="0.727629 0.556422 0.353114 1"/>
    <geom name="box_207" size="0.203811 0.03 0.003" pos="2.64307 6.23951 0.284815" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_208" size="0.18 0.18 0.2" pos="5.48582 6.97515 0.2" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.535551 0.535551 0.556973 1"/>
    <geom name="box_209" size="1.24088 0.542791 0.02" pos="9.20568 14.66 0.72" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.57024 0.393984 0.228096 1"/>
    <geom name="box_210" size="0.03 0.03 0.35" pos="9.68847 13.4791 0.35" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_211" size="0.03 0.03 0.35" pos="8.72289 13.4791 0.35" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_212" size="0.03 0.03 0.35" pos="9.68847 15.8409 0.35" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_213" size="0.03 0.03 0.35" pos="8.72289 15.8409 0.35" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_214" size="0.23 0.22 0.04" pos="9.99847 14.3498 0.46" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.470829 0.0941659 0.0941659 1"/>
    <geom name="box_215" size="0.22 0.03 0.22" pos="10.1985 14.3498 0.75" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.470829 0.0941659 0.0941659 1"/>
    <geom name="box_216" size="0.23 0.22 0.04" pos="8.41289 14.3498 0.46" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.538591 0.107718 0.107718 1"/>
    <geom name="box_217" size="0.22 0.03 0.22" pos="8.21289 14.3498 0.75" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.538591 0.107718 0.107718 1"/>
    <geom name="box_218" size="0.23 0.22 0.04" pos="9.99847 15.5906 0.46" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.115302 0.240212 0.74946 1"/>
    <geom name="box_219" size="0.22 0.03 0.22" pos="10.1985 15.5906 0.75" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.115302 0.240212 0.74946 1"/>
    <geom name="box_220" size="0.23 0.22 0.04" pos="8.41289 15.5906 0.46" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.113371 0.113371 0.122819 1"/>
    <geom name="box_221" size="0.22 0.03 0.22" pos="8.21289 15.5906 0.75" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.113371 0.113371 0.122819 1"/>
    <geom name="box_222" size="0.23 0.22 0.04" pos="9.99847 16.8315 0.46" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.41475 0.41475 0.4424 1"/>
    <geom name="box_223" size="0.22 0.03 0.22" pos="10.1985 16.8315 0.75" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.41475 0.41475 0.4424 1"/>
    <geom name="box_224" size="0.12 0.09 0.0156568" pos="9.17722 14.6752 0.755657" quat="0.992594 0 0 -0.121479" type="box" contype="0" conaffinity="0" rgba="0.146827 0.146827 0.146827 1"/>
    <geom name="box_225" size="0.12 0.09 0.0287116" pos="9.17722 14.6752 0.800025" quat="0.999004 0 0 0.0446177" type="box" contype="0" conaffinity="0" rgba="0.149003 0.447008 0.19867 1"/>
    <geom name="box_226" size="0.12 0.09 0.0196975" pos="9.17722 14.6752 0.848434" quat="0.997228 0 0 -0.0744002" type="box" contype="0" conaffinity="0" rgba="0.549866 0.299927 0.149964 1"/>
    <geom name="box_227" size="0.12 0.09 0.0250354" pos="9.17722 14.6752 0.893167" quat="0.99417 0 0 -0.107823" type="box" contype="0" conaffinity="0" rgba="0.129091 0.322728 0.806821 1"/>
    <geom name="box_228" size="0.428295 0.254908 0.484264" pos="8.4661 19.6551 0.484264" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.577473 0.577473 0.596722 1"/>
    <geom name="box_229" size="0.408295 0.005 0.227132" pos="8.4661 19.3952 0.242132" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.534887 0.534887 0.552717 1"/>
    <geom name="box_230" size="0.06 0.008 0.01" pos="8.4661 19.3852 0.242132" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_231" size="0.408295 0.005 0.227132" pos="8.4661 19.3952 0.726396" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.614183 0.614183 0.634656 1"/>
    <geom name="box_232" size="0.06 0.008 0.01" pos="8.4661 19.3852 0.726396" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_233" size="0.383551 0.270093 0.515281" pos="0.360093 12.3835 0.515281" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.622128 0.451544 0.280961 1"/>
    <geom name="box_234" size="0.363551 0.005 0.15676" pos="0.635186 12.3835 0.17176" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.585085 0.424659 0.264232 1"/>
    <geom name="box_235" size="0.06 0.008 0.01" pos="0.645186 12.3835 0.17176" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_236" size="0.363551 0.005 0.15676" pos="0.635186 12.3835 0.515281" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.626926 0.455027 0.283128 1"/>
    <geom name="box_237" size="0.06 0.008 0.01" pos="0.645186 12.3835 0.515281" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_238" size="0.363551 0.005 0.15676" pos="0.635186 12.3835 0.858802" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.593923 0.431073 0.268223 1"/>
    <geom name="box_239" size="0.06 0.008 0.01" pos="0.645186 12.3835 0.858802" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_240" size="0.18 0.18 0.2" pos="5.76243 15.1787 0.2" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.850863 0.850863 0.831955 1"/>
    <geom name="box_241" size="0.219069 0.190942 0.121048" pos="6.31379 19.3792 0.121048" quat="-0.0343466 0 0 0.99941" type="box" contype="0" conaffinity="0" rgba="0.716767 0.548116 0.347843 1"/>
    <geom name="box_242" size="0.197162 0.03 0.003" pos="6.31379 19.3792 0.244097" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_243" size="0.284417 0.233347 0.142663" pos="6.34043 19.4339 0.38876" quat="0.0158362 0 0 0.999875" type="box" contype="0" conaffinity="0" rgba="0.687589 0.525803 0.333683 1"/>
    <geom name="box_244" size="0.255975 0.03 0.003" pos="6.34043 19.4339 0.533423" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_245" size="0.274818 0.18073 0.220793" pos="2.02274 12.7427 0.220793" quat="-0.726533 0 0 0.687131" type="box" contype="0" conaffinity="0" rgba="0.670967 0.513092 0.325616 1"/>
    <geom name="box_246" size="0.247336 0.03 0.003" pos="2.02274 12.7427 0.443587" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_247" size="0.20085 0.256945 0.148314" pos="2.01622 12.7575 0.593901" quat="-0.734893 0 0 0.678183" type="box" contype="0" conaffinity="0" rgba="0.639681 0.489168 0.310433 1"/>
    <geom name="box_248" size="0.180765 0.03 0.003" pos="2.01622 12.7575 0.744215" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_249" size="0.272048 0.217126 0.186929" pos="2.01921 12.7575 0.933145" quat="-0.671404 0 0 0.741092" type="box" contype="0" conaffinity="0" rgba="0.727527 0.556344 0.353064 1"/>
    <geom name="box_250" size="0.244844 0.03 0.003" pos="2.01921 12.7575 1.12207" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_251" size="0.250598 0.243648 0.204177" pos="6.06798 10.7348 0.204177" quat="0.661386 0 0 0.750045" type="box" contype="0" conaffinity="0" rgba="0.674273 0.515621 0.327221 1"/>
    <geom name="box_252" size="0.225538 0.03 0.003" pos="6.06798 10.7348 0.410353" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_253" size="0.018 0.17 0.61" pos="0.26 16.3915 0.61" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.530635 0.366621 0.212254 1"/>
    <geom name="box_254" size="0.018 0.17 0.61" pos="0.26 15.4688 0.61" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.530635 0.366621 0.212254 1"/>
    <geom name="box_255" size="0.443331 0.005 0.61" pos="0.095 15.9302 0.61" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.495679 0.342469 0.198272 1"/>
    <geom name="box_256" size="0.443331 0.17 0.018" pos="0.26 15.9302 1.202" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.530635 0.366621 0.212254 1"/>
    <geom name="box_257" size="0.443331 0.17 0.06" pos="0.26 15.9302 0.06" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.530635 0.366621 0.212254 1"/>
    <geom name="box_258" size="0.13 0.11 0.09" pos="0.269518 16.1138 0.21" type="box" contype="0" conaffinity="0" rgba="0.118693 0.247277 0.771505 1"/>
    <geom name="box_259" size="0.13 0.11 0.09" pos="0.263984 15.7853 0.21" type="box" contype="0" conaffinity="0" rgba="0.112106 0.233553 0.728687 1"/>
    <geom name="box_260" size="0.443331 0.17 0.018" pos="0.26 15.9302 0.44" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.530635 0.366621 0.212254 1"/>
    <geom name="box_261" size="0.0259432 0.125849 0.139529" pos="0.294151 16.3375 0.597529" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.900871 0.900871 0.850822 1"/>
    <geom name="box_262" size="0.01346 0.15471 0.100886" pos="0.26529 16.0073 0.558886" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.155535 0.155535 0.155535 1"/>
    <geom name="box_263" size="0.0295877 0.131532 0.126918" pos="0.288468 15.9294 0.584918" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.461934 0.184773 0.41574 1"/>
    <geom name="box_264" size="0.0236059 0.0975092 0.131101" pos="0.322491 15.8246 0.589101" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.694249 0.11108 0.0925665 1"/>
    <geom name="box_265" size="0.0153117 0.13647 0.086479" pos="0.28353 15.7837 0.544479" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.520312 0.283807 0.141903 1"/>
    <geom name="box_266" size="0.443331 0.17 0.018" pos="0.26 15.9302 0.82" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.530635 0.366621 0.212254 1"/>
    <geom name="box_267" size="0.673243 0.367398 0.015" pos="1.98639 16.1279 0.725" type="box" contype="0" conaffinity="0" rgba="0.963103 0.963103 0.942166 1"/>
    <geom name="box_268" size="0.025 0.025 0.355" pos="1.35314 15.8005 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_269" size="0.025 0.025 0.355" pos="1.35314 16.4553 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_270" size="0.025 0.025 0.355" pos="2.61963 15.8005 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_271" size="0.025 0.025 0.355" pos="2.61963 16.4553 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_272" size="0.603243 0.01 0.25" pos="1.98639 16.4653 0.45" type="box" contype="0" conaffinity="0" rgba="0.935394 0.935394 0.915059 1"/>
    <geom name="box_273" size="0.2 0.307398 0.3" pos="2.40963 16.1279 0.33" type="box" contype="0" conaffinity="0" rgba="0.640386 0.640386 0.661732 1"/>
    <geom name="box_274" size="0.23 0.22 0.04" pos="2.07765 15.6105 0.46" type="box" contype="0" conaffinity="0" rgba="0.420083 0.420083 0.448089 1"/>
    <geom name="box_275" size="0.22 0.03 0.22" pos="2.07765 15.4105 0.75" type="box" contype="0" conaffinity="0" rgba="0.420083 0.420083 0.448089 1"/>
    <geom name="box_276" size="0.12 0.09 0.01" pos="1.98749 16.1768 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_277" size="0.02 0.02 0.1" pos="1.98749 16.1768 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_278" size="0.27 0.02 0.17" pos="1.98749 16.1768 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_279" size="0.22 0.07 0.012" pos="2.2408 15.973 0.752" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_280" size="0.67363 0.394568 0.015" pos="18.3684 1.88621 0.725" type="box" contype="0" conaffinity="0" rgba="0.199417 0.319067 0.618192 1"/>
    <geom name="box_281" size="0.025 0.025 0.355" pos="17.7348 1.53164 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_282" size="0.025 0.025 0.355" pos="17.7348 2.24078 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_283" size="0.025 0.025 0.355" pos="19.002 1.53164 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_284" size="0.025 0.025 0.355" pos="19.002 2.24078 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_285" size="0.60363 0.01 0.25" pos="18.3684 2.25078 0.45" type="box" contype="0" conaffinity="0" rgba="0.204798 0.327676 0.634873 1"/>
    <geom name="box_286" size="0.2 0.334568 0.3" pos="18.792 1.88621 0.33" type="box" contype="0" conaffinity="0" rgba="0.55859 0.55859 0.57721 1"/>
    <geom name="box_287" size="0.23 0.22 0.04" pos="18.3254 1.34164 0.46" type="box" contype="0" conaffinity="0" rgba="0.53954 0.107908 0.107908 1"/>
    <geom name="box_288" size="0.22 0.03 0.22" pos="18.3254 1.14164 0.75" type="box" contype="0" conaffinity="0" rgba="0.53954 0.107908 0.107908 1"/>
    <geom name="box_289" size="0.12 0.09 0.01" pos="18.279 1.67723 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_290" size="0.02 0.02 0.1" pos="18.279 1.67723 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_291" size="0.27 0.02 0.17" pos="18.279 1.67723 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_292" size="0.22 0.07 0.012" pos="18.1946 2.13184 0.752" type="box" contype="0" conaffinity="0" rgba="0.85 0.85 0.85 1"/>
    <geom name="box_293" size="0.12 0.09 0.0290853" pos="18.7764 1.73915 0.769085" quat="0.995142 0 0 0.0984508" type="box" contype="0" conaffinity="0" rgba="0.857157 0.756315 0.201684 1"/>
    <geom name="box_294" size="0.12 0.09 0.0232715" pos="18.7764 1.73915 0.821442" quat="0.997394 0 0 0.0721469" type="box" contype="0" conaffinity="0" rgba="0.122779 0.306948 0.767371 1"/>
    <geom name="box_295" size="0.12 0.09 0.0190252" pos="18.7764 1.73915 0.863739" quat="0.999607 0 0 0.0280393" type="box" contype="0" conaffinity="0" rgba="0.12839 0.320976 0.80244 1"/>
    <geom name="box_296" size="0.70475 0.389778 0.015" pos="16.8375 6.84198 0.725" type="box" contype="0" conaffinity="0" rgba="0.593367 0.604155 0.625732 1"/>
    <geom name="box_297" size="0.025 0.025 0.355" pos="16.1728 6.4922 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_298" size="0.025 0.025 0.355" pos="16.1728 7.19175 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_299" size="0.025 0.025 0.355" pos="17.5023 6.4922 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_300" size="0.025 0.025 0.355" pos="17.5023 7.19175 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_301" size="0.63475 0.01 0.25" pos="16.8375 7.20175 0.45" type="box" contype="0" conaffinity="0" rgba="0.587938 0.598628 0.620007 1"/>
    <geom name="box_302" size="0.2 0.329778 0.3" pos="17.2923 6.84198 0.33" type="box" contype="0" conaffinity="0" rgba="0.578154 0.578154 0.597426 1"/>
    <geom name="box_303" size="0.23 0.22 0.04" pos="16.6717 6.3022 0.46" type="box" contype="0" conaffinity="0" rgba="0.127474 0.265571 0.828581 1"/>
    <geom name="box_304" size="0.22 0.03 0.22" pos="16.6717 6.1022 0.75" type="box" contype="0" conaffinity="0" rgba="0.127474 0.265571 0.828581 1"/>
    <geom name="box_305" size="0.12 0.09 0.01" pos="16.8061 6.75958 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_306" size="0.02 0.02 0.1" pos="16.8061 6.75958 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_307" size="0.27 0.02 0.17" pos="16.8061 6.75958 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_308" size="0.22 0.07 0.012" pos="17.0061 7.10737 0.752" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_309" size="0.12 0.09 0.0165466" pos="17.2723 6.71105 0.756547" quat="0.995066 0 0 0.0992148" type="box" contype="0" conaffinity="0" rgba="0.141925 0.141925 0.141925 1"/>
    <geom name="box_310" size="0.12 0.09 0.028703" pos="17.2723 6.71105 0.801796" quat="0.997595 0 0 0.0693152" type="box" contype="0" conaffinity="0" rgba="0.843417 0.843417 0.796561 1"/>
    <geom name="box_311" size="0.15 0.105 0.01" pos="16.5838 7.04301 0.75" quat="0.994475 0 0 -0.104971" type="box" contype="0" conaffinity="0" rgba="0.95 0.95 0.93 1"/>
    <geom name="box_312" size="0.747699 0.400861 0.015" pos="14.7415 0.892524 0.725" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.188198 0.301117 0.583413 1"/>
    <geom name="box_313" size="0.025 0.025 0.355" pos="15.4492 1.25339 0.355" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_314" size="0.025 0.025 0.355" pos="15.4492 0.531664 0.355" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_315" size="0.025 0.025 0.355" pos="14.0338 1.25339 0.355" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_316" size="0.025 0.025 0.355" pos="14.0338 0.531664 0.355" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_317" size="0.677699 0.01 0.25" pos="14.7415 0.521664 0.45" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.194099 0.310558 0.601706 1"/>
    <geom name="box_318" size="0.2 0.340861 0.3" pos="15.2392 0.892524 0.33" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.59333 0.59333 0.613108 1"/>
    <geom name="box_319" size="0.23 0.22 0.04" pos="14.7234 1.44339 0.46" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.468209 0.0936418 0.0936418 1"/>
    <geom name="box_320" size="0.22 0.03 0.22" pos="14.7234 1.64339 0.75" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.468209 0.0936418 0.0936418 1"/>
    <geom name="box_321" size="0.12 0.09 0.01" pos="14.4001 0.999412 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_322" size="0.02 0.02 0.1" pos="14.4001 0.999412 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_323" size="0.27 0.02 0.17" pos="14.4001 0.999412 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_324" size="0.22 0.07 0.012" pos="14.7319 0.748931 0.752" type="box" contype="0" conaffinity="0" rgba="0.85 0.85 0.85 1"/>
    <geom name="box_325" size="0.636963 0.415614 0.015" pos="11.7537 1.43276 0.725" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.561984 0.38828 0.224793 1"/>
    <geom name="box_326" size="0.025 0.025 0.355" pos="12.1293 0.835794 0.355" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_327" size="0.025 0.025 0.355" pos="11.3781 0.835794 0.355" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_328" size="0.025 0.025 0.355" pos="12.1293 2.02972 0.355" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_329" size="0.025 0.025 0.355" pos="11.3781 2.02972 0.355" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_330" size="0.566963 0.01 0.25" pos="11.3681 1.43276 0.45" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.581872 0.40202 0.232749 1"/>
    <geom name="box_331" size="0.2 0.355614 0.3" pos="11.7537 1.81972 0.33" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.591037 0.591037 0.610739 1"/>
    <geom name="box_332" size="0.23 0.22 0.04" pos="12.3193 1.42067 0.46" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.44134 0.44134 0.470763 1"/>
    <geom name="box_333" size="0.22 0.03 0.22" pos="12.5193 1.42067 0.75" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.44134 0.44134 0.470763 1"/>
    <geom name="box_334" size="0.12 0.09 0.01" pos="11.7297 1.27473 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_335" size="0.02 0.02 0.1" pos="11.7297 1.27473 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_336" size="0.27 0.02 0.17" pos="11.7297 1.27473 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_337" size="0.22 0.07 0.012" pos="11.6854 0.926573 0.752" type="box" contype="0" conaffinity="0" rgba="0.85 0.85 0.85 1"/>
    <geom name="box_338" size="0.611169 0.377988 0.015" pos="14.26 4.67098 0.725" type="box" contype="0" conaffinity="0" rgba="0.935897 0.935897 0.915551 1"/>
    <geom name="box_339" size="0.025 0.025 0.355" pos="13.6888 4.33299 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_340" size="0.025 0.025 0.355" pos="13.6888 5.00896 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_341" size="0.025 0.025 0.355" pos="14.8312 4.33299 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_342" size="0.025 0.025 0.355" pos="14.8312 5.00896 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_343" size="0.541169 0.01 0.25" pos="14.26 5.01896 0.45" type="box" contype="0" conaffinity="0" rgba="0.86755 0.86755 0.84869 1"/>
    <geom name="box_344" size="0.2 0.317988 0.3" pos="14.6212 4.67098 0.33" type="box" contype="0" conaffinity="0" rgba="0.574945 0.574945 0.594109 1"/>
    <geom name="box_345" size="0.23 0.22 0.04" pos="14.3243 4.14299 0.46" type="box" contype="0" conaffinity="0" rgba="0.123213 0.256693 0.800883 1"/>
    <geom name="box_346" size="0.22 0.03 0.22" pos="14.3243 3.94299 0.75" type="box" contype="0" conaffinity="0" rgba="0.123213 0.256693 0.800883 1"/>
    <geom name="box_347" size="0.12 0.09 0.01" pos="14.3895 4.65996 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_348" size="0.02 0.02 0.1" pos="14.3895 4.65996 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_349" size="0.27 0.02 0.17" pos="14.3895 4.65996 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_350" size="0.22 0.07 0.012" pos="13.9156 4.44325 0.752" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_351" size="0.15 0.105 0.01" pos="13.8532 4.81311 0.75" quat="0.983869 0 0 -0.178888" type="box" contype="0" conaffinity="0" rgba="0.95 0.95 0.93 1"/>
    <geom name="box_352" size="0.706996 0.362314 0.015" pos="19.1208 5.38366 0.725" type="box" contype="0" conaffinity="0" rgba="0.897898 0.897898 0.878379 1"/>
    <geom name="box_353" size="0.025 0.025 0.355" pos="18.4538 5.06135 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_354" size="0.025 0.025 0.355" pos="18.4538 5.70598 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_355" size="0.025 0.025 0.355" pos="19.7878 5.06135 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_356" size="0.025 0.025 0.355" pos="19.7878 5.70598 0.355" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_357" size="0.636996 0.01 0.25" pos="19.1208 5.71598 0.45" type="box" contype="0" conaffinity="0" rgba="0.836327 0.836327 0.818146 1"/>
    <geom name="box_358" size="0.2 0.302314 0.3" pos="19.5778 5.38366 0.33" type="box" contype="0" conaffinity="0" rgba="0.626967 0.626967 0.647866 1"/>
    <geom name="box_359" size="0.23 0.22 0.04" pos="19.1553 4.87135 0.46" type="box" contype="0" conaffinity="0" rgba="0.119058 0.248037 0.773877 1"/>
    <geom name="box_360" size="0.22 0.03 0.22" pos="19.1553 4.67135 0.75" type="box" contype="0" conaffinity="0" rgba="0.119058 0.248037 0.773877 1"/>
    <geom name="box_361" size="0.12 0.09 0.01" pos="18.8958 5.40035 0.75" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_362" size="0.02 0.02 0.1" pos="18.8958 5.40035 0.86" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_363" size="0.27 0.02 0.17" pos="18.8958 5.40035 1.1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_364" size="0.22 0.07 0.012" pos="19.3684 5.16996 0.752" type="box" contype="0" conaffinity="0" rgba="0.85 0.85 0.85 1"/>
    <geom name="box_365" size="0.15 0.105 0.01" pos="19.6311 5.43471 0.75" quat="0.999582 0 0 0.0289241" type="box" contype="0" conaffinity="0" rgba="0.95 0.95 0.93 1"/>
    <geom name="box_366" size="0.353497 0.243062 0.538958" pos="19.6669 7.2737 0.538958" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.580428 0.421279 0.262129 1"/>
    <geom name="box_367" size="0.333497 0.005 0.254479" pos="19.4189 7.2737 0.269479" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.543019 0.394126 0.245234 1"/>
    <geom name="box_368" size="0.06 0.008 0.01" pos="19.4089 7.2737 0.269479" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_369" size="0.333497 0.005 0.254479" pos="19.4189 7.2737 0.808438" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.557116 0.404358 0.251601 1"/>
    <geom name="box_370" size="0.06 0.008 0.01" pos="19.4089 7.2737 0.808438" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <geom name="box_371" size="0.16 0.16 0.2" pos="11.3623 5.85376 0.2" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.111696 0.232701 0.726027 1"/>
    <geom name="box_372" size="0.17 0.17 0.012" pos="11.3623 5.85376 0.41" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.101946 0.183502 0.611674 1"/>
    <geom name="box_373" size="0.16 0.16 0.2" pos="14.8032 6.95937 0.2" type="box" contype="0" conaffinity="0" rgba="0.116047 0.241764 0.754304 1"/>
    <geom name="box_374" size="0.17 0.17 0.012" pos="14.8032 6.95937 0.41" type="box" contype="0" conaffinity="0" rgba="0.102104 0.183787 0.612622 1"/>
    <geom name="box_375" size="0.32424 0.208949 0.138866" pos="17.2011 3.93886 0.138866" quat="-0.678691 0 0 0.734424" type="box" contype="0" conaffinity="0" rgba="0.685157 0.523943 0.332502 1"/>
    <geom name="box_376" size="0.291816 0.03 0.003" pos="17.2011 3.93886 0.279732" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_377" size="0.293167 0.253407 0.154443" pos="17.2034 3.94094 0.436175" quat="-0.728315 0 0 0.685243" type="box" contype="0" conaffinity="0" rgba="0.629445 0.48134 0.305466 1"/>
    <geom name="box_378" size="0.26385 0.03 0.003" pos="17.2034 3.94094 0.592618" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_379" size="0.201013 0.218974 0.249646" pos="17.2086 3.9418 0.844264" quat="-0.710028 0 0 0.704173" type="box" contype="0" conaffinity="0" rgba="0.667646 0.510553 0.324005 1"/>
    <geom name="box_380" size="0.180912 0.03 0.003" pos="17.2086 3.9418 1.09591" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.8 0.7 0.5 1"/>
    <geom name="box_381" size="0.9 0.4 0.2" pos="12.8309 13.2981 0.22" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.126268 0.378803 0.252535 1"/>
    <geom name="box_382" size="0.9 0.09 0.2" pos="12.5109 13.2981 0.6" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.13305 0.39915 0.2661 1"/>
    <geom name="box_383" size="0.08 0.4 0.3" pos="12.8309 14.2781 0.32" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.126268 0.378803 0.252535 1"/>
    <geom name="box_384" size="0.08 0.4 0.3" pos="12.8309 12.3181 0.32" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.126268 0.378803 0.252535 1"/>
    <geom name="box_385" size="0.28 0.32 0.06" pos="12.8509 13.7481 0.47" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.132022 0.396065 0.264043 1"/>
    <geom name="box_386" size="0.28 0.32 0.06" pos="12.8509 13.2981 0.47" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.118634 0.355902 0.237268 1"/>
    <geom name="box_387" size="0.28 0.32 0.06" pos="12.8509 12.8481 0.47" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.122615 0.367845 0.24523 1"/>
    <geom name="box_388" size="0.7 0.4 0.2" pos="14.1309 14.6481 0.22" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.126268 0.378803 0.252535 1"/>
    <geom name="box_389" size="0.7 0.09 0.2" pos="14.1309 14.9681 0.6" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.131021 0.393064 0.262043 1"/>
    <geom name="box_390" size="0.08 0.4 0.3" pos="14.9109 14.6481 0.32" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.126268 0.378803 0.252535 1"/>
    <geom name="box_391" size="0.08 0.4 0.3" pos="13.3509 14.6481 0.32" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.126268 0.378803 0.252535 1"/>
    <geom name="box_392" size="0.33 0.32 0.06" pos="14.4809 14.6281 0.47" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.135814 0.407443 0.271629 1"/>
    <geom name="box_393" size="0.33 0.32 0.06" pos="13.7809 14.6281 0.47" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.125893 0.377678 0.251785 1"/>
    <geom name="box_394" size="0.7 0.4 0.2" pos="14.1309 11.9481 0.22" quat="-1 0 0 0" type="box" contype="0" conaffinity="0" rgba="0.126268 0.378803 0.252535 1"/>
    <geom name="box_395" size="0.7 0.09 0.2" pos="14.1309 11.6281 0.6" quat="-1 0 0 0" type="box" contype="0" conaffinity="0" rgba="0.118097 0.35429 0.236194 1"/>
    <geom name="box_396" size="0.08 0.4 0.3" pos="13.3509 11.9481 0.32" quat="-1 0 0 0" type="box" contype="0" conaffinity="0" rgba="0.126268 0.378803 0.252535 1"/>
    <geom name="box_397" size="0.08 0.4 0.3" pos="14.9109 11.9481 0.32" quat="-1 0 0 0" type="box" contype="0" conaffinity="0" rgba="0.126268 0.378803 0.252535 1"/>
    <geom name="box_398" size="0.33 0.32 0.06" pos="13.7809 11.9681 0.47" quat="-1 0 0 0" type="box" contype="0" conaffinity="0" rgba="0.119947 0.359841 0.239894 1"/>
    <geom name="box_399" size="0.33 0.32 0.06" pos="14.4809 11.9681 0.47" quat="-1 0 0 0" type="box" contype="0" conaffinity="0" rgba="0.123594 0.370782 0.247188 1"/>
    <geom name="box_400" size="0.55 0.35 0.025" pos="14.0309 13.2981 0.43" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.432237 0.288158 0.172895 1"/>
    <geom name="box_401" size="0.025 0.025 0.2" pos="13.7309 13.7981 0.2" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.432237 0.288158 0.172895 1"/>
    <geom name="box_402" size="0.025 0.025 0.2" pos="14.3309 13.7981 0.2" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.432237 0.288158 0.172895 1"/>
    <geom name="box_403" size="0.025 0.025 0.2" pos="13.7309 12.7981 0.2" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.432237 0.288158 0.172895 1"/>
    <geom name="box_404" size="0.025 0.025 0.2" pos="14.3309 12.7981 0.2" quat="-0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.432237 0.288158 0.172895 1"/>
    <geom name="box_405" size="0.15 0.105 0.01" pos="13.959 13.0711 0.465" quat="0.999425 0 0 0.0338952" type="box" contype="0" conaffinity="0" rgba="0.95 0.95 0.93 1"/>
    <geom name="box_406" size="0.12 0.09 0.0171705" pos="13.8883 13.6561 0.472171" quat="0.99071 0 0 0.13599" type="box" contype="0" conaffinity="0" rgba="0.160458 0.481373 0.213944 1"/>
    <geom name="box_407" size="0.12 0.09 0.0163354" pos="13.8883 13.6561 0.505676" quat="0.993101 0 0 -0.117259" type="box" contype="0" conaffinity="0" rgba="0.101017 0.202034 0.606102 1"/>
    <geom name="box_408" size="0.018 0.17 0.61" pos="10.7414 15.8888 0.61" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.847951 0.847951 0.829108 1"/>
    <geom name="box_409" size="0.018 0.17 0.61" pos="10.7414 14.786 0.61" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.847951 0.847951 0.829108 1"/>
    <geom name="box_410" size="0.533429 0.005 0.61" pos="10.5764 15.3374 0.61" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.800231 0.800231 0.782448 1"/>
    <geom name="box_411" size="0.533429 0.17 0.018" pos="10.7414 15.3374 1.202" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.847951 0.847951 0.829108 1"/>
    <geom name="box_412" size="0.533429 0.17 0.06" pos="10.7414 15.3374 0.06" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.847951 0.847951 0.829108 1"/>
    <geom name="box_413" size="0.533429 0.17 0.018" pos="10.7414 15.3374 0.44" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.847951 0.847951 0.829108 1"/>
    <geom name="box_414" size="0.13 0.11 0.09" pos="10.75 15.59 0.548" type="box" contype="0" conaffinity="0" rgba="0.117162 0.244088 0.761556 1"/>
    <geom name="box_415" size="0.533429 0.17 0.018" pos="10.7414 15.3374 0.82" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.847951 0.847951 0.829108 1"/>
    <geom name="box_416" size="0.0268946 0.130426 0.11778" pos="10.771 15.5185 0.95578" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.948903 0.948903 0.896186 1"/>
    <geom name="box_417" size="0.0221323 0.0976699 0.143757" pos="10.8038 15.4675 0.981757" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.159527 0.159527 0.159527 1"/>
    <geom name="box_418" size="0.0166137 0.125961 0.11788" pos="10.7755 15.1123 0.95588" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.512179 0.204872 0.460961 1"/>
    <geom name="box_419" size="0.0141072 0.155739 0.120581" pos="10.7457 15.0796 0.958581" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.203055 0.558402 0.710693 1"/>
    <geom name="box_420" size="0.0283914 0.104841 0.142041" pos="10.7966 15.002 0.980041" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.852256 0.451194 0.150398 1"/>
    <geom name="box_421" size="0.0143135 0.0976951 0.0905126" pos="10.8037 14.9572 0.928513" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.149019 0.447057 0.198692 1"/>
    <geom name="box_422" size="0.0132445 0.149811 0.135338" pos="10.7516 14.9277 0.973338" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.878638 0.465161 0.155054 1"/>
    <geom name="box_423" size="0.018 0.17 0.61" pos="10.7414 18.167 0.61" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.580279 0.42117 0.262061 1"/>
    <geom name="box_424" size="0.018 0.17 0.61" pos="10.7414 17.01 0.61" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.580279 0.42117 0.262061 1"/>
    <geom name="box_425" size="0.560485 0.005 0.61" pos="10.5764 17.5885 0.61" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.621174 0.450852 0.28053 1"/>
    <geom name="box_426" size="0.560485 0.17 0.018" pos="10.7414 17.5885 1.202" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.580279 0.42117 0.262061 1"/>
    <geom name="box_427" size="0.560485 0.17 0.06" pos="10.7414 17.5885 0.06" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.580279 0.42117 0.262061 1"/>
    <geom name="box_428" size="0.0257553 0.0971431 0.11983" pos="10.8043 17.445 0.23983" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.531184 0.212473 0.478065 1"/>
    <geom name="box_429" size="0.560485 0.17 0.018" pos="10.7414 17.5885 0.44" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.580279 0.42117 0.262061 1"/>
    <geom name="box_430" size="0.0238777 0.118453 0.121598" pos="10.783 18.0684 0.579598" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.155523 0.466569 0.207364 1"/>
    <geom name="box_431" size="0.0168006 0.154236 0.0792561" pos="10.7472 18.0257 0.537256" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.104625 0.20925 0.627751 1"/>
    <geom name="box_432" size="0.0170072 0.10795 0.0778597" pos="10.7935 17.868 0.53586" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.847226 0.747553 0.199347 1"/>
    <geom name="box_433" size="0.0206077 0.0994237 0.124192" pos="10.802 17.7665 0.582192" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.190389 0.52357 0.666361 1"/>
    <geom name="box_434" size="0.0129572 0.120279 0.134845" pos="10.7812 17.6411 0.592845" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.469978 0.187991 0.42298 1"/>
    <geom name="box_435" size="0.0216868 0.134984 0.115942" pos="10.7664 17.3994 0.573942" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.510179 0.204072 0.459161 1"/>
    <geom name="box_436" size="0.0230408 0.10393 0.126054" pos="10.7975 17.2598 0.584054" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.14856 0.14856 0.14856 1"/>
    <geom name="box_437" size="0.0120242 0.115126 0.0975785" pos="10.7863 17.2227 0.555578" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.110885 0.277211 0.693029 1"/>
    <geom name="box_438" size="0.0239153 0.124966 0.114075" pos="10.7765 17.1848 0.572075" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.159762 0.159762 0.159762 1"/>
    <geom name="box_439" size="0.0136613 0.102404 0.0953395" pos="10.799 17.0552 0.55334" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.160343 0.160343 0.160343 1"/>
    <geom name="box_440" size="0.560485 0.17 0.018" pos="10.7414 17.5885 0.82" quat="0.707107 0 0 -0.707107" type="box" contype="0" conaffinity="0" rgba="0.580279 0.42117 0.262061 1"/>
    <geom name="box_441" size="0.18 0.18 0.2" pos="16.7544 19.2345 0.2" type="box" contype="0" conaffinity="0" rgba="0.875786 0.875786 0.856324 1"/>
    <geom name="box_442" size="0.18 0.18 0.2" pos="19.0557 9.92486 0.2" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.64774 0.32387 0.185069 1"/>
    <geom name="box_443" size="0.16 0.16 0.2" pos="11.0825 12.9117 0.2" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.115889 0.241435 0.753276 1"/>
    <geom name="box_444" size="0.17 0.17 0.012" pos="11.0825 12.9117 0.41" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.0930948 0.167571 0.558569 1"/>
    <geom name="box_445" size="0.16 0.16 0.2" pos="19.105 16.3766 0.2" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.120624 0.2513 0.784054 1"/>
    <geom name="box_446" size="0.17 0.17 0.012" pos="19.105 16.3766 0.41" quat="0.707107 0 0 0.707107" type="box" contype="0" conaffinity="0" rgba="0.10574 0.190332 0.634441 1"/>
    <geom name="box_447" size="1.17258 0.519819 0.02" pos="13.6868 18.5193 0.72" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.208908 0.334252 0.647614 1"/>
    <geom name="box_448" size="0.03 0.03 0.35" pos="14.7994 18.9791 0.35" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_449" size="0.03 0.03 0.35" pos="14.7994 18.0594 0.35" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_450" size="0.03 0.03 0.35" pos="12.5743 18.9791 0.35" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_451" size="0.03 0.03 0.35" pos="12.5743 18.0594 0.35" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="box_452" size="0.23 0.22 0.04" pos="13.6868 19.2891 0.46" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.118878 0.247662 0.772705 1"/>
    <geom name="box_453" size="0.22 0.03 0.22" pos="13.6868 19.4891 0.75" quat="0 0 0 1" type="box" contype="0" conaffinity="0" rgba="0.118878 0.247662 0.772705 1"/>
    <geom name="box_454" size="0.23 0.22 0.04" pos="13.6868 17.7494 0.46" quat="-1 0 0 0" type="box" contype="0" conaffinity="0" rgba="0.440923 0.440923 0.470318 1"/>
    <geom name="box_455" size="0.22 0.03 0.22" pos="13.6868 17.5494 0.75" quat="-1 0 0 0" type="box" contype="0" conaffinity="0" rgba="0.440923 0.440923 0.470318 1"/>
    <geom name="box_456" size="0.15 0.105 0.01" pos="14.4397 18.1767 0.75" quat="0.982053 0 0 0.188603" type="box" contype="0" conaffinity="0" rgba="0.95 0.95 0.93 1"/>
    <geom name="box_457" size="0.15 0.105 0.01" pos="14.0671 18.315 0.75" quat="0.992733 0 0 0.120337" type="box" contype="0" conaffinity="0" rgba="0.95 0.95 0.93 1"/>
    <geom name="box_458" size="0.12 0.09 0.0289465" pos="13.0492 18.3779 0.768947" quat="0.999256 0 0 -0.0385739" type="box" contype="0" conaffinity="0" rgba="0.48542 0.194168 0.436878 1"/>
    <geom name="box_459" size="0.12 0.09 0.0156997" pos="13.0492 18.3779 0.813593" quat="0.997222 0 0 -0.0744908" type="box" contype="0" conaffinity="0" rgba="0.116473 0.291182 0.727955 1"/>
    <geom name="capsule_0" size="0.03 0.16" pos="6.11029 2.27843 0.24" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_1" size="0.03 0.16" pos="6.11029 4.10006 0.24" quat="0 0 0 1" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_2" size="0.015 0.75" pos="1.97506 3.01561 0.8" type="capsule" contype="0" conaffinity="0" rgba="0.907593 0.907593 0.854205 1"/>
    <geom name="capsule_3" size="0.02 0.2" pos="5.48582 6.97515 0.6" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="capsule_4" size="0.03 0.16" pos="9.99847 14.3498 0.24" quat="0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_5" size="0.03 0.16" pos="8.41289 14.3498 0.24" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_6" size="0.03 0.16" pos="9.99847 15.5906 0.24" quat="0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_7" size="0.03 0.16" pos="8.41289 15.5906 0.24" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_8" size="0.03 0.16" pos="9.99847 16.8315 0.24" quat="0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_9" size="0.03 0.03" pos="9.38996 13.5809 0.96" type="capsule" contype="0" conaffinity="0" rgba="0.116473 0.242651 0.757072 1"/>
    <geom name="capsule_10" size="0.032 0.068" pos="8.75646 19.6576 1.06853" type="capsule" contype="0" conaffinity="0" rgba="0.343104 0.176454 0.0490149 1"/>
    <geom name="capsule_11" size="0.013 0.035" pos="8.75646 19.6576 1.18353" type="capsule" contype="0" conaffinity="0" rgba="0.343104 0.176454 0.0490149 1"/>
    <geom name="capsule_12" size="0.02 0.2" pos="3.81772 13.4753 0.6" quat="0 0 0 1" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="capsule_13" size="0.02 0.2" pos="5.76243 15.1787 0.6" quat="0 0 0 1" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="capsule_14" size="0.032 0.068" pos="0.20725 16.1287 0.938" type="capsule" contype="0" conaffinity="0" rgba="0.325282 0.167288 0.0464689 1"/>
    <geom name="capsule_15" size="0.013 0.035" pos="0.20725 16.1287 1.053" type="capsule" contype="0" conaffinity="0" rgba="0.325282 0.167288 0.0464689 1"/>
    <geom name="capsule_16" size="0.06 0.05" pos="2.12316 9.77246 0.55" type="capsule" contype="0" conaffinity="0" rgba="0.115811 0.241273 0.752773 1"/>
    <geom name="capsule_17" size="0.06 0.05" pos="1.08529 18.0095 0.55" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.110814 0.230863 0.720293 1"/>
    <geom name="capsule_18" size="0.03 0.16" pos="2.07765 15.6105 0.24" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_19" size="0.03 0.03" pos="2.51334 16.3296 0.96" type="capsule" contype="0" conaffinity="0" rgba="0.110407 0.230015 0.717648 1"/>
    <geom name="capsule_20" size="0.03 0.03" pos="1.46301 16.0204 0.96" type="capsule" contype="0" conaffinity="0" rgba="0.121962 0.254087 0.792751 1"/>
    <geom name="capsule_21" size="0.03 0.16" pos="18.3254 1.34164 0.24" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_22" size="0.012 0.17" pos="18.6629 2.00866 0.94" type="capsule" contype="0" conaffinity="0" rgba="0.851739 0.851739 0.832811 1"/>
    <geom name="capsule_23" size="0.03 0.16" pos="16.6717 6.3022 0.24" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_24" size="0.04 0.02" pos="16.4146 6.6099 0.8" type="capsule" contype="0" conaffinity="0" rgba="0.186779 0.513643 0.653728 1"/>
    <geom name="capsule_25" size="0.03 0.16" pos="14.7234 1.44339 0.24" quat="0 0 0 1" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_26" size="0.032 0.068" pos="14.2061 0.671711 0.84" type="capsule" contype="0" conaffinity="0" rgba="0.104404 0.313212 0.125285 1"/>
    <geom name="capsule_27" size="0.013 0.035" pos="14.2061 0.671711 0.955" type="capsule" contype="0" conaffinity="0" rgba="0.104404 0.313212 0.125285 1"/>
    <geom name="capsule_28" size="0.03 0.16" pos="12.3193 1.42067 0.24" quat="0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_29" size="0.04 0.02" pos="12.0868 1.23581 0.8" type="capsule" contype="0" conaffinity="0" rgba="0.93209 0.93209 0.880307 1"/>
    <geom name="capsule_30" size="0.03 0.03" pos="11.8322 1.82251 0.96" type="capsule" contype="0" conaffinity="0" rgba="0.118052 0.245942 0.767338 1"/>
    <geom name="capsule_31" size="0.03 0.16" pos="14.3243 4.14299 0.24" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_32" size="0.012 0.17" pos="14.4393 4.91527 0.94" type="capsule" contype="0" conaffinity="0" rgba="0.949132 0.949132 0.92804 1"/>
    <geom name="capsule_33" size="0.03 0.16" pos="19.1553 4.87135 0.24" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_34" size="0.04 0.02" pos="19.0462 5.66192 0.8" type="capsule" contype="0" conaffinity="0" rgba="0.153575 0.460724 0.204766 1"/>
    <geom name="capsule_35" size="0.03 0.03" pos="18.844 5.11427 0.96" type="capsule" contype="0" conaffinity="0" rgba="0.802024 0.802024 0.754847 1"/>
    <geom name="capsule_36" size="0.02 0.2" pos="15.9916 4.51385 0.6" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="capsule_37" size="0.03 0.03" pos="10.7987 15.3148 0.34" type="capsule" contype="0" conaffinity="0" rgba="0.111808 0.232932 0.726749 1"/>
    <geom name="capsule_38" size="0.032 0.068" pos="10.6916 17.7762 0.938" type="capsule" contype="0" conaffinity="0" rgba="0.105633 0.3169 0.12676 1"/>
    <geom name="capsule_39" size="0.013 0.035" pos="10.6916 17.7762 1.053" type="capsule" contype="0" conaffinity="0" rgba="0.105633 0.3169 0.12676 1"/>
    <geom name="capsule_40" size="0.02 0.2" pos="16.7544 19.2345 0.6" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="capsule_41" size="0.02 0.2" pos="16.731 9.35688 0.6" quat="-0.707107 0 0 0.707107" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="capsule_42" size="0.02 0.2" pos="19.0557 9.92486 0.6" quat="0 0 0 1" type="capsule" contype="0" conaffinity="0" rgba="0.3 0.22 0.1 1"/>
    <geom name="capsule_43" size="0.015 0.75" pos="17.9913 11.5549 0.8" quat="0 0 0 1" type="capsule" contype="0" conaffinity="0" rgba="0.125473 0.125473 0.135929 1"/>
    <geom name="capsule_44" size="0.03 0.16" pos="13.6868 19.2891 0.24" quat="0 0 0 1" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_45" size="0.03 0.16" pos="13.6868 17.7494 0.24" quat="-1 0 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="capsule_46" size="0.04 0.02" pos="13.4403 18.6276 0.8" type="capsule" contype="0" conaffinity="0" rgba="0.212933 0.585565 0.745265 1"/>
    <geom name="capsule_47" size="0.04 0.02" pos="13.1287 18.9402 0.8" type="capsule" contype="0" conaffinity="0" rgba="0.574793 0.313524 0.156762 1"/>
    <geom name="ellipsoid_0" size="0.26 0.26 0.035" pos="6.11029 2.27843 0.04" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_1" size="0.26 0.26 0.035" pos="6.11029 4.10006 0.04" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_2" size="0.03 0.05 0.015" pos="5.99788 3.64233 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_3" size="0.03 0.05 0.015" pos="7.11883 3.02336 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.85 0.85 0.85 1"/>
    <geom name="ellipsoid_4" size="0.03 0.05 0.015" pos="6.46076 2.92769 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_5" size="0.18 0.18 0.025" pos="1.97506 3.01561 0.025" type="ellipsoid" contype="0" conaffinity="0" rgba="0.907593 0.907593 0.854205 1"/>
    <geom name="ellipsoid_6" size="0.2 0.2 0.14" pos="1.97506 3.01561 1.6" type="ellipsoid" contype="0" conaffinity="0" rgba="0.962628 0.911964 0.75997 1"/>
    <geom name="ellipsoid_7" size="0.15 0.15 0.03" pos="5.48582 6.97515 0.38" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_8" size="0.150608 0.149162 0.13014" pos="5.39371 7.06114 0.653772" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.0956302 0.239075 0.143445 1"/>
    <geom name="ellipsoid_9" size="0.148101 0.0858507 0.0826523" pos="5.53682 6.97779 0.682084" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.172441 0.335302 0.134121 1"/>
    <geom name="ellipsoid_10" size="0.26 0.26 0.035" pos="9.99847 14.3498 0.04" quat="0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_11" size="0.26 0.26 0.035" pos="8.41289 14.3498 0.04" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_12" size="0.26 0.26 0.035" pos="9.99847 15.5906 0.04" quat="0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_13" size="0.26 0.26 0.035" pos="8.41289 15.5906 0.04" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_14" size="0.26 0.26 0.035" pos="9.99847 16.8315 0.04" quat="0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_15" size="0.065 0.065 0.1" pos="9.38996 13.5809 0.84" type="ellipsoid" contype="0" conaffinity="0" rgba="0.116473 0.242651 0.757072 1"/>
    <geom name="ellipsoid_16" size="0.18 0.18 0.2" pos="3.81772 13.4753 0.2" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.91444 0.91444 0.894119 1"/>
    <geom name="ellipsoid_17" size="0.15 0.15 0.03" pos="3.81772 13.4753 0.38" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_18" size="0.15 0.15 0.03" pos="5.76243 15.1787 0.38" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_19" size="0.134034 0.0835245 0.132833" pos="5.70021 15.1195 0.805014" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.181474 0.352866 0.141146 1"/>
    <geom name="ellipsoid_20" size="0.15 0.15 0.25" pos="2.12316 9.77246 0.25" type="ellipsoid" contype="0" conaffinity="0" rgba="0.116081 0.241836 0.754528 1"/>
    <geom name="ellipsoid_21" size="0.15 0.15 0.25" pos="1.08529 18.0095 0.25" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.114603 0.238757 0.744921 1"/>
    <geom name="ellipsoid_22" size="0.26 0.26 0.035" pos="2.07765 15.6105 0.04" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_23" size="0.03 0.05 0.015" pos="2.5408 15.973 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_24" size="0.065 0.065 0.1" pos="2.51334 16.3296 0.84" type="ellipsoid" contype="0" conaffinity="0" rgba="0.110407 0.230015 0.717648 1"/>
    <geom name="ellipsoid_25" size="0.065 0.065 0.1" pos="1.46301 16.0204 0.84" type="ellipsoid" contype="0" conaffinity="0" rgba="0.121962 0.254087 0.792751 1"/>
    <geom name="ellipsoid_26" size="0.26 0.26 0.035" pos="18.3254 1.34164 0.04" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_27" size="0.03 0.05 0.015" pos="18.4946 2.13184 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.85 0.85 0.85 1"/>
    <geom name="ellipsoid_28" size="0.08 0.08 0.015" pos="18.6629 2.00866 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.851739 0.851739 0.832811 1"/>
    <geom name="ellipsoid_29" size="0.09 0.09 0.05" pos="18.6629 2.00866 1.14" type="ellipsoid" contype="0" conaffinity="0" rgba="0.851739 0.851739 0.832811 1"/>
    <geom name="ellipsoid_30" size="0.26 0.26 0.035" pos="16.6717 6.3022 0.04" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_31" size="0.03 0.05 0.015" pos="17.3061 7.10737 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_32" size="0.26 0.26 0.035" pos="14.7234 1.44339 0.04" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_33" size="0.03 0.05 0.015" pos="15.0319 0.748931 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.85 0.85 0.85 1"/>
    <geom name="ellipsoid_34" size="0.26 0.26 0.035" pos="12.3193 1.42067 0.04" quat="0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_35" size="0.03 0.05 0.015" pos="11.9854 0.926573 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.85 0.85 0.85 1"/>
    <geom name="ellipsoid_36" size="0.065 0.065 0.1" pos="11.8322 1.82251 0.84" type="ellipsoid" contype="0" conaffinity="0" rgba="0.118052 0.245942 0.767338 1"/>
    <geom name="ellipsoid_37" size="0.26 0.26 0.035" pos="14.3243 4.14299 0.04" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_38" size="0.03 0.05 0.015" pos="14.2156 4.44325 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_39" size="0.08 0.08 0.015" pos="14.4393 4.91527 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.949132 0.949132 0.92804 1"/>
    <geom name="ellipsoid_40" size="0.09 0.09 0.05" pos="14.4393 4.91527 1.14" type="ellipsoid" contype="0" conaffinity="0" rgba="0.949132 0.949132 0.92804 1"/>
    <geom name="ellipsoid_41" size="0.26 0.26 0.035" pos="19.1553 4.87135 0.04" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_42" size="0.03 0.05 0.015" pos="19.6684 5.16996 0.755" type="ellipsoid" contype="0" conaffinity="0" rgba="0.85 0.85 0.85 1"/>
    <geom name="ellipsoid_43" size="0.065 0.065 0.1" pos="18.844 5.11427 0.84" type="ellipsoid" contype="0" conaffinity="0" rgba="0.802024 0.802024 0.754847 1"/>
    <geom name="ellipsoid_44" size="0.18 0.18 0.2" pos="15.9916 4.51385 0.2" type="ellipsoid" contype="0" conaffinity="0" rgba="0.512694 0.512694 0.533202 1"/>
    <geom name="ellipsoid_45" size="0.15 0.15 0.03" pos="15.9916 4.51385 0.38" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_46" size="0.100659 0.115871 0.148965" pos="15.8989 4.53598 0.656568" type="ellipsoid" contype="0" conaffinity="0" rgba="0.0930836 0.232709 0.139625 1"/>
    <geom name="ellipsoid_47" size="0.115854 0.0882311 0.151921" pos="16.1087 4.63926 0.898393" type="ellipsoid" contype="0" conaffinity="0" rgba="0.0998416 0.249604 0.149762 1"/>
    <geom name="ellipsoid_48" size="0.065 0.065 0.1" pos="10.7987 15.3148 0.22" type="ellipsoid" contype="0" conaffinity="0" rgba="0.111808 0.232932 0.726749 1"/>
    <geom name="ellipsoid_49" size="0.15 0.15 0.03" pos="16.7544 19.2345 0.38" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_50" size="0.0981814 0.153924 0.126253" pos="16.7416 19.3545 1.08228" type="ellipsoid" contype="0" conaffinity="0" rgba="0.115823 0.289558 0.0965193 1"/>
    <geom name="ellipsoid_51" size="0.18 0.18 0.2" pos="16.731 9.35688 0.2" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.507025 0.507025 0.527306 1"/>
    <geom name="ellipsoid_52" size="0.15 0.15 0.03" pos="16.731 9.35688 0.38" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_53" size="0.0898246 0.130804 0.0955515" pos="16.8133 9.20401 0.927421" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.11559 0.288976 0.0963254 1"/>
    <geom name="ellipsoid_54" size="0.0839172 0.133565 0.0833155" pos="16.8774 9.37233 0.900508" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.102142 0.255354 0.153212 1"/>
    <geom name="ellipsoid_55" size="0.0881412 0.124536 0.132322" pos="16.8246 9.37063 0.967291" quat="-0.707107 0 0 0.707107" type="ellipsoid" contype="0" conaffinity="0" rgba="0.122156 0.305389 0.101796 1"/>
    <geom name="ellipsoid_56" size="0.15 0.15 0.03" pos="19.0557 9.92486 0.38" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.25 0.17 0.1 1"/>
    <geom name="ellipsoid_57" size="0.136794 0.140084 0.119721" pos="18.9108 9.86917 1.03468" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.104197 0.260492 0.156295 1"/>
    <geom name="ellipsoid_58" size="0.0813528 0.148422 0.122981" pos="19.0241 10.0191 0.69719" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.105573 0.263931 0.158359 1"/>
    <geom name="ellipsoid_59" size="0.10767 0.126255 0.141306" pos="18.9912 9.8384 0.900328" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.167582 0.325854 0.130342 1"/>
    <geom name="ellipsoid_60" size="0.18 0.18 0.025" pos="17.9913 11.5549 0.025" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.125473 0.125473 0.135929 1"/>
    <geom name="ellipsoid_61" size="0.2 0.2 0.14" pos="17.9913 11.5549 1.6" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="1 0.961499 0.801249 1"/>
    <geom name="ellipsoid_62" size="0.26 0.26 0.035" pos="13.6868 19.2891 0.04" quat="0 0 0 1" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
    <geom name="ellipsoid_63" size="0.26 0.26 0.035" pos="13.6868 17.7494 0.04" quat="-1 0 0 0" type="ellipsoid" contype="0" conaffinity="0" rgba="0.12 0.12 0.13 1"/>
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
    <key name="start" qpos="11.5875 19.3236 -0.578479"/>
  </keyframe>
</mujoco>
