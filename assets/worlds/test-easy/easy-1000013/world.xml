<mujoco model="easy-1000013">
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
    <mesh name="obstacle_0_0" content_type="model/stl" file="obstacle_0_0.stl"/>
    <mesh name="obstacle_0_1" content_type="model/stl" file="obstacle_0_1.stl"/>
    <mesh name="obstacle_4_0" content_type="model/stl" file="obstacle_4_0.stl"/>
    <mesh name="obstacle_4_1" content_type="model/stl" file="obstacle_4_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="8.15 8.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="8.15 0.075 0.3" pos="0 -8.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 8.15 0.3" pos="8.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="8.15 0.075 0.3" pos="0 8.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 8.15 0.3" pos="-8.075 0 0.3"/>
    <geom name="obstacle_0_0" class="obstacle" pos="-1.4208 -0.1687 0" quat="0.821021 0 0 0.570899" type="mesh" mesh="obstacle_0_0"/>
    <geom name="obstacle_0_1" class="obstacle" pos="-1.4208 -0.1687 0" quat="0.821021 0 0 0.570899" type="mesh" mesh="obstacle_0_1"/>
    <geom name="obstacle_1" class="obstacle" size="0.3569 0.2601 0.3" pos="2.3771 5.1125 0.3" quat="0.955292 0 0 -0.295664" type="box"/>
    <geom name="obstacle_2" class="obstacle" size="0.2375 0.0782 0.3" pos="-1.6553 -0.0083 0.3" quat="0.39121 0 0 0.920301" type="box"/>
    <geom name="obstacle_3" class="obstacle" size="0.2133 0.3" pos="3.4581 -1.6467 0.3" type="cylinder"/>
    <geom name="obstacle_4_0" class="obstacle" pos="5.5248 -0.9134 0" quat="0.885489 0 0 0.464659" type="mesh" mesh="obstacle_4_0"/>
    <geom name="obstacle_4_1" class="obstacle" pos="5.5248 -0.9134 0" quat="0.885489 0 0 0.464659" type="mesh" mesh="obstacle_4_1"/>
    <geom name="obstacle_5" class="obstacle" size="0.5676 0.2417 0.3" pos="-1.445 -4.5938 0.3" quat="0.956802 0 0 -0.29074" type="box"/>
    <geom name="obstacle_6" class="obstacle" size="0.21 0.3" pos="4.8132 3.006 0.3" type="cylinder"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
