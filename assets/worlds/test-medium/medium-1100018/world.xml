<mujoco model="medium-1100018">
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
    <mesh name="obstacle_1" content_type="model/stl" file="obstacle_1.stl"/>
    <mesh name="obstacle_11_0" content_type="model/stl" file="obstacle_11_0.stl"/>
    <mesh name="obstacle_11_1" content_type="model/stl" file="obstacle_11_1.stl"/>
    <mesh name="obstacle_14_0" content_type="model/stl" file="obstacle_14_0.stl"/>
    <mesh name="obstacle_14_1" content_type="model/stl" file="obstacle_14_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" pos="-0.4388 1.0796 0" quat="0.99998 0 0 0.00634996" type="mesh" mesh="obstacle_0"/>
    <geom name="obstacle_1" class="obstacle" pos="-0.1474 0.5011 0" quat="0.765132 0 0 0.643873" type="mesh" mesh="obstacle_1"/>
    <geom name="obstacle_2" class="obstacle" size="0.3875 0.3" pos="-7.6598 -5.0183 0.3" type="cylinder"/>
    <geom name="obstacle_3" class="obstacle" size="0.6029 0.3" pos="-3.9677 -5.1081 0.3" type="cylinder"/>
    <geom name="obstacle_4" class="obstacle" size="0.2594 0.2105 0.3" pos="-2.2363 -6.4561 0.3" quat="0.881909 0 0 0.47142" type="box"/>
    <geom name="obstacle_5" class="obstacle" size="0.5049 0.3" pos="4.7926 4.4858 0.3" type="cylinder"/>
    <geom name="obstacle_6" class="obstacle" size="0.6748 0.4999 0.3" pos="-4.4584 -0.8222 0.3" quat="0.498958 0 0 -0.866626" type="box"/>
    <geom name="obstacle_7" class="obstacle" size="0.6925 0.3" pos="-4.343 -0.1579 0.3" type="cylinder"/>
    <geom name="obstacle_8" class="obstacle" size="0.3667 0.3005 0.3" pos="8.0932 -6.5934 0.3" quat="0.256062 0 0 -0.96666" type="box"/>
    <geom name="obstacle_9" class="obstacle" size="0.3948 0.26 0.3" pos="5.711 -1.3317 0.3" quat="0.143648 0 0 -0.989629" type="box"/>
    <geom name="obstacle_10" class="obstacle" size="0.6253 0.3" pos="-3.6012 -0.4395 0.3" type="cylinder"/>
    <geom name="obstacle_11_0" class="obstacle" pos="4.5163 3.9012 0" quat="0.79566 0 0 0.605744" type="mesh" mesh="obstacle_11_0"/>
    <geom name="obstacle_11_1" class="obstacle" pos="4.5163 3.9012 0" quat="0.79566 0 0 0.605744" type="mesh" mesh="obstacle_11_1"/>
    <geom name="obstacle_12" class="obstacle" size="0.4335 0.276 0.3" pos="-4.366 -0.3069 0.3" quat="0.0886797 0 0 0.99606" type="box"/>
    <geom name="obstacle_13" class="obstacle" size="0.4037 0.3" pos="0.1392 -2.2307 0.3" type="cylinder"/>
    <geom name="obstacle_14_0" class="obstacle" pos="2.9901 -3.0996 0" quat="0.975558 0 0 -0.219742" type="mesh" mesh="obstacle_14_0"/>
    <geom name="obstacle_14_1" class="obstacle" pos="2.9901 -3.0996 0" quat="0.975558 0 0 -0.219742" type="mesh" mesh="obstacle_14_1"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
