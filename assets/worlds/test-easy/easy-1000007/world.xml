<mujoco model="easy-1000007">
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
    <mesh name="obstacle_4" content_type="model/stl" file="obstacle_4.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="8.15 8.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="8.15 0.075 0.3" pos="0 -8.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 8.15 0.3" pos="8.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="8.15 0.075 0.3" pos="0 8.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 8.15 0.3" pos="-8.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="0.4021 0.3" pos="-0.1952 4.6637 0.3" type="cylinder"/>
    <geom name="obstacle_1" class="obstacle" size="0.6134 0.3" pos="-2.025 2.4566 0.3" type="cylinder"/>
    <geom name="obstacle_2" class="obstacle" size="0.6461 0.3" pos="4.8937 -2.8581 0.3" type="cylinder"/>
    <geom name="obstacle_3" class="obstacle" size="0.3647 0.2533 0.3" pos="0.2822 4.059 0.3" quat="0.0965457 0 0 0.995329" type="box"/>
    <geom name="obstacle_4" class="obstacle" pos="0.7801 -5.4461 0" quat="0.734511 0 0 -0.678596" type="mesh" mesh="obstacle_4"/>
    <geom name="obstacle_5" class="obstacle" size="0.7519 0.2467 0.3" pos="-0.2852 -0.4755 0.3" quat="0.453284 0 0 0.891366" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
