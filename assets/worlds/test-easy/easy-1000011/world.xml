<mujoco model="easy-1000011">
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
    <mesh name="obstacle_0" content_type="model/stl" file="obstacle_0.stl"/>
    <mesh name="obstacle_2" content_type="model/stl" file="obstacle_2.stl"/>
    <mesh name="obstacle_3" content_type="model/stl" file="obstacle_3.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="8.15 8.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="8.15 0.075 0.3" pos="0 -8.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 8.15 0.3" pos="8.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="8.15 0.075 0.3" pos="0 8.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 8.15 0.3" pos="-8.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" pos="3.1369 -0.9097 0" quat="0.147259 0 0 0.989098" type="mesh" mesh="obstacle_0"/>
    <geom name="obstacle_1" class="obstacle" size="0.5193 0.3" pos="-2.3986 0.05 0.3" type="cylinder"/>
    <geom name="obstacle_2" class="obstacle" pos="4.3529 3.0024 0" quat="0.648412 0 0 0.76129" type="mesh" mesh="obstacle_2"/>
    <geom name="obstacle_3" class="obstacle" pos="5.5733 -1.4921 0" quat="0.0852926 0 0 -0.996356" type="mesh" mesh="obstacle_3"/>
    <geom name="obstacle_4" class="obstacle" size="0.5608 0.3" pos="0.2303 -0.7605 0.3" type="cylinder"/>
    <geom name="obstacle_5" class="obstacle" size="0.3301 0.3" pos="-3.5813 5.6809 0.3" type="cylinder"/>
    <geom name="obstacle_6" class="obstacle" size="0.3501 0.3" pos="0.1615 -5.5055 0.3" type="cylinder"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
