<mujoco model="easy-1000005">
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
    <mesh name="obstacle_1_0" content_type="model/stl" file="obstacle_1_0.stl"/>
    <mesh name="obstacle_1_1" content_type="model/stl" file="obstacle_1_1.stl"/>
    <mesh name="obstacle_5" content_type="model/stl" file="obstacle_5.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="8.15 8.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="8.15 0.075 0.3" pos="0 -8.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 8.15 0.3" pos="8.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="8.15 0.075 0.3" pos="0 8.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 8.15 0.3" pos="-8.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="0.6564 0.4495 0.3" pos="-2.8749 -1.616 0.3" quat="0.823042 0 0 0.56798" type="box"/>
    <geom name="obstacle_1_0" class="obstacle" pos="3.9035 -3.0011 0" quat="0.967588 0 0 0.252536" type="mesh" mesh="obstacle_1_0"/>
    <geom name="obstacle_1_1" class="obstacle" pos="3.9035 -3.0011 0" quat="0.967588 0 0 0.252536" type="mesh" mesh="obstacle_1_1"/>
    <geom name="obstacle_2" class="obstacle" size="0.265 0.3" pos="-1.6144 1.2583 0.3" type="cylinder"/>
    <geom name="obstacle_3" class="obstacle" size="0.6759 0.3069 0.3" pos="4.2305 3.8708 0.3" quat="0.743906 0 0 -0.668284" type="box"/>
    <geom name="obstacle_4" class="obstacle" size="0.5373 0.3" pos="0.7865 4.4897 0.3" type="cylinder"/>
    <geom name="obstacle_5" class="obstacle" pos="0.3172 -3.0592 0" quat="0.860167 0 0 0.510013" type="mesh" mesh="obstacle_5"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
