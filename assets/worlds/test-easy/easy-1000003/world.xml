<mujoco model="easy-1000003">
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
  </asset>

  <worldbody>
    <geom name="floor" size="8.15 8.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="8.15 0.075 0.3" pos="0 -8.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 8.15 0.3" pos="8.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="8.15 0.075 0.3" pos="0 8.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 8.15 0.3" pos="-8.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="0.4443 0.4407 0.3" pos="3.7848 2.7299 0.3" quat="0.94693 0 0 0.32144" type="box"/>
    <geom name="obstacle_1" class="obstacle" size="0.3642 0.313 0.3" pos="0.627 3.5093 0.3" quat="0.962412 0 0 0.271595" type="box"/>
    <geom name="obstacle_2_0" class="obstacle" pos="5.0268 -3.8428 0" quat="0.422812 0 0 0.906217" type="mesh" mesh="obstacle_2_0"/>
    <geom name="obstacle_2_1" class="obstacle" pos="5.0268 -3.8428 0" quat="0.422812 0 0 0.906217" type="mesh" mesh="obstacle_2_1"/>
    <geom name="obstacle_3" class="obstacle" size="0.1865 0.1707 0.3" pos="3.2775 2.7123 0.3" quat="0.925023 0 0 0.379911" type="box"/>
    <geom name="obstacle_4" class="obstacle" size="0.6053 0.2618 0.3" pos="3.9656 2.997 0.3" quat="0.991934 0 0 0.126758" type="box"/>
    <geom name="obstacle_5" class="obstacle" size="0.259 0.3" pos="-3.8203 2.1633 0.3" type="cylinder"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
