<mujoco model="medium-1100012">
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
    <mesh name="obstacle_0_4" content_type="model/stl" file="obstacle_0_4.stl"/>
    <mesh name="obstacle_1_0" content_type="model/stl" file="obstacle_1_0.stl"/>
    <mesh name="obstacle_1_1" content_type="model/stl" file="obstacle_1_1.stl"/>
    <mesh name="obstacle_4_0" content_type="model/stl" file="obstacle_4_0.stl"/>
    <mesh name="obstacle_4_1" content_type="model/stl" file="obstacle_4_1.stl"/>
    <mesh name="obstacle_10_0" content_type="model/stl" file="obstacle_10_0.stl"/>
    <mesh name="obstacle_10_1" content_type="model/stl" file="obstacle_10_1.stl"/>
    <mesh name="obstacle_14_0" content_type="model/stl" file="obstacle_14_0.stl"/>
    <mesh name="obstacle_14_1" content_type="model/stl" file="obstacle_14_1.stl"/>
    <mesh name="obstacle_15_0" content_type="model/stl" file="obstacle_15_0.stl"/>
    <mesh name="obstacle_15_1" content_type="model/stl" file="obstacle_15_1.stl"/>
    <mesh name="obstacle_16" content_type="model/stl" file="obstacle_16.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0_0" class="obstacle" pos="-2.3751 -4.3564 0" quat="0.942203 0 0 -0.335042" type="mesh" mesh="obstacle_0_0"/>
    <geom name="obstacle_0_1" class="obstacle" pos="-2.3751 -4.3564 0" quat="0.942203 0 0 -0.335042" type="mesh" mesh="obstacle_0_1"/>
    <geom name="obstacle_0_2" class="obstacle" pos="-2.3751 -4.3564 0" quat="0.942203 0 0 -0.335042" type="mesh" mesh="obstacle_0_2"/>
    <geom name="obstacle_0_3" class="obstacle" pos="-2.3751 -4.3564 0" quat="0.942203 0 0 -0.335042" type="mesh" mesh="obstacle_0_3"/>
    <geom name="obstacle_0_4" class="obstacle" pos="-2.3751 -4.3564 0" quat="0.942203 0 0 -0.335042" type="mesh" mesh="obstacle_0_4"/>
    <geom name="obstacle_1_0" class="obstacle" pos="2.6368 1.2938 0" quat="0.55615 0 0 0.831082" type="mesh" mesh="obstacle_1_0"/>
    <geom name="obstacle_1_1" class="obstacle" pos="2.6368 1.2938 0" quat="0.55615 0 0 0.831082" type="mesh" mesh="obstacle_1_1"/>
    <geom name="obstacle_2" class="obstacle" size="0.2518 0.2355 0.3" pos="-0.5754 -3.9992 0.3" quat="0.0238441 0 0 -0.999716" type="box"/>
    <geom name="obstacle_3" class="obstacle" size="0.4856 0.3" pos="-2.9828 -4.4323 0.3" type="cylinder"/>
    <geom name="obstacle_4_0" class="obstacle" pos="-4.9095 3.0344 0" quat="0.886602 0 0 -0.462533" type="mesh" mesh="obstacle_4_0"/>
    <geom name="obstacle_4_1" class="obstacle" pos="-4.9095 3.0344 0" quat="0.886602 0 0 -0.462533" type="mesh" mesh="obstacle_4_1"/>
    <geom name="obstacle_5" class="obstacle" size="0.6603 0.3" pos="3.9401 -3.2899 0.3" type="cylinder"/>
    <geom name="obstacle_6" class="obstacle" size="0.5664 0.3" pos="-7.0031 0.8217 0.3" type="cylinder"/>
    <geom name="obstacle_7" class="obstacle" size="0.3707 0.3459 0.3" pos="-6.0584 4.4776 0.3" quat="0.354937 0 0 -0.93489" type="box"/>
    <geom name="obstacle_8" class="obstacle" size="0.7179 0.3562 0.3" pos="-3.187 5.0258 0.3" quat="0.890979 0 0 -0.454045" type="box"/>
    <geom name="obstacle_9" class="obstacle" size="0.5039 0.3" pos="-4.5184 -7.9832 0.3" type="cylinder"/>
    <geom name="obstacle_10_0" class="obstacle" pos="-7.4394 5.8454 0" quat="0.604467 0 0 -0.79663" type="mesh" mesh="obstacle_10_0"/>
    <geom name="obstacle_10_1" class="obstacle" pos="-7.4394 5.8454 0" quat="0.604467 0 0 -0.79663" type="mesh" mesh="obstacle_10_1"/>
    <geom name="obstacle_11" class="obstacle" size="0.7224 0.5719 0.3" pos="1.8033 4.7717 0.3" quat="0.0517732 0 0 -0.998659" type="box"/>
    <geom name="obstacle_12" class="obstacle" size="0.6343 0.3" pos="-6.8023 -6.3698 0.3" type="cylinder"/>
    <geom name="obstacle_13" class="obstacle" size="0.5133 0.3" pos="3.2909 -7.1919 0.3" type="cylinder"/>
    <geom name="obstacle_14_0" class="obstacle" pos="-2.3927 7.7417 0" quat="0.958244 0 0 -0.285952" type="mesh" mesh="obstacle_14_0"/>
    <geom name="obstacle_14_1" class="obstacle" pos="-2.3927 7.7417 0" quat="0.958244 0 0 -0.285952" type="mesh" mesh="obstacle_14_1"/>
    <geom name="obstacle_15_0" class="obstacle" pos="-7.6463 -0.15 0" quat="0.79928 0 0 0.600959" type="mesh" mesh="obstacle_15_0"/>
    <geom name="obstacle_15_1" class="obstacle" pos="-7.6463 -0.15 0" quat="0.79928 0 0 0.600959" type="mesh" mesh="obstacle_15_1"/>
    <geom name="obstacle_16" class="obstacle" pos="-5.3045 7.6071 0" quat="0.991562 0 0 -0.129634" type="mesh" mesh="obstacle_16"/>
    <geom name="obstacle_17" class="obstacle" size="0.5165 0.3" pos="-1.5022 1.4447 0.3" type="cylinder"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
