<!-- The "room" scene family: the fixed parts (floor, outer walls, light, materials).
     avs_jax.world.room adds the furniture and target slots and attaches scenes/robot.xml;
     per-world layouts fill those slots' positions, sizes and colours. -->
<mujoco model="avs_room">
  <option timestep="0.05" gravity="0 0 0" integrator="implicitfast"/>
  <asset>
    <material name="default" rgba="1 1 1 1"/>
  </asset>
  <worldbody>
    <light name="sun" pos="10 10 8" dir="-0.3 -0.2 -1" directional="true"/>
    <geom name="floor" type="plane" size="10 10 0.1" pos="10 10 0" rgba="0.62 0.6 0.56 1"
          contype="0" conaffinity="0"/>
    <geom name="wall_south" type="box" size="10 0.1 1.25" pos="10 -0.1 1.25"
          rgba="0.85 0.84 0.8 1" contype="1" conaffinity="2"/>
    <geom name="wall_north" type="box" size="10 0.1 1.25" pos="10 20.1 1.25"
          rgba="0.85 0.84 0.8 1" contype="1" conaffinity="2"/>
    <geom name="wall_west" type="box" size="0.1 10 1.25" pos="-0.1 10 1.25"
          rgba="0.8 0.82 0.85 1" contype="1" conaffinity="2"/>
    <geom name="wall_east" type="box" size="0.1 10 1.25" pos="20.1 10 1.25"
          rgba="0.8 0.82 0.85 1" contype="1" conaffinity="2"/>
  </worldbody>
</mujoco>
