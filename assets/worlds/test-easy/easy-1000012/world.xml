<mujoco model="easy-1000012">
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
    <mesh name="obstacle_3_0" content_type="model/stl" file="obstacle_3_0.stl"/>
    <mesh name="obstacle_3_1" content_type="model/stl" file="obstacle_3_1.stl"/>
    <mesh name="obstacle_5" content_type="model/stl" file="obstacle_5.stl"/>
    <mesh name="obstacle_6" content_type="model/stl" file="obstacle_6.stl"/>
    <mesh name="obstacle_8" content_type="model/stl" file="obstacle_8.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="8.15 8.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="8.15 0.075 0.3" pos="0 -8.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 8.15 0.3" pos="8.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="8.15 0.075 0.3" pos="0 8.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 8.15 0.3" pos="-8.075 0 0.3"/>
    <geom name="obstacle_0_0" class="obstacle" pos="4.4477 5.4546 0" quat="0.734206 0 0 0.678927" type="mesh" mesh="obstacle_0_0"/>
    <geom name="obstacle_0_1" class="obstacle" pos="4.4477 5.4546 0" quat="0.734206 0 0 0.678927" type="mesh" mesh="obstacle_0_1"/>
    <geom name="obstacle_1" class="obstacle" size="0.2978 0.3" pos="-3.2367 -5.5551 0.3" type="cylinder"/>
    <geom name="obstacle_2" class="obstacle" size="0.6616 0.3" pos="-3.9745 2.7195 0.3" type="cylinder"/>
    <geom name="obstacle_3_0" class="obstacle" pos="5.2206 -0.4534 0" quat="0.684047 0 0 0.729438" type="mesh" mesh="obstacle_3_0"/>
    <geom name="obstacle_3_1" class="obstacle" pos="5.2206 -0.4534 0" quat="0.684047 0 0 0.729438" type="mesh" mesh="obstacle_3_1"/>
    <geom name="obstacle_4" class="obstacle" size="0.6893 0.353 0.3" pos="2.5509 2.9535 0.3" quat="0.162325 0 0 -0.986737" type="box"/>
    <geom name="obstacle_5" class="obstacle" pos="-0.9934 -3.5934 0" quat="0.154031 0 0 0.988066" type="mesh" mesh="obstacle_5"/>
    <geom name="obstacle_6" class="obstacle" pos="4.6227 -5.0943 0" quat="0.9925 0 0 -0.122243" type="mesh" mesh="obstacle_6"/>
    <geom name="obstacle_7" class="obstacle" size="0.3276 0.2206 0.3" pos="-0.1643 -0.6184 0.3" quat="0.814546 0 0 0.580099" type="box"/>
    <geom name="obstacle_8" class="obstacle" pos="-0.66 -0.6421 0" quat="0.0974415 0 0 -0.995241" type="mesh" mesh="obstacle_8"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
