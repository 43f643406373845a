<mujoco model="easy-1000001">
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
    <mesh name="obstacle_2_0" content_type="model/stl" file="obstacle_2_0.stl"/>
    <mesh name="obstacle_2_1" content_type="model/stl" file="obstacle_2_1.stl"/>
    <mesh name="obstacle_2_2" content_type="model/stl" file="obstacle_2_2.stl"/>
    <mesh name="obstacle_4" content_type="model/stl" file="obstacle_4.stl"/>
    <mesh name="obstacle_5" content_type="model/stl" file="obstacle_5.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="8.15 8.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="8.15 0.075 0.3" pos="0 -8.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 8.15 0.3" pos="8.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="8.15 0.075 0.3" pos="0 8.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 8.15 0.3" pos="-8.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" pos="2.4089 0.9333 0" quat="0.210119 0 0 0.977676" type="mesh" mesh="obstacle_0"/>
    <geom name="obstacle_1" class="obstacle" size="0.5085 0.3" pos="-1.5286 -4.9154 0.3" type="cylinder"/>
    <geom name="obstacle_2_0" class="obstacle" pos="5.8428 1.8316 0" quat="0.988135 0 0 0.15359" type="mesh" mesh="obstacle_2_0"/>
    <geom name="obstacle_2_1" class="obstacle" pos="5.8428 1.8316 0" quat="0.988135 0 0 0.15359" type="mesh" mesh="obstacle_2_1"/>
    <geom name="obstacle_2_2" class="obstacle" pos="5.8428 1.8316 0" quat="0.988135 0 0 0.15359" type="mesh" mesh="obstacle_2_2"/>
    <geom name="obstacle_3" class="obstacle" size="0.284 0.3" pos="-2.4084 4.2654 0.3" type="cylinder"/>
    <geom name="obstacle_4" class="obstacle" pos="-2.8397 4.4133 0" quat="0.427474 0 0 -0.904028" type="mesh" mesh="obstacle_4"/>
    <geom name="obstacle_5" class="obstacle" pos="3.1263 5.6117 0" quat="0.824799 0 0 0.565426" type="mesh" mesh="obstacle_5"/>
    <geom name="obstacle_6" class="obstacle" size="0.3687 0.2579 0.3" pos="-2.4089 4.2884 0.3" quat="0.813966 0 0 0.580913" type="box"/>
    <geom name="obstacle_7" class="obstacle" size="0.4073 0.2084 0.3" pos="-3.5791 0.041 0.3" quat="0.175926 0 0 -0.984403" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
