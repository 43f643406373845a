<mujoco model="medium-1100014">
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
    <mesh name="obstacle_19_0" content_type="model/stl" file="obstacle_19_0.stl"/>
    <mesh name="obstacle_19_1" content_type="model/stl" file="obstacle_19_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="1.4948 0.075 0.3" pos="-3.3966 -1.6109 0.3" quat="0.848077 0 0 -0.529872" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="1.4948 0.075 0.3" pos="-4.6214 -2.2084 0.3" quat="0.848077 0 0 -0.529872" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="1.0434 0.075 0.3" pos="-1.226 -0.6214 0.3" quat="0.970162 0 0 0.242459" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="2.4417 0.075 0.3" pos="-5.4711 -2.8846 0.3" quat="0.970162 0 0 0.242459" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" pos="-4.9107 -2.8184 0" quat="0.57871 0 0 0.815533" type="mesh" mesh="obstacle_4"/>
    <geom name="obstacle_5" class="obstacle" size="0.6218 0.3" pos="-3.4057 4.0154 0.3" type="cylinder"/>
    <geom name="obstacle_6" class="obstacle" size="0.6166 0.3" pos="-7.9409 -1.4815 0.3" type="cylinder"/>
    <geom name="obstacle_7" class="obstacle" size="0.387 0.3" pos="-5.6773 6.3747 0.3" type="cylinder"/>
    <geom name="obstacle_8" class="obstacle" size="0.3928 0.3765 0.3" pos="-8.0219 7.6373 0.3" quat="0.947074 0 0 -0.321014" type="box"/>
    <geom name="obstacle_9" class="obstacle" size="0.3607 0.1194 0.3" pos="-4.7122 -2.2723 0.3" quat="0.889658 0 0 -0.456627" type="box"/>
    <geom name="obstacle_10" class="obstacle" size="0.583 0.3227 0.3" pos="-0.0704 -7.4137 0.3" quat="0.996956 0 0 -0.0779708" type="box"/>
    <geom name="obstacle_11" class="obstacle" size="0.3413 0.334 0.3" pos="2.4231 -3.6799 0.3" quat="0.908005 0 0 0.41896" type="box"/>
    <geom name="obstacle_12" class="obstacle" size="0.2291 0.2073 0.3" pos="6.7515 7.0743 0.3" quat="0.0827516 0 0 -0.99657" type="box"/>
    <geom name="obstacle_13" class="obstacle" size="0.8021 0.4915 0.3" pos="6.1036 -5.4667 0.3" quat="0.705513 0 0 -0.708697" type="box"/>
    <geom name="obstacle_14" class="obstacle" size="0.5993 0.3" pos="4.136 -7.9734 0.3" type="cylinder"/>
    <geom name="obstacle_15" class="obstacle" size="0.5958 0.4859 0.3" pos="6.1085 3.9898 0.3" quat="0.997843 0 0 -0.0656527" type="box"/>
    <geom name="obstacle_16" class="obstacle" size="0.4144 0.3558 0.3" pos="4.0898 -1.6756 0.3" quat="0.00894621 0 0 -0.99996" type="box"/>
    <geom name="obstacle_17" class="obstacle" size="0.357 0.1815 0.3" pos="-6.2849 2.5953 0.3" quat="0.972735 0 0 -0.231919" type="box"/>
    <geom name="obstacle_18" class="obstacle" size="0.4592 0.3" pos="-7.4283 5.2311 0.3" type="cylinder"/>
    <geom name="obstacle_19_0" class="obstacle" pos="5.8913 0.4648 0" quat="0.827223 0 0 -0.561874" type="mesh" mesh="obstacle_19_0"/>
    <geom name="obstacle_19_1" class="obstacle" pos="5.8913 0.4648 0" quat="0.827223 0 0 -0.561874" type="mesh" mesh="obstacle_19_1"/>
    <geom name="obstacle_20" class="obstacle" size="0.3994 0.3" pos="-3.1175 -7.3303 0.3" type="cylinder"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
