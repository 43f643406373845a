<mujoco model="medium-1100000">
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
    <mesh name="obstacle_3_0" content_type="model/stl" file="obstacle_3_0.stl"/>
    <mesh name="obstacle_3_1" content_type="model/stl" file="obstacle_3_1.stl"/>
    <mesh name="obstacle_4_0" content_type="model/stl" file="obstacle_4_0.stl"/>
    <mesh name="obstacle_4_1" content_type="model/stl" file="obstacle_4_1.stl"/>
    <mesh name="obstacle_6_0" content_type="model/stl" file="obstacle_6_0.stl"/>
    <mesh name="obstacle_6_1" content_type="model/stl" file="obstacle_6_1.stl"/>
    <mesh name="obstacle_9" content_type="model/stl" file="obstacle_9.stl"/>
    <mesh name="obstacle_14" content_type="model/stl" file="obstacle_14.stl"/>
    <mesh name="obstacle_15" content_type="model/stl" file="obstacle_15.stl"/>
    <mesh name="obstacle_16_0" content_type="model/stl" file="obstacle_16_0.stl"/>
    <mesh name="obstacle_16_1" content_type="model/stl" file="obstacle_16_1.stl"/>
    <mesh name="obstacle_16_2" content_type="model/stl" file="obstacle_16_2.stl"/>
    <mesh name="obstacle_18_0" content_type="model/stl" file="obstacle_18_0.stl"/>
    <mesh name="obstacle_18_1" content_type="model/stl" file="obstacle_18_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="0.5172 0.4935 0.3" pos="7.7581 4.6475 0.3" quat="0.821448 0 0 0.570283" type="box"/>
    <geom name="obstacle_1" class="obstacle" size="0.2425 0.3" pos="3.5981 6.4599 0.3" type="cylinder"/>
    <geom name="obstacle_2" class="obstacle" size="0.3912 0.3" pos="-1.2576 -1.2457 0.3" type="cylinder"/>
    <geom name="obstacle_3_0" class="obstacle" pos="-3.3011 0.2306 0" quat="0.966851 0 0 -0.255341" type="mesh" mesh="obstacle_3_0"/>
    <geom name="obstacle_3_1" class="obstacle" pos="-3.3011 0.2306 0" quat="0.966851 0 0 -0.255341" type="mesh" mesh="obstacle_3_1"/>
    <geom name="obstacle_4_0" class="obstacle" pos="3.6197 6.5057 0" quat="0.930782 0 0 -0.365575" type="mesh" mesh="obstacle_4_0"/>
    <geom name="obstacle_4_1" class="obstacle" pos="3.6197 6.5057 0" quat="0.930782 0 0 -0.365575" type="mesh" mesh="obstacle_4_1"/>
    <geom name="obstacle_5" class="obstacle" size="0.2816 0.259 0.3" pos="0.1909 5.4303 0.3" quat="0.920827 0 0 -0.389971" type="box"/>
    <geom name="obstacle_6_0" class="obstacle" pos="7.2096 4.636 0" quat="0.0504749 0 0 -0.998725" type="mesh" mesh="obstacle_6_0"/>
    <geom name="obstacle_6_1" class="obstacle" pos="7.2096 4.636 0" quat="0.0504749 0 0 -0.998725" type="mesh" mesh="obstacle_6_1"/>
    <geom name="obstacle_7" class="obstacle" size="0.4264 0.3715 0.3" pos="2.8612 -1.3283 0.3" quat="0.47872 0 0 -0.877968" type="box"/>
    <geom name="obstacle_8" class="obstacle" size="0.5928 0.3" pos="1.1271 3.0158 0.3" type="cylinder"/>
    <geom name="obstacle_9" class="obstacle" pos="-1.512 -7.7438 0" quat="0.442555 0 0 -0.896741" type="mesh" mesh="obstacle_9"/>
    <geom name="obstacle_10" class="obstacle" size="0.4321 0.3" pos="7.9985 4.053 0.3" type="cylinder"/>
    <geom name="obstacle_11" class="obstacle" size="0.7942 0.3" pos="-1.4979 -7.574 0.3" type="cylinder"/>
    <geom name="obstacle_12" class="obstacle" size="0.746 0.3" pos="1.9346 -6.7967 0.3" type="cylinder"/>
    <geom name="obstacle_13" class="obstacle" size="0.545 0.3588 0.3" pos="0.6745 2.1375 0.3" quat="0.999875 0 0 -0.0157993" type="box"/>
    <geom name="obstacle_14" class="obstacle" pos="2.9126 -2.0591 0" quat="0.853985 0 0 -0.520298" type="mesh" mesh="obstacle_14"/>
    <geom name="obstacle_15" class="obstacle" pos="-1.8962 1.683 0" quat="0.997668 0 0 0.0682469" type="mesh" mesh="obstacle_15"/>
    <geom name="obstacle_16_0" class="obstacle" pos="-7.7783 1.7461 0" quat="0.939132 0 0 0.343555" type="mesh" mesh="obstacle_16_0"/>
    <geom name="obstacle_16_1" class="obstacle" pos="-7.7783 1.7461 0" quat="0.939132 0 0 0.343555" type="mesh" mesh="obstacle_16_1"/>
    <geom name="obstacle_16_2" class="obstacle" pos="-7.7783 1.7461 0" quat="0.939132 0 0 0.343555" type="mesh" mesh="obstacle_16_2"/>
    <geom name="obstacle_17" class="obstacle" size="0.2263 0.3" pos="-7.1038 -5.7422 0.3" type="cylinder"/>
    <geom name="obstacle_18_0" class="obstacle" pos="-2.1787 -8.0001 0" quat="0.720308 0 0 0.693654" type="mesh" mesh="obstacle_18_0"/>
    <geom name="obstacle_18_1" class="obstacle" pos="-2.1787 -8.0001 0" quat="0.720308 0 0 0.693654" type="mesh" mesh="obstacle_18_1"/>
    <geom name="obstacle_19" class="obstacle" size="0.34 0.3" pos="6.0266 6.0812 0.3" type="cylinder"/>
    <geom name="obstacle_20" class="obstacle" size="0.8125 0.4683 0.3" pos="6.2913 1.9704 0.3" quat="0.0250937 0 0 -0.999685" type="box"/>
    <geom name="obstacle_21" class="obstacle" size="0.739 0.3" pos="1.5013 -7.5392 0.3" type="cylinder"/>
    <geom name="obstacle_22" class="obstacle" size="0.4588 0.4408 0.3" pos="5.8603 -3.1081 0.3" quat="0.0643019 0 0 -0.99793" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
