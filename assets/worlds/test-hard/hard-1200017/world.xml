<mujoco model="hard-1200017">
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
    <mesh name="obstacle_8_0" content_type="model/stl" file="obstacle_8_0.stl"/>
    <mesh name="obstacle_8_1" content_type="model/stl" file="obstacle_8_1.stl"/>
    <mesh name="obstacle_14_0" content_type="model/stl" file="obstacle_14_0.stl"/>
    <mesh name="obstacle_14_1" content_type="model/stl" file="obstacle_14_1.stl"/>
    <mesh name="obstacle_21" content_type="model/stl" file="obstacle_21.stl"/>
    <mesh name="obstacle_27_0" content_type="model/stl" file="obstacle_27_0.stl"/>
    <mesh name="obstacle_27_1" content_type="model/stl" file="obstacle_27_1.stl"/>
    <mesh name="obstacle_32" content_type="model/stl" file="obstacle_32.stl"/>
    <mesh name="obstacle_33_0" content_type="model/stl" file="obstacle_33_0.stl"/>
    <mesh name="obstacle_33_1" content_type="model/stl" file="obstacle_33_1.stl"/>
    <mesh name="obstacle_33_2" content_type="model/stl" file="obstacle_33_2.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="2.3391 0.075 0.3" pos="-4.6685 -3.7957 0.3" quat="0.0135459 0 0 -0.999908" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="4.2259 0.075 0.3" pos="2.9594 -3.5889 0.3" quat="0.0135459 0 0 -0.999908" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="3.3526 0.075 0.3" pos="-4.3632 -2.1457 0.3" quat="0.0830506 0 0 -0.996545" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="3.9938 0.075 0.3" pos="4.0677 -0.7308 0.3" quat="0.0830506 0 0 -0.996545" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="2.6176 0.075 0.3" pos="4.2369 1.4954 0.3" quat="0.831413 0 0 -0.555655" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_5" class="obstacle" size="2.6176 0.075 0.3" pos="3.1686 1.0531 0.3" quat="0.831413 0 0 -0.555655" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_6" class="obstacle" size="1.0298 0.7824 0.3" pos="-3.2944 0.6718 0.3" quat="0.825815 0 0 0.563941" type="box"/>
    <geom name="obstacle_7" class="obstacle" size="0.5879 0.1818 0.3" pos="-3.2564 0.7259 0.3" quat="0.969356 0 0 0.24566" type="box"/>
    <geom name="obstacle_8_0" class="obstacle" pos="-3.8827 -7.1848 0" quat="0.113551 0 0 -0.993532" type="mesh" mesh="obstacle_8_0"/>
    <geom name="obstacle_8_1" class="obstacle" pos="-3.8827 -7.1848 0" quat="0.113551 0 0 -0.993532" type="mesh" mesh="obstacle_8_1"/>
    <geom name="obstacle_9" class="obstacle" size="0.7354 0.3" pos="-0.2601 -3.3206 0.3" type="cylinder"/>
    <geom name="obstacle_10" class="obstacle" size="0.6579 0.5866 0.3" pos="-2.9184 -0.0591 0.3" quat="0.610266 0 0 0.792197" type="box"/>
    <geom name="obstacle_11" class="obstacle" size="0.4135 0.3" pos="-6.0188 -6.7761 0.3" type="cylinder"/>
    <geom name="obstacle_12" class="obstacle" size="0.6344 0.3" pos="-3.4543 0.5947 0.3" type="cylinder"/>
    <geom name="obstacle_13" class="obstacle" size="0.5114 0.2356 0.3" pos="-4.1116 7.3055 0.3" quat="0.542824 0 0 -0.839846" type="box"/>
    <geom name="obstacle_14_0" class="obstacle" pos="-2.5745 0.4517 0" quat="0.0434327 0 0 0.999056" type="mesh" mesh="obstacle_14_0"/>
    <geom name="obstacle_14_1" class="obstacle" pos="-2.5745 0.4517 0" quat="0.0434327 0 0 0.999056" type="mesh" mesh="obstacle_14_1"/>
    <geom name="obstacle_15" class="obstacle" size="0.4287 0.3387 0.3" pos="-0.2841 -6.1489 0.3" quat="0.274333 0 0 0.961635" type="box"/>
    <geom name="obstacle_16" class="obstacle" size="0.5971 0.4558 0.3" pos="-2.31 0.9084 0.3" quat="0.185319 0 0 -0.982678" type="box"/>
    <geom name="obstacle_17" class="obstacle" size="1.2122 0.6871 0.3" pos="-1.1696 6.6395 0.3" quat="0.477183 0 0 -0.878804" type="box"/>
    <geom name="obstacle_18" class="obstacle" size="0.5569 0.3" pos="-3.8552 -3.89 0.3" type="cylinder"/>
    <geom name="obstacle_19" class="obstacle" size="0.7444 0.3" pos="2.9581 -6.9245 0.3" type="cylinder"/>
    <geom name="obstacle_20" class="obstacle" size="0.5365 0.3" pos="-3.748 7.1569 0.3" type="cylinder"/>
    <geom name="obstacle_21" class="obstacle" pos="-8.6032 -6.3436 0" quat="0.977958 0 0 0.208802" type="mesh" mesh="obstacle_21"/>
    <geom name="obstacle_22" class="obstacle" size="0.6579 0.5874 0.3" pos="3.2066 -6.8795 0.3" quat="0.261134 0 0 0.965303" type="box"/>
    <geom name="obstacle_23" class="obstacle" size="0.7332 0.4517 0.3" pos="-6.0418 1.9664 0.3" quat="0.879588 0 0 0.475735" type="box"/>
    <geom name="obstacle_24" class="obstacle" size="0.5491 0.3" pos="7.6856 -0.2966 0.3" type="cylinder"/>
    <geom name="obstacle_25" class="obstacle" size="1.0783 0.6458 0.3" pos="0.893 6.851 0.3" quat="0.457291 0 0 0.889317" type="box"/>
    <geom name="obstacle_26" class="obstacle" size="0.313 0.3" pos="-7.5497 7.3736 0.3" type="cylinder"/>
    <geom name="obstacle_27_0" class="obstacle" pos="-4.151 3.7106 0" quat="0.731927 0 0 0.681383" type="mesh" mesh="obstacle_27_0"/>
    <geom name="obstacle_27_1" class="obstacle" pos="-4.151 3.7106 0" quat="0.731927 0 0 0.681383" type="mesh" mesh="obstacle_27_1"/>
    <geom name="obstacle_28" class="obstacle" size="0.5348 0.3" pos="-8.4086 -0.7557 0.3" type="cylinder"/>
    <geom name="obstacle_29" class="obstacle" size="0.7736 0.6316 0.3" pos="7.6024 4.6604 0.3" quat="0.997121 0 0 0.0758271" type="box"/>
    <geom name="obstacle_30" class="obstacle" size="1.0912 0.3" pos="0.1723 6.2015 0.3" type="cylinder"/>
    <geom name="obstacle_31" class="obstacle" size="0.3349 0.3" pos="3.8326 5.4639 0.3" type="cylinder"/>
    <geom name="obstacle_32" class="obstacle" pos="0.6722 -3.3947 0" quat="0.483629 0 0 -0.875273" type="mesh" mesh="obstacle_32"/>
    <geom name="obstacle_33_0" class="obstacle" pos="-2.7555 0.8912 0" quat="0.642416 0 0 0.766356" type="mesh" mesh="obstacle_33_0"/>
    <geom name="obstacle_33_1" class="obstacle" pos="-2.7555 0.8912 0" quat="0.642416 0 0 0.766356" type="mesh" mesh="obstacle_33_1"/>
    <geom name="obstacle_33_2" class="obstacle" pos="-2.7555 0.8912 0" quat="0.642416 0 0 0.766356" type="mesh" mesh="obstacle_33_2"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
