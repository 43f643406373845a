<mujoco model="medium-1100003">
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
    <mesh name="obstacle_4_0" content_type="model/stl" file="obstacle_4_0.stl"/>
    <mesh name="obstacle_4_1" content_type="model/stl" file="obstacle_4_1.stl"/>
    <mesh name="obstacle_4_2" content_type="model/stl" file="obstacle_4_2.stl"/>
    <mesh name="obstacle_12" content_type="model/stl" file="obstacle_12.stl"/>
    <mesh name="obstacle_14_0" content_type="model/stl" file="obstacle_14_0.stl"/>
    <mesh name="obstacle_14_1" content_type="model/stl" file="obstacle_14_1.stl"/>
    <mesh name="obstacle_19_0" content_type="model/stl" file="obstacle_19_0.stl"/>
    <mesh name="obstacle_19_1" content_type="model/stl" file="obstacle_19_1.stl"/>
    <mesh name="obstacle_19_2" content_type="model/stl" file="obstacle_19_2.stl"/>
    <mesh name="obstacle_19_3" content_type="model/stl" file="obstacle_19_3.stl"/>
    <mesh name="obstacle_20_0" content_type="model/stl" file="obstacle_20_0.stl"/>
    <mesh name="obstacle_20_1" content_type="model/stl" file="obstacle_20_1.stl"/>
    <mesh name="obstacle_23" content_type="model/stl" file="obstacle_23.stl"/>
    <mesh name="obstacle_25" content_type="model/stl" file="obstacle_25.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="2.9638 0.075 0.3" pos="1.0415 1.9484 0.3" quat="0.158969 0 0 0.987284" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="1.1894 0.075 0.3" pos="6.607 0.1082 0.3" quat="0.158969 0 0 0.987284" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="0.6077 0.3" pos="-3.7409 -6.7579 0.3" type="cylinder"/>
    <geom name="obstacle_3" class="obstacle" size="0.2506 0.3" pos="1.5843 -3.9521 0.3" type="cylinder"/>
    <geom name="obstacle_4_0" class="obstacle" pos="-6.4925 -1.8569 0" quat="0.260554 0 0 0.965459" type="mesh" mesh="obstacle_4_0"/>
    <geom name="obstacle_4_1" class="obstacle" pos="-6.4925 -1.8569 0" quat="0.260554 0 0 0.965459" type="mesh" mesh="obstacle_4_1"/>
    <geom name="obstacle_4_2" class="obstacle" pos="-6.4925 -1.8569 0" quat="0.260554 0 0 0.965459" type="mesh" mesh="obstacle_4_2"/>
    <geom name="obstacle_5" class="obstacle" size="0.952 0.2878 0.3" pos="-0.7718 6.0567 0.3" quat="0.698534 0 0 -0.715577" type="box"/>
    <geom name="obstacle_6" class="obstacle" size="0.4105 0.1917 0.3" pos="-5.4539 1.9275 0.3" quat="0.861718 0 0 0.507387" type="box"/>
    <geom name="obstacle_7" class="obstacle" size="0.593 0.3" pos="-3.4206 1.4745 0.3" type="cylinder"/>
    <geom name="obstacle_8" class="obstacle" size="0.6134 0.3" pos="-6.9493 7.6878 0.3" type="cylinder"/>
    <geom name="obstacle_9" class="obstacle" size="0.1847 0.3" pos="2.9956 -1.5051 0.3" type="cylinder"/>
    <geom name="obstacle_10" class="obstacle" size="0.4618 0.3" pos="2.689 -1.2419 0.3" type="cylinder"/>
    <geom name="obstacle_11" class="obstacle" size="0.3021 0.2471 0.3" pos="4.0142 6.7046 0.3" quat="0.997456 0 0 0.0712895" type="box"/>
    <geom name="obstacle_12" class="obstacle" pos="-6.0109 -2.7352 0" quat="0.949534 0 0 0.313665" type="mesh" mesh="obstacle_12"/>
    <geom name="obstacle_13" class="obstacle" size="0.5329 0.3" pos="-7.1627 -7.533 0.3" type="cylinder"/>
    <geom name="obstacle_14_0" class="obstacle" pos="-4.4025 6.0815 0" quat="0.162818 0 0 0.986656" type="mesh" mesh="obstacle_14_0"/>
    <geom name="obstacle_14_1" class="obstacle" pos="-4.4025 6.0815 0" quat="0.162818 0 0 0.986656" type="mesh" mesh="obstacle_14_1"/>
    <geom name="obstacle_15" class="obstacle" size="0.7338 0.3659 0.3" pos="4.7379 -2.7393 0.3" quat="0.977602 0 0 0.210464" type="box"/>
    <geom name="obstacle_16" class="obstacle" size="0.1875 0.3" pos="-6.2778 4.3535 0.3" type="cylinder"/>
    <geom name="obstacle_17" class="obstacle" size="0.6006 0.3" pos="-2.8491 -1.2456 0.3" type="cylinder"/>
    <geom name="obstacle_18" class="obstacle" size="0.4581 0.3" pos="-6.6534 -7.7326 0.3" type="cylinder"/>
    <geom name="obstacle_19_0" class="obstacle" pos="-3.458 -7.1715 0" quat="0.166073 0 0 0.986113" type="mesh" mesh="obstacle_19_0"/>
    <geom name="obstacle_19_1" class="obstacle" pos="-3.458 -7.1715 0" quat="0.166073 0 0 0.986113" type="mesh" mesh="obstacle_19_1"/>
    <geom name="obstacle_19_2" class="obstacle" pos="-3.458 -7.1715 0" quat="0.166073 0 0 0.986113" type="mesh" mesh="obstacle_19_2"/>
    <geom name="obstacle_19_3" class="obstacle" pos="-3.458 -7.1715 0" quat="0.166073 0 0 0.986113" type="mesh" mesh="obstacle_19_3"/>
    <geom name="obstacle_20_0" class="obstacle" pos="7.1917 5.2297 0" quat="0.26904 0 0 0.963129" type="mesh" mesh="obstacle_20_0"/>
    <geom name="obstacle_20_1" class="obstacle" pos="7.1917 5.2297 0" quat="0.26904 0 0 0.963129" type="mesh" mesh="obstacle_20_1"/>
    <geom name="obstacle_21" class="obstacle" size="0.5962 0.5705 0.3" pos="-7.8841 1.077 0.3" quat="0.730768 0 0 0.682626" type="box"/>
    <geom name="obstacle_22" class="obstacle" size="0.7539 0.4429 0.3" pos="6.8929 4.8557 0.3" quat="0.95969 0 0 0.281061" type="box"/>
    <geom name="obstacle_23" class="obstacle" pos="-0.4903 7.2604 0" quat="0.855956 0 0 0.517049" type="mesh" mesh="obstacle_23"/>
    <geom name="obstacle_24" class="obstacle" size="0.3103 0.3" pos="2.2197 3.2402 0.3" type="cylinder"/>
    <geom name="obstacle_25" class="obstacle" pos="4.3262 -2.6515 0" quat="0.889544 0 0 0.456849" type="mesh" mesh="obstacle_25"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
