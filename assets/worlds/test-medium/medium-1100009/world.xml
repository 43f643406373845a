<mujoco model="medium-1100009">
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
    <mesh name="obstacle_2_0" content_type="model/stl" file="obstacle_2_0.stl"/>
    <mesh name="obstacle_2_1" content_type="model/stl" file="obstacle_2_1.stl"/>
    <mesh name="obstacle_4_0" content_type="model/stl" file="obstacle_4_0.stl"/>
    <mesh name="obstacle_4_1" content_type="model/stl" file="obstacle_4_1.stl"/>
    <mesh name="obstacle_4_2" content_type="model/stl" file="obstacle_4_2.stl"/>
    <mesh name="obstacle_5_0" content_type="model/stl" file="obstacle_5_0.stl"/>
    <mesh name="obstacle_5_1" content_type="model/stl" file="obstacle_5_1.stl"/>
    <mesh name="obstacle_5_2" content_type="model/stl" file="obstacle_5_2.stl"/>
    <mesh name="obstacle_8_0" content_type="model/stl" file="obstacle_8_0.stl"/>
    <mesh name="obstacle_8_1" content_type="model/stl" file="obstacle_8_1.stl"/>
    <mesh name="obstacle_8_2" content_type="model/stl" file="obstacle_8_2.stl"/>
    <mesh name="obstacle_9_0" content_type="model/stl" file="obstacle_9_0.stl"/>
    <mesh name="obstacle_9_1" content_type="model/stl" file="obstacle_9_1.stl"/>
    <mesh name="obstacle_11_0" content_type="model/stl" file="obstacle_11_0.stl"/>
    <mesh name="obstacle_11_1" content_type="model/stl" file="obstacle_11_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="2.2545 0.075 0.3" pos="1.8828 7.7424 0.3" quat="0.714421 0 0 0.699716" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="2.4057 0.075 0.3" pos="1.755 1.5998 0.3" quat="0.714421 0 0 0.699716" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2_0" class="obstacle" pos="4.3007 4.0454 0" quat="0.957526 0 0 0.288347" type="mesh" mesh="obstacle_2_0"/>
    <geom name="obstacle_2_1" class="obstacle" pos="4.3007 4.0454 0" quat="0.957526 0 0 0.288347" type="mesh" mesh="obstacle_2_1"/>
    <geom name="obstacle_3" class="obstacle" size="0.5918 0.3835 0.3" pos="-4.7002 6.6612 0.3" quat="0.987568 0 0 -0.157195" type="box"/>
    <geom name="obstacle_4_0" class="obstacle" pos="-0.269 -4.354 0" quat="0.277121 0 0 -0.960835" type="mesh" mesh="obstacle_4_0"/>
    <geom name="obstacle_4_1" class="obstacle" pos="-0.269 -4.354 0" quat="0.277121 0 0 -0.960835" type="mesh" mesh="obstacle_4_1"/>
    <geom name="obstacle_4_2" class="obstacle" pos="-0.269 -4.354 0" quat="0.277121 0 0 -0.960835" type="mesh" mesh="obstacle_4_2"/>
    <geom name="obstacle_5_0" class="obstacle" pos="5.3173 8.3817 0" quat="0.993291 0 0 -0.115641" type="mesh" mesh="obstacle_5_0"/>
    <geom name="obstacle_5_1" class="obstacle" pos="5.3173 8.3817 0" quat="0.993291 0 0 -0.115641" type="mesh" mesh="obstacle_5_1"/>
    <geom name="obstacle_5_2" class="obstacle" pos="5.3173 8.3817 0" quat="0.993291 0 0 -0.115641" type="mesh" mesh="obstacle_5_2"/>
    <geom name="obstacle_6" class="obstacle" size="0.5145 0.3" pos="-7.9401 6.5912 0.3" type="cylinder"/>
    <geom name="obstacle_7" class="obstacle" size="0.516 0.3" pos="7.4474 5.3797 0.3" type="cylinder"/>
    <geom name="obstacle_8_0" class="obstacle" pos="-5.3532 3.6888 0" quat="0.606933 0 0 -0.794753" type="mesh" mesh="obstacle_8_0"/>
    <geom name="obstacle_8_1" class="obstacle" pos="-5.3532 3.6888 0" quat="0.606933 0 0 -0.794753" type="mesh" mesh="obstacle_8_1"/>
    <geom name="obstacle_8_2" class="obstacle" pos="-5.3532 3.6888 0" quat="0.606933 0 0 -0.794753" type="mesh" mesh="obstacle_8_2"/>
    <geom name="obstacle_9_0" class="obstacle" pos="4.735 0.9513 0" quat="0.971076 0 0 0.238771" type="mesh" mesh="obstacle_9_0"/>
    <geom name="obstacle_9_1" class="obstacle" pos="4.735 0.9513 0" quat="0.971076 0 0 0.238771" type="mesh" mesh="obstacle_9_1"/>
    <geom name="obstacle_10" class="obstacle" size="0.6541 0.2034 0.3" pos="-6.0918 -2.9857 0.3" quat="0.333814 0 0 0.942639" type="box"/>
    <geom name="obstacle_11_0" class="obstacle" pos="-3.3473 -0.126 0" quat="0.602354 0 0 -0.798229" type="mesh" mesh="obstacle_11_0"/>
    <geom name="obstacle_11_1" class="obstacle" pos="-3.3473 -0.126 0" quat="0.602354 0 0 -0.798229" type="mesh" mesh="obstacle_11_1"/>
    <geom name="obstacle_12" class="obstacle" size="0.2696 0.1976 0.3" pos="0.16 5.6199 0.3" quat="0.372681 0 0 -0.92796" type="box"/>
    <geom name="obstacle_13" class="obstacle" size="0.1894 0.3" pos="6.9588 8.1796 0.3" type="cylinder"/>
    <geom name="obstacle_14" class="obstacle" size="0.2962 0.3" pos="2.297 -6.2055 0.3" type="cylinder"/>
    <geom name="obstacle_15" class="obstacle" size="0.2194 0.2183 0.3" pos="-0.3401 3.8147 0.3" quat="0.871153 0 0 -0.491011" type="box"/>
    <geom name="obstacle_16" class="obstacle" size="0.3757 0.3" pos="7.292 -7.049 0.3" type="cylinder"/>
    <geom name="obstacle_17" class="obstacle" size="0.7132 0.284 0.3" pos="-0.9421 -0.8689 0.3" quat="0.217738 0 0 -0.976007" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
