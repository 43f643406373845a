<mujoco model="easy-1000000">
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
    <mesh name="obstacle_2_0" content_type="model/stl" file="obstacle_2_0.stl"/>
    <mesh name="obstacle_2_1" content_type="model/stl" file="obstacle_2_1.stl"/>
    <mesh name="obstacle_3" content_type="model/stl" file="obstacle_3.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="8.15 8.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="8.15 0.075 0.3" pos="0 -8.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 8.15 0.3" pos="8.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="8.15 0.075 0.3" pos="0 8.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 8.15 0.3" pos="-8.075 0 0.3"/>
    <geom name="obstacle_0_0" class="obstacle" pos="1.225 0.9038 0" quat="0.760898 0 0 0.648871" type="mesh" mesh="obstacle_0_0"/>
    <geom name="obstacle_0_1" class="obstacle" pos="1.225 0.9038 0" quat="0.760898 0 0 0.648871" type="mesh" mesh="obstacle_0_1"/>
    <geom name="obstacle_1" class="obstacle" size="0.323 0.2099 0.3" pos="3.0149 -1.8989 0.3" quat="0.692606 0 0 -0.721316" type="box"/>
    <geom name="obstacle_2_0" class="obstacle" pos="-0.8359 -1.3371 0" quat="0.991195 0 0 -0.13241" type="mesh" mesh="obstacle_2_0"/>
    <geom name="obstacle_2_1" class="obstacle" pos="-0.8359 -1.3371 0" quat="0.991195 0 0 -0.13241" type="mesh" mesh="obstacle_2_1"/>
    <geom name="obstacle_3" class="obstacle" pos="-2.3319 5.4951 0" quat="0.767509 0 0 -0.641038" type="mesh" mesh="obstacle_3"/>
    <geom name="obstacle_4" class="obstacle" size="0.5487 0.3" pos="-1.449 2.4254 0.3" type="cylinder"/>
    <geom name="obstacle_5" class="obstacle" size="0.3309 0.2199 0.3" pos="-4.1511 2.348 0.3" quat="0.253741 0 0 0.967272" type="box"/>
    <geom name="obstacle_6" class="obstacle" size="0.3311 0.1268 0.3" pos="5.9279 -2.2285 0.3" quat="0.0176954 0 0 -0.999843" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
