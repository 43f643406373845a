<mujoco model="medium-1100008">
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
    <mesh name="obstacle_8" content_type="model/stl" file="obstacle_8.stl"/>
    <mesh name="obstacle_12" content_type="model/stl" file="obstacle_12.stl"/>
    <mesh name="obstacle_13_0" content_type="model/stl" file="obstacle_13_0.stl"/>
    <mesh name="obstacle_13_1" content_type="model/stl" file="obstacle_13_1.stl"/>
    <mesh name="obstacle_13_2" content_type="model/stl" file="obstacle_13_2.stl"/>
    <mesh name="obstacle_15_0" content_type="model/stl" file="obstacle_15_0.stl"/>
    <mesh name="obstacle_15_1" content_type="model/stl" file="obstacle_15_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="0.2332 0.104 0.3" pos="-8.2222 0.609 0.3" quat="0.966339 0 0 0.257274" type="box"/>
    <geom name="obstacle_1" class="obstacle" size="0.5223 0.3" pos="-2.1578 -3.2039 0.3" type="cylinder"/>
    <geom name="obstacle_2" class="obstacle" size="0.5545 0.2921 0.3" pos="-6.4549 -3.872 0.3" quat="0.940737 0 0 0.339138" type="box"/>
    <geom name="obstacle_3" class="obstacle" size="0.3434 0.3" pos="-1.3754 -3.1411 0.3" type="cylinder"/>
    <geom name="obstacle_4" class="obstacle" size="0.4202 0.1607 0.3" pos="-4.1103 -5.3884 0.3" quat="0.301625 0 0 0.953427" type="box"/>
    <geom name="obstacle_5" class="obstacle" size="0.3993 0.3" pos="-6.2922 -7.7239 0.3" type="cylinder"/>
    <geom name="obstacle_6" class="obstacle" size="0.5991 0.3" pos="7.3567 -1.8974 0.3" type="cylinder"/>
    <geom name="obstacle_7" class="obstacle" size="0.2934 0.2549 0.3" pos="-0.2094 7.8979 0.3" quat="0.271399 0 0 -0.962467" type="box"/>
    <geom name="obstacle_8" class="obstacle" pos="-7.6678 -3.65 0" quat="0.576384 0 0 -0.817179" type="mesh" mesh="obstacle_8"/>
    <geom name="obstacle_9" class="obstacle" size="0.6581 0.5731 0.3" pos="-4.3429 -5.5321 0.3" quat="0.592248 0 0 0.805755" type="box"/>
    <geom name="obstacle_10" class="obstacle" size="0.2453 0.3" pos="4.5703 -2.9987 0.3" type="cylinder"/>
    <geom name="obstacle_11" class="obstacle" size="0.7366 0.3" pos="1.6982 -6.1872 0.3" type="cylinder"/>
    <geom name="obstacle_12" class="obstacle" pos="7.0166 -5.2076 0" quat="0.999942 0 0 0.0107998" type="mesh" mesh="obstacle_12"/>
    <geom name="obstacle_13_0" class="obstacle" pos="-3.6472 -5.4797 0" quat="0.730392 0 0 0.683028" type="mesh" mesh="obstacle_13_0"/>
    <geom name="obstacle_13_1" class="obstacle" pos="-3.6472 -5.4797 0" quat="0.730392 0 0 0.683028" type="mesh" mesh="obstacle_13_1"/>
    <geom name="obstacle_13_2" class="obstacle" pos="-3.6472 -5.4797 0" quat="0.730392 0 0 0.683028" type="mesh" mesh="obstacle_13_2"/>
    <geom name="obstacle_14" class="obstacle" size="0.6343 0.3922 0.3" pos="4.5838 -2.4334 0.3" quat="0.999245 0 0 -0.0388402" type="box"/>
    <geom name="obstacle_15_0" class="obstacle" pos="8.1828 2.8815 0" quat="0.999937 0 0 -0.0111998" type="mesh" mesh="obstacle_15_0"/>
    <geom name="obstacle_15_1" class="obstacle" pos="8.1828 2.8815 0" quat="0.999937 0 0 -0.0111998" type="mesh" mesh="obstacle_15_1"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
