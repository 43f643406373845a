<mujoco model="easy-1000008">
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
  </asset>

  <worldbody>
    <geom name="floor" size="8.15 8.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="8.15 0.075 0.3" pos="0 -8.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 8.15 0.3" pos="8.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="8.15 0.075 0.3" pos="0 8.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 8.15 0.3" pos="-8.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="0.5877 0.3" pos="-1.3757 -4.3756 0.3" type="cylinder"/>
    <geom name="obstacle_1" class="obstacle" size="0.6635 0.3" pos="-4.1031 3.8653 0.3" type="cylinder"/>
    <geom name="obstacle_2" class="obstacle" size="0.4883 0.3" pos="0.6454 3.7102 0.3" type="cylinder"/>
    <geom name="obstacle_3" class="obstacle" size="0.5833 0.4008 0.3" pos="1.01 0.6808 0.3" quat="0.308006 0 0 0.951384" type="box"/>
    <geom name="obstacle_4" class="obstacle" pos="0.391 3.6137 0" quat="0.140777 0 0 -0.990041" type="mesh" mesh="obstacle_4"/>
    <geom name="obstacle_5" class="obstacle" size="0.2609 0.1187 0.3" pos="2.7794 -1.0843 0.3" quat="0.556524 0 0 0.830831" type="box"/>
    <geom name="obstacle_6" class="obstacle" size="0.2869 0.2572 0.3" pos="3.2012 5.7397 0.3" quat="0.804151 0 0 0.594425" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
