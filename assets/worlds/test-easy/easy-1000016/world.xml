<mujoco model="easy-1000016">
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
    <mesh name="obstacle_3_0" content_type="model/stl" file="obstacle_3_0.stl"/>
    <mesh name="obstacle_3_1" content_type="model/stl" file="obstacle_3_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="8.15 8.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="8.15 0.075 0.3" pos="0 -8.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 8.15 0.3" pos="8.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="8.15 0.075 0.3" pos="0 8.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 8.15 0.3" pos="-8.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" pos="4.8701 -5.2443 0" quat="0.931457 0 0 0.363852" type="mesh" mesh="obstacle_0"/>
    <geom name="obstacle_1" class="obstacle" size="0.6544 0.2613 0.3" pos="-3.4858 -3.3172 0.3" quat="0.978806 0 0 0.204791" type="box"/>
    <geom name="obstacle_2" class="obstacle" size="0.3902 0.2824 0.3" pos="-1.3903 -5.4582 0.3" quat="0.597674 0 0 -0.801739" type="box"/>
    <geom name="obstacle_3_0" class="obstacle" pos="-0.6114 5.8652 0" quat="0.520978 0 0 0.85357" type="mesh" mesh="obstacle_3_0"/>
    <geom name="obstacle_3_1" class="obstacle" pos="-0.6114 5.8652 0" quat="0.520978 0 0 0.85357" type="mesh" mesh="obstacle_3_1"/>
    <geom name="obstacle_4" class="obstacle" size="0.2586 0.3" pos="-2.3809 -0.7779 0.3" type="cylinder"/>
    <geom name="obstacle_5" class="obstacle" size="0.4023 0.3" pos="-5.3663 4.491 0.3" type="cylinder"/>
    <geom name="obstacle_6" class="obstacle" size="0.3087 0.141 0.3" pos="-0.6871 -2.8163 0.3" quat="0.996885 0 0 0.078868" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
