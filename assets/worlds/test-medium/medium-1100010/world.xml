<mujoco model="medium-1100010">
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
    <mesh name="obstacle_3" content_type="model/stl" file="obstacle_3.stl"/>
    <mesh name="obstacle_7_0" content_type="model/stl" file="obstacle_7_0.stl"/>
    <mesh name="obstacle_7_1" content_type="model/stl" file="obstacle_7_1.stl"/>
    <mesh name="obstacle_14_0" content_type="model/stl" file="obstacle_14_0.stl"/>
    <mesh name="obstacle_14_1" content_type="model/stl" file="obstacle_14_1.stl"/>
    <mesh name="obstacle_15_0" content_type="model/stl" file="obstacle_15_0.stl"/>
    <mesh name="obstacle_15_1" content_type="model/stl" file="obstacle_15_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="2.5143 0.075 0.3" pos="3.2005 7.539 0.3" quat="0.787256 0 0 0.616626" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="2.7607 0.075 0.3" pos="1.5256 0.7517 0.3" quat="0.787256 0 0 0.616626" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="0.7437 0.6247 0.3" pos="-1.9191 3.5274 0.3" quat="0.652021 0 0 0.758201" type="box"/>
    <geom name="obstacle_3" class="obstacle" pos="-3.3384 -3.8691 0" quat="0.941531 0 0 0.336926" type="mesh" mesh="obstacle_3"/>
    <geom name="obstacle_4" class="obstacle" size="0.2541 0.159 0.3" pos="4.9738 2.1218 0.3" quat="0.991845 0 0 -0.127452" type="box"/>
    <geom name="obstacle_5" class="obstacle" size="0.494 0.3" pos="-4.6161 5.7787 0.3" type="cylinder"/>
    <geom name="obstacle_6" class="obstacle" size="0.2847 0.257 0.3" pos="2.1734 -3.6569 0.3" quat="0.796447 0 0 -0.604709" type="box"/>
    <geom name="obstacle_7_0" class="obstacle" pos="-6.3993 0.374 0" quat="0.996445 0 0 0.08425" type="mesh" mesh="obstacle_7_0"/>
    <geom name="obstacle_7_1" class="obstacle" pos="-6.3993 0.374 0" quat="0.996445 0 0 0.08425" type="mesh" mesh="obstacle_7_1"/>
    <geom name="obstacle_8" class="obstacle" size="0.606 0.3" pos="2.0998 2.8053 0.3" type="cylinder"/>
    <geom name="obstacle_9" class="obstacle" size="0.843 0.3394 0.3" pos="2.8105 5.197 0.3" quat="0.0615075 0 0 0.998107" type="box"/>
    <geom name="obstacle_10" class="obstacle" size="0.6329 0.2309 0.3" pos="-2.4795 4.6019 0.3" quat="0.506996 0 0 -0.861948" type="box"/>
    <geom name="obstacle_11" class="obstacle" size="0.5934 0.3" pos="-5.4664 3.4264 0.3" type="cylinder"/>
    <geom name="obstacle_12" class="obstacle" size="0.5486 0.3" pos="-1.8715 4.7972 0.3" type="cylinder"/>
    <geom name="obstacle_13" class="obstacle" size="0.4534 0.3" pos="-6.5764 -7.3057 0.3" type="cylinder"/>
    <geom name="obstacle_14_0" class="obstacle" pos="-3.7294 -1.0939 0" quat="0.0982874 0 0 -0.995158" type="mesh" mesh="obstacle_14_0"/>
    <geom name="obstacle_14_1" class="obstacle" pos="-3.7294 -1.0939 0" quat="0.0982874 0 0 -0.995158" type="mesh" mesh="obstacle_14_1"/>
    <geom name="obstacle_15_0" class="obstacle" pos="4.355 0.3796 0" quat="0.544713 0 0 -0.838623" type="mesh" mesh="obstacle_15_0"/>
    <geom name="obstacle_15_1" class="obstacle" pos="4.355 0.3796 0" quat="0.544713 0 0 -0.838623" type="mesh" mesh="obstacle_15_1"/>
    <geom name="obstacle_16" class="obstacle" size="0.4472 0.3" pos="-0.544 1.3019 0.3" type="cylinder"/>
    <geom name="obstacle_17" class="obstacle" size="0.5357 0.3" pos="-5.3141 0.7261 0.3" type="cylinder"/>
    <geom name="obstacle_18" class="obstacle" size="0.7068 0.3" pos="-4.5886 -4.5362 0.3" type="cylinder"/>
    <geom name="obstacle_19" class="obstacle" size="0.542 0.3" pos="6.412 7.6342 0.3" type="cylinder"/>
    <geom name="obstacle_20" class="obstacle" size="0.3065 0.3" pos="6.4854 -5.6973 0.3" type="cylinder"/>
    <geom name="obstacle_21" class="obstacle" size="0.4137 0.4083 0.3" pos="-4.8068 5.8255 0.3" quat="0.932851 0 0 -0.360263" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
