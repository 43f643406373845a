<mujoco model="easy-1000004">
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
    <mesh name="obstacle_1" content_type="model/stl" file="obstacle_1.stl"/>
    <mesh name="obstacle_4" content_type="model/stl" file="obstacle_4.stl"/>
    <mesh name="obstacle_6_0" content_type="model/stl" file="obstacle_6_0.stl"/>
    <mesh name="obstacle_6_1" content_type="model/stl" file="obstacle_6_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="8.15 8.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="8.15 0.075 0.3" pos="0 -8.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 8.15 0.3" pos="8.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="8.15 0.075 0.3" pos="0 8.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 8.15 0.3" pos="-8.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="0.6107 0.2998 0.3" pos="1.9029 -0.2476 0.3" quat="0.404284 0 0 -0.914633" type="box"/>
    <geom name="obstacle_1" class="obstacle" pos="4.055 1.8649 0" quat="0.831885 0 0 0.554948" type="mesh" mesh="obstacle_1"/>
    <geom name="obstacle_2" class="obstacle" size="0.2352 0.1962 0.3" pos="3.0348 -2.3308 0.3" quat="0.622119 0 0 0.782923" type="box"/>
    <geom name="obstacle_3" class="obstacle" size="0.4997 0.2409 0.3" pos="-0.5574 1.8393 0.3" quat="0.755814 0 0 -0.654786" type="box"/>
    <geom name="obstacle_4" class="obstacle" pos="-1.9377 -1.6974 0" quat="0.973507 0 0 0.228659" type="mesh" mesh="obstacle_4"/>
    <geom name="obstacle_5" class="obstacle" size="0.5691 0.1792 0.3" pos="-2.8871 3.9301 0.3" quat="0.906258 0 0 0.422725" type="box"/>
    <geom name="obstacle_6_0" class="obstacle" pos="4.0096 -5.8223 0" quat="0.985415 0 0 -0.170168" type="mesh" mesh="obstacle_6_0"/>
    <geom name="obstacle_6_1" class="obstacle" pos="4.0096 -5.8223 0" quat="0.985415 0 0 -0.170168" type="mesh" mesh="obstacle_6_1"/>
    <geom name="obstacle_7" class="obstacle" size="0.4484 0.2701 0.3" pos="1.3076 -4.4814 0.3" quat="0.565588 0 0 -0.824688" type="box"/>
    <geom name="obstacle_8" class="obstacle" size="0.1907 0.1701 0.3" pos="-0.2897 1.663 0.3" quat="0.985635 0 0 -0.168887" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
