<mujoco model="medium-1100015">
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
    <mesh name="obstacle_4_3" content_type="model/stl" file="obstacle_4_3.stl"/>
    <mesh name="obstacle_7_0" content_type="model/stl" file="obstacle_7_0.stl"/>
    <mesh name="obstacle_7_1" content_type="model/stl" file="obstacle_7_1.stl"/>
    <mesh name="obstacle_7_2" content_type="model/stl" file="obstacle_7_2.stl"/>
    <mesh name="obstacle_14" content_type="model/stl" file="obstacle_14.stl"/>
    <mesh name="obstacle_15" content_type="model/stl" file="obstacle_15.stl"/>
    <mesh name="obstacle_20" content_type="model/stl" file="obstacle_20.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="2.615 0.075 0.3" pos="-5.9004 0.4279 0.3" quat="0.145676 0 0 -0.989332" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="0.4389 0.075 0.3" pos="-9.5558 -3.0287 0.3" quat="0.142163 0 0 -0.989843" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="1.0803 0.075 0.3" pos="-6.5376 -2.1436 0.3" quat="0.142163 0 0 -0.989843" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="0.8351 0.3" pos="-5.546 0.8321 0.3" type="cylinder"/>
    <geom name="obstacle_4_0" class="obstacle" pos="-0.8046 -7.4341 0" quat="0.099382 0 0 -0.995049" type="mesh" mesh="obstacle_4_0"/>
    <geom name="obstacle_4_1" class="obstacle" pos="-0.8046 -7.4341 0" quat="0.099382 0 0 -0.995049" type="mesh" mesh="obstacle_4_1"/>
    <geom name="obstacle_4_2" class="obstacle" pos="-0.8046 -7.4341 0" quat="0.099382 0 0 -0.995049" type="mesh" mesh="obstacle_4_2"/>
    <geom name="obstacle_4_3" class="obstacle" pos="-0.8046 -7.4341 0" quat="0.099382 0 0 -0.995049" type="mesh" mesh="obstacle_4_3"/>
    <geom name="obstacle_5" class="obstacle" size="0.4268 0.1906 0.3" pos="-6.1124 -5.4399 0.3" quat="0.0637032 0 0 0.997969" type="box"/>
    <geom name="obstacle_6" class="obstacle" size="0.315 0.1487 0.3" pos="-1.8702 1.6572 0.3" quat="0.212416 0 0 0.977179" type="box"/>
    <geom name="obstacle_7_0" class="obstacle" pos="-7.1844 -1.9657 0" quat="0.870293 0 0 -0.492535" type="mesh" mesh="obstacle_7_0"/>
    <geom name="obstacle_7_1" class="obstacle" pos="-7.1844 -1.9657 0" quat="0.870293 0 0 -0.492535" type="mesh" mesh="obstacle_7_1"/>
    <geom name="obstacle_7_2" class="obstacle" pos="-7.1844 -1.9657 0" quat="0.870293 0 0 -0.492535" type="mesh" mesh="obstacle_7_2"/>
    <geom name="obstacle_8" class="obstacle" size="0.5871 0.3" pos="-6.7768 -4.8081 0.3" type="cylinder"/>
    <geom name="obstacle_9" class="obstacle" size="0.2733 0.3" pos="1.302 -0.6264 0.3" type="cylinder"/>
    <geom name="obstacle_10" class="obstacle" size="0.3162 0.2539 0.3" pos="5.1793 7.7566 0.3" quat="0.575607 0 0 0.817726" type="box"/>
    <geom name="obstacle_11" class="obstacle" size="0.4687 0.2809 0.3" pos="6.8131 0.9149 0.3" quat="0.117623 0 0 -0.993058" type="box"/>
    <geom name="obstacle_12" class="obstacle" size="0.5216 0.3" pos="3.8799 -4.09 0.3" type="cylinder"/>
    <geom name="obstacle_13" class="obstacle" size="0.6507 0.5018 0.3" pos="-7.7415 3.7038 0.3" quat="0.910026 0 0 -0.414552" type="box"/>
    <geom name="obstacle_14" class="obstacle" pos="-1.0552 6.738 0" quat="0.479115 0 0 0.877752" type="mesh" mesh="obstacle_14"/>
    <geom name="obstacle_15" class="obstacle" pos="0.6044 -2.3982 0" quat="0.713966 0 0 0.70018" type="mesh" mesh="obstacle_15"/>
    <geom name="obstacle_16" class="obstacle" size="0.2611 0.3" pos="1.0576 -4.4261 0.3" type="cylinder"/>
    <geom name="obstacle_17" class="obstacle" size="0.9032 0.3" pos="-7.2114 4.9361 0.3" type="cylinder"/>
    <geom name="obstacle_18" class="obstacle" size="0.512 0.3455 0.3" pos="-2.9879 4.2964 0.3" quat="0.781207 0 0 -0.624273" type="box"/>
    <geom name="obstacle_19" class="obstacle" size="0.7743 0.3" pos="7.2974 -6.6276 0.3" type="cylinder"/>
    <geom name="obstacle_20" class="obstacle" pos="-0.1994 -7.6056 0" quat="0.451456 0 0 -0.892293" type="mesh" mesh="obstacle_20"/>
    <geom name="obstacle_21" class="obstacle" size="0.5604 0.3" pos="7.4939 4.4983 0.3" type="cylinder"/>
    <geom name="obstacle_22" class="obstacle" size="0.5817 0.3763 0.3" pos="-5.622 -4.8909 0.3" quat="0.128093 0 0 -0.991762" type="box"/>
    <geom name="obstacle_23" class="obstacle" size="0.5647 0.518 0.3" pos="-1.1752 -7.0953 0.3" quat="0.915318 0 0 0.402732" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
