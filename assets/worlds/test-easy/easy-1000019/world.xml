<mujoco model="easy-1000019">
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
    <mesh name="obstacle_1_0" content_type="model/stl" file="obstacle_1_0.stl"/>
    <mesh name="obstacle_1_1" content_type="model/stl" file="obstacle_1_1.stl"/>
    <mesh name="obstacle_6_0" content_type="model/stl" file="obstacle_6_0.stl"/>
    <mesh name="obstacle_6_1" content_type="model/stl" file="obstacle_6_1.stl"/>
    <mesh name="obstacle_6_2" content_type="model/stl" file="obstacle_6_2.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="8.15 8.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="8.15 0.075 0.3" pos="0 -8.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 8.15 0.3" pos="8.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="8.15 0.075 0.3" pos="0 8.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 8.15 0.3" pos="-8.075 0 0.3"/>
    <geom name="obstacle_0_0" class="obstacle" pos="-2.2937 0.6105 0" quat="0.474544 0 0 0.880232" type="mesh" mesh="obstacle_0_0"/>
    <geom name="obstacle_0_1" class="obstacle" pos="-2.2937 0.6105 0" quat="0.474544 0 0 0.880232" type="mesh" mesh="obstacle_0_1"/>
    <geom name="obstacle_1_0" class="obstacle" pos="0.066 -5.6651 0" quat="0.317599 0 0 -0.948225" type="mesh" mesh="obstacle_1_0"/>
    <geom name="obstacle_1_1" class="obstacle" pos="0.066 -5.6651 0" quat="0.317599 0 0 -0.948225" type="mesh" mesh="obstacle_1_1"/>
    <geom name="obstacle_2" class="obstacle" size="0.2935 0.1701 0.3" pos="-5.7263 -0.8191 0.3" quat="0.604945 0 0 -0.796268" type="box"/>
    <geom name="obstacle_3" class="obstacle" size="0.3155 0.3" pos="-0.1733 2.0468 0.3" type="cylinder"/>
    <geom name="obstacle_4" class="obstacle" size="0.2 0.3" pos="-0.1443 1.9984 0.3" type="cylinder"/>
    <geom name="obstacle_5" class="obstacle" size="0.2374 0.1781 0.3" pos="5.628 4.103 0.3" quat="0.41714 0 0 -0.908842" type="box"/>
    <geom name="obstacle_6_0" class="obstacle" pos="-3.7956 -3.0812 0" quat="0.4426 0 0 -0.896719" type="mesh" mesh="obstacle_6_0"/>
    <geom name="obstacle_6_1" class="obstacle" pos="-3.7956 -3.0812 0" quat="0.4426 0 0 -0.896719" type="mesh" mesh="obstacle_6_1"/>
    <geom name="obstacle_6_2" class="obstacle" pos="-3.7956 -3.0812 0" quat="0.4426 0 0 -0.896719" type="mesh" mesh="obstacle_6_2"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
