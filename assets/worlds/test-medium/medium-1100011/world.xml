<mujoco model="medium-1100011">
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
    <mesh name="obstacle_0_2" content_type="model/stl" file="obstacle_0_2.stl"/>
    <mesh name="obstacle_0_3" content_type="model/stl" file="obstacle_0_3.stl"/>
    <mesh name="obstacle_2_0" content_type="model/stl" file="obstacle_2_0.stl"/>
    <mesh name="obstacle_2_1" content_type="model/stl" file="obstacle_2_1.stl"/>
    <mesh name="obstacle_2_2" content_type="model/stl" file="obstacle_2_2.stl"/>
    <mesh name="obstacle_5" content_type="model/stl" file="obstacle_5.stl"/>
    <mesh name="obstacle_7_0" content_type="model/stl" file="obstacle_7_0.stl"/>
    <mesh name="obstacle_7_1" content_type="model/stl" file="obstacle_7_1.stl"/>
    <mesh name="obstacle_7_2" content_type="model/stl" file="obstacle_7_2.stl"/>
    <mesh name="obstacle_7_3" content_type="model/stl" file="obstacle_7_3.stl"/>
    <mesh name="obstacle_8_0" content_type="model/stl" file="obstacle_8_0.stl"/>
    <mesh name="obstacle_8_1" content_type="model/stl" file="obstacle_8_1.stl"/>
    <mesh name="obstacle_12_0" content_type="model/stl" file="obstacle_12_0.stl"/>
    <mesh name="obstacle_12_1" content_type="model/stl" file="obstacle_12_1.stl"/>
    <mesh name="obstacle_13_0" content_type="model/stl" file="obstacle_13_0.stl"/>
    <mesh name="obstacle_13_1" content_type="model/stl" file="obstacle_13_1.stl"/>
    <mesh name="obstacle_13_2" content_type="model/stl" file="obstacle_13_2.stl"/>
    <mesh name="obstacle_16_0" content_type="model/stl" file="obstacle_16_0.stl"/>
    <mesh name="obstacle_16_1" content_type="model/stl" file="obstacle_16_1.stl"/>
    <mesh name="obstacle_17" content_type="model/stl" file="obstacle_17.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0_0" class="obstacle" pos="2.5833 1.175 0" quat="0.355825 0 0 -0.934553" type="mesh" mesh="obstacle_0_0"/>
    <geom name="obstacle_0_1" class="obstacle" pos="2.5833 1.175 0" quat="0.355825 0 0 -0.934553" type="mesh" mesh="obstacle_0_1"/>
    <geom name="obstacle_0_2" class="obstacle" pos="2.5833 1.175 0" quat="0.355825 0 0 -0.934553" type="mesh" mesh="obstacle_0_2"/>
    <geom name="obstacle_0_3" class="obstacle" pos="2.5833 1.175 0" quat="0.355825 0 0 -0.934553" type="mesh" mesh="obstacle_0_3"/>
    <geom name="obstacle_1" class="obstacle" size="0.3989 0.3" pos="-5.631 -8.0218 0.3" type="cylinder"/>
    <geom name="obstacle_2_0" class="obstacle" pos="-3.3632 6.1866 0" quat="0.998109 0 0 -0.0614612" type="mesh" mesh="obstacle_2_0"/>
    <geom name="obstacle_2_1" class="obstacle" pos="-3.3632 6.1866 0" quat="0.998109 0 0 -0.0614612" type="mesh" mesh="obstacle_2_1"/>
    <geom name="obstacle_2_2" class="obstacle" pos="-3.3632 6.1866 0" quat="0.998109 0 0 -0.0614612" type="mesh" mesh="obstacle_2_2"/>
    <geom name="obstacle_3" class="obstacle" size="0.6486 0.5989 0.3" pos="-4.7845 3.05 0.3" quat="0.379537 0 0 0.925176" type="box"/>
    <geom name="obstacle_4" class="obstacle" size="0.5768 0.3" pos="2.9345 7.5729 0.3" type="cylinder"/>
    <geom name="obstacle_5" class="obstacle" pos="-5.042 2.5718 0" quat="0.981019 0 0 0.193914" type="mesh" mesh="obstacle_5"/>
    <geom name="obstacle_6" class="obstacle" size="0.4036 0.1776 0.3" pos="-3.3007 5.457 0.3" quat="0.638384 0 0 0.769718" type="box"/>
    <geom name="obstacle_7_0" class="obstacle" pos="-7.5991 6.6731 0" quat="0.999668 0 0 -0.0257472" type="mesh" mesh="obstacle_7_0"/>
    <geom name="obstacle_7_1" class="obstacle" pos="-7.5991 6.6731 0" quat="0.999668 0 0 -0.0257472" type="mesh" mesh="obstacle_7_1"/>
    <geom name="obstacle_7_2" class="obstacle" pos="-7.5991 6.6731 0" quat="0.999668 0 0 -0.0257472" type="mesh" mesh="obstacle_7_2"/>
    <geom name="obstacle_7_3" class="obstacle" pos="-7.5991 6.6731 0" quat="0.999668 0 0 -0.0257472" type="mesh" mesh="obstacle_7_3"/>
    <geom name="obstacle_8_0" class="obstacle" pos="-0.0645 7.7978 0" quat="0.264848 0 0 0.96429" type="mesh" mesh="obstacle_8_0"/>
    <geom name="obstacle_8_1" class="obstacle" pos="-0.0645 7.7978 0" quat="0.264848 0 0 0.96429" type="mesh" mesh="obstacle_8_1"/>
    <geom name="obstacle_9" class="obstacle" size="0.3123 0.2938 0.3" pos="0.0814 -5.8387 0.3" quat="0.0391863 0 0 -0.999232" type="box"/>
    <geom name="obstacle_10" class="obstacle" size="0.3932 0.3" pos="7.9677 -1.4999 0.3" type="cylinder"/>
    <geom name="obstacle_11" class="obstacle" size="0.4884 0.295 0.3" pos="6.1154 -3.3726 0.3" quat="0.980775 0 0 0.19514" type="box"/>
    <geom name="obstacle_12_0" class="obstacle" pos="5.6681 -6.7891 0" quat="0.997526 0 0 -0.070292" type="mesh" mesh="obstacle_12_0"/>
    <geom name="obstacle_12_1" class="obstacle" pos="5.6681 -6.7891 0" quat="0.997526 0 0 -0.070292" type="mesh" mesh="obstacle_12_1"/>
    <geom name="obstacle_13_0" class="obstacle" pos="-4.3827 -0.5011 0" quat="0.228655 0 0 0.973507" type="mesh" mesh="obstacle_13_0"/>
    <geom name="obstacle_13_1" class="obstacle" pos="-4.3827 -0.5011 0" quat="0.228655 0 0 0.973507" type="mesh" mesh="obstacle_13_1"/>
    <geom name="obstacle_13_2" class="obstacle" pos="-4.3827 -0.5011 0" quat="0.228655 0 0 0.973507" type="mesh" mesh="obstacle_13_2"/>
    <geom name="obstacle_14" class="obstacle" size="0.5504 0.5439 0.3" pos="-4.7315 3.2925 0.3" quat="0.338193 0 0 -0.941077" type="box"/>
    <geom name="obstacle_15" class="obstacle" size="0.602 0.3" pos="1.0735 3.9865 0.3" type="cylinder"/>
    <geom name="obstacle_16_0" class="obstacle" pos="-4.5446 0.2421 0" quat="0.7798 0 0 0.626029" type="mesh" mesh="obstacle_16_0"/>
    <geom name="obstacle_16_1" class="obstacle" pos="-4.5446 0.2421 0" quat="0.7798 0 0 0.626029" type="mesh" mesh="obstacle_16_1"/>
    <geom name="obstacle_17" class="obstacle" pos="-1.4033 -2.6722 0" quat="0.848104 0 0 0.52983" type="mesh" mesh="obstacle_17"/>
    <geom name="obstacle_18" class="obstacle" size="0.6524 0.4021 0.3" pos="-3.6961 5.7395 0.3" quat="0.133596 0 0 0.991036" type="box"/>
    <geom name="obstacle_19" class="obstacle" size="0.5895 0.5676 0.3" pos="2.4081 6.6453 0.3" quat="0.990111 0 0 -0.140286" type="box"/>
    <geom name="obstacle_20" class="obstacle" size="0.2135 0.3" pos="-3.1884 5.4014 0.3" type="cylinder"/>
    <geom name="obstacle_21" class="obstacle" size="0.5876 0.3" pos="-4.9646 2.8202 0.3" type="cylinder"/>
    <geom name="obstacle_22" class="obstacle" size="0.4576 0.3909 0.3" pos="-6.3346 -2.8056 0.3" quat="0.532115 0 0 0.846672" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
