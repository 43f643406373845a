<mujoco model="medium-1100001">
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
    <mesh name="obstacle_7_0" content_type="model/stl" file="obstacle_7_0.stl"/>
    <mesh name="obstacle_7_1" content_type="model/stl" file="obstacle_7_1.stl"/>
    <mesh name="obstacle_7_2" content_type="model/stl" file="obstacle_7_2.stl"/>
    <mesh name="obstacle_10" content_type="model/stl" file="obstacle_10.stl"/>
    <mesh name="obstacle_11_0" content_type="model/stl" file="obstacle_11_0.stl"/>
    <mesh name="obstacle_11_1" content_type="model/stl" file="obstacle_11_1.stl"/>
    <mesh name="obstacle_11_2" content_type="model/stl" file="obstacle_11_2.stl"/>
    <mesh name="obstacle_12" content_type="model/stl" file="obstacle_12.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="0.5077 0.281 0.3" pos="-0.8523 -3.8073 0.3" quat="0.366409 0 0 -0.930454" type="box"/>
    <geom name="obstacle_1" class="obstacle" size="0.5583 0.3" pos="0.149 -0.5057 0.3" type="cylinder"/>
    <geom name="obstacle_2" class="obstacle" size="0.2978 0.3" pos="6.3317 3.1812 0.3" type="cylinder"/>
    <geom name="obstacle_3" class="obstacle" size="0.3791 0.2713 0.3" pos="-0.3908 -8.1939 0.3" quat="0.709541 0 0 0.704664" type="box"/>
    <geom name="obstacle_4" class="obstacle" size="0.7527 0.3657 0.3" pos="5.658 -3.8914 0.3" quat="0.271207 0 0 0.962521" type="box"/>
    <geom name="obstacle_5" class="obstacle" size="0.806 0.2837 0.3" pos="-2.2628 -6.576 0.3" quat="0.735766 0 0 0.677236" type="box"/>
    <geom name="obstacle_6" class="obstacle" size="0.6332 0.3" pos="5.1844 -4.2605 0.3" type="cylinder"/>
    <geom name="obstacle_7_0" class="obstacle" pos="-3.5987 3.3675 0" quat="0.199058 0 0 0.979988" type="mesh" mesh="obstacle_7_0"/>
    <geom name="obstacle_7_1" class="obstacle" pos="-3.5987 3.3675 0" quat="0.199058 0 0 0.979988" type="mesh" mesh="obstacle_7_1"/>
    <geom name="obstacle_7_2" class="obstacle" pos="-3.5987 3.3675 0" quat="0.199058 0 0 0.979988" type="mesh" mesh="obstacle_7_2"/>
    <geom name="obstacle_8" class="obstacle" size="0.5503 0.3721 0.3" pos="1.9391 -6.1202 0.3" quat="0.686887 0 0 -0.726765" type="box"/>
    <geom name="obstacle_9" class="obstacle" size="0.2846 0.2442 0.3" pos="3.5482 0.503 0.3" quat="0.869207 0 0 -0.494448" type="box"/>
    <geom name="obstacle_10" class="obstacle" pos="8.4924 -3.6927 0" quat="0.0609086 0 0 -0.998143" type="mesh" mesh="obstacle_10"/>
    <geom name="obstacle_11_0" class="obstacle" pos="1.6899 -3.6867 0" quat="0.962112 0 0 0.272654" type="mesh" mesh="obstacle_11_0"/>
    <geom name="obstacle_11_1" class="obstacle" pos="1.6899 -3.6867 0" quat="0.962112 0 0 0.272654" type="mesh" mesh="obstacle_11_1"/>
    <geom name="obstacle_11_2" class="obstacle" pos="1.6899 -3.6867 0" quat="0.962112 0 0 0.272654" type="mesh" mesh="obstacle_11_2"/>
    <geom name="obstacle_12" class="obstacle" pos="1.8134 6.5834 0" quat="0.929146 0 0 0.369713" type="mesh" mesh="obstacle_12"/>
    <geom name="obstacle_13" class="obstacle" size="0.3836 0.3" pos="2.058 -7.0178 0.3" type="cylinder"/>
    <geom name="obstacle_14" class="obstacle" size="0.6345 0.3" pos="-4.2798 0.3694 0.3" type="cylinder"/>
    <geom name="obstacle_15" class="obstacle" size="0.3008 0.3" pos="5.862 -4.0482 0.3" type="cylinder"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
