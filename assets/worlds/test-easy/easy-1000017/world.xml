<mujoco model="easy-1000017">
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
    <mesh name="obstacle_4_0" content_type="model/stl" file="obstacle_4_0.stl"/>
    <mesh name="obstacle_4_1" content_type="model/stl" file="obstacle_4_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="8.15 8.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="8.15 0.075 0.3" pos="0 -8.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 8.15 0.3" pos="8.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="8.15 0.075 0.3" pos="0 8.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 8.15 0.3" pos="-8.075 0 0.3"/>
    <geom name="obstacle_0_0" class="obstacle" pos="5.0575 -4.2643 0" quat="0.96118 0 0 -0.275923" type="mesh" mesh="obstacle_0_0"/>
    <geom name="obstacle_0_1" class="obstacle" pos="5.0575 -4.2643 0" quat="0.96118 0 0 -0.275923" type="mesh" mesh="obstacle_0_1"/>
    <geom name="obstacle_0_2" class="obstacle" pos="5.0575 -4.2643 0" quat="0.96118 0 0 -0.275923" type="mesh" mesh="obstacle_0_2"/>
    <geom name="obstacle_1" class="obstacle" size="0.4222 0.1682 0.3" pos="-3.5991 2.4733 0.3" quat="0.623684 0 0 0.781677" type="box"/>
    <geom name="obstacle_2" class="obstacle" size="0.5704 0.4482 0.3" pos="-3.9377 -2.9086 0.3" quat="0.355825 0 0 -0.934553" type="box"/>
    <geom name="obstacle_3" class="obstacle" size="0.5342 0.3" pos="2.2137 -3.1278 0.3" type="cylinder"/>
    <geom name="obstacle_4_0" class="obstacle" pos="2.326 2.0336 0" quat="0.125862 0 0 0.992048" type="mesh" mesh="obstacle_4_0"/>
    <geom name="obstacle_4_1" class="obstacle" pos="2.326 2.0336 0" quat="0.125862 0 0 0.992048" type="mesh" mesh="obstacle_4_1"/>
    <geom name="obstacle_5" class="obstacle" size="0.3807 0.3179 0.3" pos="1.8872 1.874 0.3" quat="0.720031 0 0 0.693942" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
