<mujoco model="easy-1000015">
  <compiler angle="radian" meshdir="meshes"/>

  <default>
    <default class="obstacle">
      <geom group="1" friction="0.8" rgba="0.55 0.45 0.35 1"/>
    </default>
    <default class="arena_wall">
      <geom type="box" group="1" rgba="0.6 0.6 0.65 1"/>
    </default>
  </default>

  <asset>
    <texture type="2d" colorspace="auto" name="grid" builtin="checker" mark="edge" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3" markrgb="0.2 0.3 0.4" width="128" height="128"/>
    <material name="grid" texture="grid" texuniform="true" reflectance="0.1"/>
    <mesh name="obstacle_1" content_type="model/stl" file="obstacle_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="8.15 8.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="8.15 0.075 0.3" pos="0 -8.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 8.15 0.3" pos="8.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="8.15 0.075 0.3" pos="0 8.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 8.15 0.3" pos="-8.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="0.5859 0.4917 0.3" pos="3.4211 -0.9096 0.3" quat="0.00444631 0 0 -0.99999" type="box"/>
    <geom name="obstacle_1" class="obstacle" pos="1.4485 -5.4808 0" quat="0.0695402 0 0 -0.997579" type="mesh" mesh="obstacle_1"/>
    <geom name="obstacle_2" class="obstacle" size="0.3207 0.3" pos="-2.3179 4.112 0.3" type="cylinder"/>
    <geom name="obstacle_3" class="obstacle" size="0.2132 0.1744 0.3" pos="2.7129 2.5148 0.3" quat="0.421906 0 0 -0.90664" type="box"/>
    <geom name="obstacle_4" class="obstacle" size="0.351 0.3" pos="-3.1136 -3.062 0.3" type="cylinder"/>
    <geom name="obstacle_5" class="obstacle" size="0.4339 0.1381 0.3" pos="0.1771 2.7953 0.3" quat="0.111017 0 0 -0.993819" type="box"/>
    <geom name="obstacle_6" class="obstacle" size="0.2955 0.3" pos="3.5479 4.6066 0.3" type="cylinder"/>
    <geom name="obstacle_7" class="obstacle" size="0.5888 0.4991 0.3" pos="-0.99 -0.6201 0.3" quat="0.999983 0 0 0.00589997" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
