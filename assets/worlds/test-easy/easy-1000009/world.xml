<mujoco model="easy-1000009">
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
    <mesh name="obstacle_2_0" content_type="model/stl" file="obstacle_2_0.stl"/>
    <mesh name="obstacle_2_1" content_type="model/stl" file="obstacle_2_1.stl"/>
    <mesh name="obstacle_4" content_type="model/stl" file="obstacle_4.stl"/>
    <mesh name="obstacle_5_0" content_type="model/stl" file="obstacle_5_0.stl"/>
    <mesh name="obstacle_5_1" content_type="model/stl" file="obstacle_5_1.stl"/>
    <mesh name="obstacle_5_2" content_type="model/stl" file="obstacle_5_2.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="8.15 8.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="8.15 0.075 0.3" pos="0 -8.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 8.15 0.3" pos="8.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="8.15 0.075 0.3" pos="0 8.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 8.15 0.3" pos="-8.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="0.2457 0.3" pos="-1.213 1.1095 0.3" type="cylinder"/>
    <geom name="obstacle_1_0" class="obstacle" pos="-3.2143 2.7641 0" quat="0.32404 0 0 0.946044" type="mesh" mesh="obstacle_1_0"/>
    <geom name="obstacle_1_1" class="obstacle" pos="-3.2143 2.7641 0" quat="0.32404 0 0 0.946044" type="mesh" mesh="obstacle_1_1"/>
    <geom name="obstacle_2_0" class="obstacle" pos="2.7005 4.8242 0" quat="0.460756 0 0 -0.887527" type="mesh" mesh="obstacle_2_0"/>
    <geom name="obstacle_2_1" class="obstacle" pos="2.7005 4.8242 0" quat="0.460756 0 0 -0.887527" type="mesh" mesh="obstacle_2_1"/>
    <geom name="obstacle_3" class="obstacle" size="0.3194 0.3" pos="4.0776 2.8918 0.3" type="cylinder"/>
    <geom name="obstacle_4" class="obstacle" pos="-3.2027 -3.0782 0" quat="0.249047 0 0 -0.968491" type="mesh" mesh="obstacle_4"/>
    <geom name="obstacle_5_0" class="obstacle" pos="-2.8941 2.8527 0" quat="0.00454631 0 0 0.99999" type="mesh" mesh="obstacle_5_0"/>
    <geom name="obstacle_5_1" class="obstacle" pos="-2.8941 2.8527 0" quat="0.00454631 0 0 0.99999" type="mesh" mesh="obstacle_5_1"/>
    <geom name="obstacle_5_2" class="obstacle" pos="-2.8941 2.8527 0" quat="0.00454631 0 0 0.99999" type="mesh" mesh="obstacle_5_2"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
