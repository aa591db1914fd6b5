<!-- The "disaster" scene family's fixed parts: floor, light and the material mjx.ray needs.
     avs_jax.world.disaster draws each layout's walls, furniture and targets into the slots that
     avs_jax.world.scene adds; scenes/disaster_<i>.xml are its reference layouts, whole. -->
<mujoco model="avs_disaster">
  <option timestep="0.05" gravity="0 0 0" integrator="implicitfast"/>
  <asset>
    <material name="default" rgba="1 1 1 1"/>
  </asset>
  <worldbody>
    <light name="sun" pos="10 10 8" dir="-0.3 -0.2 -1" directional="true"/>
    <geom name="floor" type="plane" size="10 10 0.1" pos="10 10 0" rgba="0.52 0.5 0.47 1"
          contype="0" conaffinity="0"/>
  </worldbody>
</mujoco>
