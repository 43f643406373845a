<mujoco model="medium-1100004">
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
    <mesh name="obstacle_4_0" content_type="model/stl" file="obstacle_4_0.stl"/>
    <mesh name="obstacle_4_1" content_type="model/stl" file="obstacle_4_1.stl"/>
    <mesh name="obstacle_4_2" content_type="model/stl" file="obstacle_4_2.stl"/>
    <mesh name="obstacle_5" content_type="model/stl" file="obstacle_5.stl"/>
    <mesh name="obstacle_7" content_type="model/stl" file="obstacle_7.stl"/>
    <mesh name="obstacle_10" content_type="model/stl" file="obstacle_10.stl"/>
    <mesh name="obstacle_14" content_type="model/stl" file="obstacle_14.stl"/>
    <mesh name="obstacle_16" content_type="model/stl" file="obstacle_16.stl"/>
    <mesh name="obstacle_17" content_type="model/stl" file="obstacle_17.stl"/>
    <mesh name="obstacle_20_0" content_type="model/stl" file="obstacle_20_0.stl"/>
    <mesh name="obstacle_20_1" content_type="model/stl" file="obstacle_20_1.stl"/>
    <mesh name="obstacle_21_0" content_type="model/stl" file="obstacle_21_0.stl"/>
    <mesh name="obstacle_21_1" content_type="model/stl" file="obstacle_21_1.stl"/>
    <mesh name="obstacle_21_2" content_type="model/stl" file="obstacle_21_2.stl"/>
    <mesh name="obstacle_22" content_type="model/stl" file="obstacle_22.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="0.855 0.4536 0.3" pos="-0.8772 -5.9994 0.3" quat="0.595748 0 0 0.803172" type="box"/>
    <geom name="obstacle_1" class="obstacle" size="0.1879 0.1864 0.3" pos="-4.3869 -2.1151 0.3" quat="0.260796 0 0 -0.965394" type="box"/>
    <geom name="obstacle_2" class="obstacle" pos="7.7403 1.7934 0" quat="0.996407 0 0 -0.0846984" type="mesh" mesh="obstacle_2"/>
    <geom name="obstacle_3" class="obstacle" size="0.4253 0.3" pos="8.1793 1.9265 0.3" type="cylinder"/>
    <geom name="obstacle_4_0" class="obstacle" pos="3.5347 4.0372 0" quat="0.972258 0 0 -0.233913" type="mesh" mesh="obstacle_4_0"/>
    <geom name="obstacle_4_1" class="obstacle" pos="3.5347 4.0372 0" quat="0.972258 0 0 -0.233913" type="mesh" mesh="obstacle_4_1"/>
    <geom name="obstacle_4_2" class="obstacle" pos="3.5347 4.0372 0" quat="0.972258 0 0 -0.233913" type="mesh" mesh="obstacle_4_2"/>
    <geom name="obstacle_5" class="obstacle" pos="3.0898 0.6624 0" quat="0.684849 0 0 -0.728685" type="mesh" mesh="obstacle_5"/>
    <geom name="obstacle_6" class="obstacle" size="0.3723 0.3" pos="6.4943 -0.5617 0.3" type="cylinder"/>
    <geom name="obstacle_7" class="obstacle" pos="0.2102 6.4347 0" quat="0.394842 0 0 -0.918749" type="mesh" mesh="obstacle_7"/>
    <geom name="obstacle_8" class="obstacle" size="0.4113 0.3931 0.3" pos="6.5646 6.7585 0.3" quat="0.575689 0 0 0.817669" type="box"/>
    <geom name="obstacle_9" class="obstacle" size="0.7545 0.3642 0.3" pos="-3.8172 -6.4479 0.3" quat="0.439369 0 0 0.898307" type="box"/>
    <geom name="obstacle_10" class="obstacle" pos="-1.7125 -0.7896 0" quat="0.289109 0 0 -0.957296" type="mesh" mesh="obstacle_10"/>
    <geom name="obstacle_11" class="obstacle" size="0.8599 0.3" pos="-3.9658 3.2112 0.3" type="cylinder"/>
    <geom name="obstacle_12" class="obstacle" size="0.5962 0.3" pos="-4.4253 8.0095 0.3" type="cylinder"/>
    <geom name="obstacle_13" class="obstacle" size="0.5425 0.5108 0.3" pos="3.281 3.7702 0.3" quat="0.949628 0 0 0.31338" type="box"/>
    <geom name="obstacle_14" class="obstacle" pos="1.2911 -0.2252 0" quat="0.951599 0 0 0.307343" type="mesh" mesh="obstacle_14"/>
    <geom name="obstacle_15" class="obstacle" size="0.448 0.2749 0.3" pos="7.5074 -7.5963 0.3" quat="0.25611 0 0 0.966648" type="box"/>
    <geom name="obstacle_16" class="obstacle" pos="1.8856 -7.8117 0" quat="0.996909 0 0 -0.0785689" type="mesh" mesh="obstacle_16"/>
    <geom name="obstacle_17" class="obstacle" pos="-1.2279 -0.6055 0" quat="0.166517 0 0 -0.986039" type="mesh" mesh="obstacle_17"/>
    <geom name="obstacle_18" class="obstacle" size="0.5819 0.5436 0.3" pos="5.4275 -5.3649 0.3" quat="0.504624 0 0 0.863339" type="box"/>
    <geom name="obstacle_19" class="obstacle" size="0.4301 0.3" pos="1.4979 6.1218 0.3" type="cylinder"/>
    <geom name="obstacle_20_0" class="obstacle" pos="7.7406 -4.1879 0" quat="0.985347 0 0 -0.170562" type="mesh" mesh="obstacle_20_0"/>
    <geom name="obstacle_20_1" class="obstacle" pos="7.7406 -4.1879 0" quat="0.985347 0 0 -0.170562" type="mesh" mesh="obstacle_20_1"/>
    <geom name="obstacle_21_0" class="obstacle" pos="3.4412 -1.512 0" quat="0.977675 0 0 -0.210122" type="mesh" mesh="obstacle_21_0"/>
    <geom name="obstacle_21_1" class="obstacle" pos="3.4412 -1.512 0" quat="0.977675 0 0 -0.210122" type="mesh" mesh="obstacle_21_1"/>
    <geom name="obstacle_21_2" class="obstacle" pos="3.4412 -1.512 0" quat="0.977675 0 0 -0.210122" type="mesh" mesh="obstacle_21_2"/>
    <geom name="obstacle_22" class="obstacle" pos="0.1253 -3.7193 0" quat="0.012446 0 0 -0.999923" type="mesh" mesh="obstacle_22"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
