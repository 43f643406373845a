<mujoco model="easy-1000010">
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
    <mesh name="obstacle_5" content_type="model/stl" file="obstacle_5.stl"/>
    <mesh name="obstacle_6_0" content_type="model/stl" file="obstacle_6_0.stl"/>
    <mesh name="obstacle_6_1" content_type="model/stl" file="obstacle_6_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="8.15 8.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="8.15 0.075 0.3" pos="0 -8.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 8.15 0.3" pos="8.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="8.15 0.075 0.3" pos="0 8.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 8.15 0.3" pos="-8.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="0.6883 0.3" pos="3.0949 -2.716 0.3" type="cylinder"/>
    <geom name="obstacle_1" class="obstacle" size="0.3154 0.1087 0.3" pos="5.8613 -0.8621 0.3" quat="0.92981 0 0 -0.36804" type="box"/>
    <geom name="obstacle_2" class="obstacle" size="0.3057 0.3" pos="-3.4719 5.5797 0.3" type="cylinder"/>
    <geom name="obstacle_3" class="obstacle" size="0.6243 0.4806 0.3" pos="5.8395 -0.0341 0.3" quat="0.66709 0 0 0.744977" type="box"/>
    <geom name="obstacle_4" class="obstacle" size="0.4429 0.3" pos="2.0397 0.1611 0.3" type="cylinder"/>
    <geom name="obstacle_5" class="obstacle" pos="-0.4109 -2.3824 0" quat="0.477447 0 0 0.878661" type="mesh" mesh="obstacle_5"/>
    <geom name="obstacle_6_0" class="obstacle" pos="-2.1236 2.9937 0" quat="0.973438 0 0 -0.228951" type="mesh" mesh="obstacle_6_0"/>
    <geom name="obstacle_6_1" class="obstacle" pos="-2.1236 2.9937 0" quat="0.973438 0 0 -0.228951" type="mesh" mesh="obstacle_6_1"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
