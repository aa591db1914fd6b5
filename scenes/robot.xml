<!-- A Pioneer-3-like base: planar joints (x, y, yaw) driven by velocity actuators.
     The single collision geom is a sphere (cheap in MJX); the rest is visual only.
     The camera sits on a mast at robot.camera_height_m; the ray-cast camera in
     avs_jax.sensing.camera uses that height, the pose from the joints and its own intrinsics. -->
<mujoco model="avs_robot">
  <worldbody>
    <body name="robot" pos="0 0 0">
      <joint name="robot_x" type="slide" axis="1 0 0"/>
      <joint name="robot_y" type="slide" axis="0 1 0"/>
      <joint name="robot_yaw" type="hinge" axis="0 0 1"/>
      <geom name="robot_collision" type="sphere" size="0.3" pos="0 0 0.3" mass="25"
            rgba="0 0 0 0" contype="2" conaffinity="1" group="3"/>
      <geom name="robot_chassis" type="box" size="0.25 0.19 0.11" pos="0 0 0.19" mass="0.1"
            rgba="0.75 0.1 0.1 1" contype="0" conaffinity="0"/>
      <geom name="robot_wheel_l" type="ellipsoid" size="0.11 0.04 0.11" pos="0.12 0.22 0.11"
            mass="0.1" rgba="0.1 0.1 0.1 1" contype="0" conaffinity="0"/>
      <geom name="robot_wheel_r" type="ellipsoid" size="0.11 0.04 0.11" pos="0.12 -0.22 0.11"
            mass="0.1" rgba="0.1 0.1 0.1 1" contype="0" conaffinity="0"/>
      <geom name="robot_mast" type="capsule" size="0.025 0.3" pos="0 0 0.55" mass="0.1"
            rgba="0.3 0.3 0.3 1" contype="0" conaffinity="0"/>
      <geom name="robot_camera" type="box" size="0.04 0.09 0.02" pos="0.02 0 0.9" mass="0.1"
            rgba="0.2 0.2 0.2 1" contype="0" conaffinity="0"/>
      <camera name="robot_camera" pos="0.06 0 0.9" xyaxes="0 -1 0 0 0 1" fovy="80"/>
    </body>
  </worldbody>
  <actuator>
    <velocity name="drive_x" joint="robot_x" kv="500" forcerange="-300 300"/>
    <velocity name="drive_y" joint="robot_y" kv="500" forcerange="-300 300"/>
    <velocity name="drive_yaw" joint="robot_yaw" kv="30" forcerange="-60 60"/>
  </actuator>
</mujoco>
