<mujoco model="medium-1100017">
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
    <mesh name="obstacle_8" content_type="model/stl" file="obstacle_8.stl"/>
    <mesh name="obstacle_9_0" content_type="model/stl" file="obstacle_9_0.stl"/>
    <mesh name="obstacle_9_1" content_type="model/stl" file="obstacle_9_1.stl"/>
    <mesh name="obstacle_13_0" content_type="model/stl" file="obstacle_13_0.stl"/>
    <mesh name="obstacle_13_1" content_type="model/stl" file="obstacle_13_1.stl"/>
    <mesh name="obstacle_13_2" content_type="model/stl" file="obstacle_13_2.stl"/>
    <mesh name="obstacle_14" content_type="model/stl" file="obstacle_14.stl"/>
    <mesh name="obstacle_15" content_type="model/stl" file="obstacle_15.stl"/>
    <mesh name="obstacle_17_0" content_type="model/stl" file="obstacle_17_0.stl"/>
    <mesh name="obstacle_17_1" content_type="model/stl" file="obstacle_17_1.stl"/>
    <mesh name="obstacle_18" content_type="model/stl" file="obstacle_18.stl"/>
    <mesh name="obstacle_19_0" content_type="model/stl" file="obstacle_19_0.stl"/>
    <mesh name="obstacle_19_1" content_type="model/stl" file="obstacle_19_1.stl"/>
    <mesh name="obstacle_20" content_type="model/stl" file="obstacle_20.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="2.1789 0.075 0.3" pos="4.4852 -5.1683 0.3" quat="0.699999 0 0 -0.714144" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="1.5641 0.075 0.3" pos="4.5862 -0.1252 0.3" quat="0.699999 0 0 -0.714144" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="0.4959 0.3" pos="-7.3047 -4.0236 0.3" type="cylinder"/>
    <geom name="obstacle_3" class="obstacle" size="0.5694 0.3" pos="0.596 -6.1284 0.3" type="cylinder"/>
    <geom name="obstacle_4" class="obstacle" pos="0.1203 -1.15 0" quat="0.999917 0 0 -0.0128496" type="mesh" mesh="obstacle_4"/>
    <geom name="obstacle_5" class="obstacle" size="0.3889 0.3" pos="7.3806 -4.3473 0.3" type="cylinder"/>
    <geom name="obstacle_6" class="obstacle" size="0.1952 0.3" pos="-4.1698 5.996 0.3" type="cylinder"/>
    <geom name="obstacle_7" class="obstacle" size="0.2479 0.212 0.3" pos="-5.5452 -8.3575 0.3" quat="0.931092 0 0 0.364783" type="box"/>
    <geom name="obstacle_8" class="obstacle" pos="7.633 5.4162 0" quat="0.185417 0 0 -0.98266" type="mesh" mesh="obstacle_8"/>
    <geom name="obstacle_9_0" class="obstacle" pos="4.6298 -5.4457 0" quat="0.99444 0 0 -0.105304" type="mesh" mesh="obstacle_9_0"/>
    <geom name="obstacle_9_1" class="obstacle" pos="4.6298 -5.4457 0" quat="0.99444 0 0 -0.105304" type="mesh" mesh="obstacle_9_1"/>
    <geom name="obstacle_10" class="obstacle" size="0.3304 0.3" pos="-3.6588 3.9038 0.3" type="cylinder"/>
    <geom name="obstacle_11" class="obstacle" size="0.7534 0.3" pos="0.4886 -5.1657 0.3" type="cylinder"/>
    <geom name="obstacle_12" class="obstacle" size="0.3164 0.2302 0.3" pos="-2.8381 -0.8374 0.3" quat="0.94789 0 0 0.318598" type="box"/>
    <geom name="obstacle_13_0" class="obstacle" pos="7.9155 -7.9642 0" quat="0.662758 0 0 0.748833" type="mesh" mesh="obstacle_13_0"/>
    <geom name="obstacle_13_1" class="obstacle" pos="7.9155 -7.9642 0" quat="0.662758 0 0 0.748833" type="mesh" mesh="obstacle_13_1"/>
    <geom name="obstacle_13_2" class="obstacle" pos="7.9155 -7.9642 0" quat="0.662758 0 0 0.748833" type="mesh" mesh="obstacle_13_2"/>
    <geom name="obstacle_14" class="obstacle" pos="-5.1665 -3.5704 0" quat="0.324087 0 0 -0.946027" type="mesh" mesh="obstacle_14"/>
    <geom name="obstacle_15" class="obstacle" pos="0.4466 4.9088 0" quat="0.913984 0 0 0.405751" type="mesh" mesh="obstacle_15"/>
    <geom name="obstacle_16" class="obstacle" size="0.4746 0.3" pos="-6.7605 -6.523 0.3" type="cylinder"/>
    <geom name="obstacle_17_0" class="obstacle" pos="-3.6701 -6.0565 0" quat="0.750155 0 0 -0.661262" type="mesh" mesh="obstacle_17_0"/>
    <geom name="obstacle_17_1" class="obstacle" pos="-3.6701 -6.0565 0" quat="0.750155 0 0 -0.661262" type="mesh" mesh="obstacle_17_1"/>
    <geom name="obstacle_18" class="obstacle" pos="-6.0974 0.4346 0" quat="0.635222 0 0 0.772329" type="mesh" mesh="obstacle_18"/>
    <geom name="obstacle_19_0" class="obstacle" pos="6.5739 6.282 0" quat="0.117127 0 0 -0.993117" type="mesh" mesh="obstacle_19_0"/>
    <geom name="obstacle_19_1" class="obstacle" pos="6.5739 6.282 0" quat="0.117127 0 0 -0.993117" type="mesh" mesh="obstacle_19_1"/>
    <geom name="obstacle_20" class="obstacle" pos="6.3489 -1.963 0" quat="0.210461 0 0 0.977602" type="mesh" mesh="obstacle_20"/>
    <geom name="obstacle_21" class="obstacle" size="0.319 0.3" pos="2.2159 0.7548 0.3" type="cylinder"/>
    <geom name="obstacle_22" class="obstacle" size="0.8434 0.3" pos="-0.1696 -5.0412 0.3" type="cylinder"/>
    <geom name="obstacle_23" class="obstacle" size="0.5904 0.3" pos="-8.202 -4.0985 0.3" type="cylinder"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
