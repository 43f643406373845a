<mujoco model="easy-1000002">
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
    <mesh name="obstacle_2" content_type="model/stl" file="obstacle_2.stl"/>
    <mesh name="obstacle_3" content_type="model/stl" file="obstacle_3.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="8.15 8.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="8.15 0.075 0.3" pos="0 -8.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 8.15 0.3" pos="8.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="8.15 0.075 0.3" pos="0 8.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 8.15 0.3" pos="-8.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="0.3183 0.1254 0.3" pos="-1.9687 1.838 0.3" quat="0.40593 0 0 0.913904" type="box"/>
    <geom name="obstacle_1" class="obstacle" size="0.4912 0.3233 0.3" pos="4.802 -1.0176 0.3" quat="0.918826 0 0 0.394662" type="box"/>
    <geom name="obstacle_2" class="obstacle" pos="2.2832 1.4746 0" quat="0.631469 0 0 -0.775401" type="mesh" mesh="obstacle_2"/>
    <geom name="obstacle_3" class="obstacle" pos="0.3716 -3.4539 0" quat="0.834567 0 0 -0.550906" type="mesh" mesh="obstacle_3"/>
    <geom name="obstacle_4" class="obstacle" size="0.2113 0.3" pos="3.5118 5.6373 0.3" type="cylinder"/>
    <geom name="obstacle_5" class="obstacle" size="0.2005 0.1736 0.3" pos="0.783 -0.7779 0.3" quat="0.410084 0 0 -0.912048" type="box"/>
    <geom name="obstacle_6" class="obstacle" size="0.3392 0.3" pos="-4.9362 5.3139 0.3" type="cylinder"/>
    <geom name="obstacle_7" class="obstacle" size="0.2596 0.3" pos="-5.2391 -1.3177 0.3" type="cylinder"/>
    <geom name="obstacle_8" class="obstacle" size="0.3898 0.3" pos="2.343 1.1784 0.3" type="cylinder"/>
    <geom name="obstacle_9" class="obstacle" size="0.3729 0.1301 0.3" pos="-3.111 3.9648 0.3" quat="0.319163 0 0 -0.9477" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
