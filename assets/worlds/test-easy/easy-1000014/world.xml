<mujoco model="easy-1000014">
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
    <mesh name="obstacle_3_0" content_type="model/stl" file="obstacle_3_0.stl"/>
    <mesh name="obstacle_3_1" content_type="model/stl" file="obstacle_3_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="8.15 8.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="8.15 0.075 0.3" pos="0 -8.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 8.15 0.3" pos="8.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="8.15 0.075 0.3" pos="0 8.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 8.15 0.3" pos="-8.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" pos="2.7611 4.9659 0" quat="0.588374 0 0 -0.808589" type="mesh" mesh="obstacle_0"/>
    <geom name="obstacle_1" class="obstacle" size="0.483 0.319 0.3" pos="-1.6742 -0.433 0.3" quat="0.944509 0 0 0.328486" type="box"/>
    <geom name="obstacle_2" class="obstacle" pos="3.1441 4.2686 0" quat="0.163608 0 0 -0.986526" type="mesh" mesh="obstacle_2"/>
    <geom name="obstacle_3_0" class="obstacle" pos="2.7533 -2.8779 0" quat="0.0356887 0 0 -0.999363" type="mesh" mesh="obstacle_3_0"/>
    <geom name="obstacle_3_1" class="obstacle" pos="2.7533 -2.8779 0" quat="0.0356887 0 0 -0.999363" type="mesh" mesh="obstacle_3_1"/>
    <geom name="obstacle_4" class="obstacle" size="0.5921 0.5072 0.3" pos="-2.8184 -0.7142 0.3" quat="0.999265 0 0 -0.0383406" type="box"/>
    <geom name="obstacle_5" class="obstacle" size="0.2141 0.3" pos="-5.3736 2.9817 0.3" type="cylinder"/>
    <geom name="obstacle_6" class="obstacle" size="0.5314 0.3" pos="4.3535 -0.2055 0.3" type="cylinder"/>
    <geom name="obstacle_7" class="obstacle" size="0.7444 0.2647 0.3" pos="3.7883 0.353 0.3" quat="0.977232 0 0 -0.212175" type="box"/>
    <geom name="obstacle_8" class="obstacle" size="0.5351 0.5151 0.3" pos="3.6317 4.5824 0.3" quat="0.810934 0 0 -0.585138" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
