<mujoco model="medium-1100002">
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
    <mesh name="obstacle_5" content_type="model/stl" file="obstacle_5.stl"/>
    <mesh name="obstacle_7_0" content_type="model/stl" file="obstacle_7_0.stl"/>
    <mesh name="obstacle_7_1" content_type="model/stl" file="obstacle_7_1.stl"/>
    <mesh name="obstacle_7_2" content_type="model/stl" file="obstacle_7_2.stl"/>
    <mesh name="obstacle_13_0" content_type="model/stl" file="obstacle_13_0.stl"/>
    <mesh name="obstacle_13_1" content_type="model/stl" file="obstacle_13_1.stl"/>
    <mesh name="obstacle_15_0" content_type="model/stl" file="obstacle_15_0.stl"/>
    <mesh name="obstacle_15_1" content_type="model/stl" file="obstacle_15_1.stl"/>
    <mesh name="obstacle_17_0" content_type="model/stl" file="obstacle_17_0.stl"/>
    <mesh name="obstacle_17_1" content_type="model/stl" file="obstacle_17_1.stl"/>
    <mesh name="obstacle_17_2" content_type="model/stl" file="obstacle_17_2.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="2.0489 0.075 0.3" pos="4.264 6.0967 0.3" quat="0.995858 0 0 -0.0909242" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="2.0489 0.075 0.3" pos="3.9617 4.4552 0.3" quat="0.995858 0 0 -0.0909242" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="1.4028 0.075 0.3" pos="0.0962 8.5933 0.3" quat="0.683135 0 0 0.730292" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="1.9717 0.075 0.3" pos="0.4393 3.458 0.3" quat="0.683135 0 0 0.730292" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="0.5893 0.3" pos="2.8688 0.082 0.3" type="cylinder"/>
    <geom name="obstacle_5" class="obstacle" pos="-3.7189 -5.8623 0" quat="0.885768 0 0 -0.464128" type="mesh" mesh="obstacle_5"/>
    <geom name="obstacle_6" class="obstacle" size="0.3749 0.3742 0.3" pos="-3.9947 5.1665 0.3" quat="0.163558 0 0 0.986534" type="box"/>
    <geom name="obstacle_7_0" class="obstacle" pos="-4.397 0.8476 0" quat="0.999919 0 0 -0.0126997" type="mesh" mesh="obstacle_7_0"/>
    <geom name="obstacle_7_1" class="obstacle" pos="-4.397 0.8476 0" quat="0.999919 0 0 -0.0126997" type="mesh" mesh="obstacle_7_1"/>
    <geom name="obstacle_7_2" class="obstacle" pos="-4.397 0.8476 0" quat="0.999919 0 0 -0.0126997" type="mesh" mesh="obstacle_7_2"/>
    <geom name="obstacle_8" class="obstacle" size="0.2883 0.2393 0.3" pos="-7.9551 -0.6426 0.3" quat="0.187628 0 0 0.98224" type="box"/>
    <geom name="obstacle_9" class="obstacle" size="0.6942 0.4766 0.3" pos="-7.2762 -3.3054 0.3" quat="0.298 0 0 -0.954566" type="box"/>
    <geom name="obstacle_10" class="obstacle" size="0.7161 0.3035 0.3" pos="-6.578 1.3459 0.3" quat="0.717388 0 0 0.696673" type="box"/>
    <geom name="obstacle_11" class="obstacle" size="0.5082 0.3" pos="-7.3412 -3.5232 0.3" type="cylinder"/>
    <geom name="obstacle_12" class="obstacle" size="0.2181 0.1717 0.3" pos="-7.027 7.4019 0.3" quat="0.342753 0 0 0.939425" type="box"/>
    <geom name="obstacle_13_0" class="obstacle" pos="6.0253 2.0427 0" quat="0.424397 0 0 -0.905476" type="mesh" mesh="obstacle_13_0"/>
    <geom name="obstacle_13_1" class="obstacle" pos="6.0253 2.0427 0" quat="0.424397 0 0 -0.905476" type="mesh" mesh="obstacle_13_1"/>
    <geom name="obstacle_14" class="obstacle" size="0.5396 0.248 0.3" pos="4.506 -4.7737 0.3" quat="0.525495 0 0 0.850797" type="box"/>
    <geom name="obstacle_15_0" class="obstacle" pos="8.0714 -2.0144 0" quat="0.844321 0 0 -0.535838" type="mesh" mesh="obstacle_15_0"/>
    <geom name="obstacle_15_1" class="obstacle" pos="8.0714 -2.0144 0" quat="0.844321 0 0 -0.535838" type="mesh" mesh="obstacle_15_1"/>
    <geom name="obstacle_16" class="obstacle" size="0.4352 0.3" pos="-3.0278 6.9802 0.3" type="cylinder"/>
    <geom name="obstacle_17_0" class="obstacle" pos="6.8032 -7.5257 0" quat="0.876862 0 0 0.480741" type="mesh" mesh="obstacle_17_0"/>
    <geom name="obstacle_17_1" class="obstacle" pos="6.8032 -7.5257 0" quat="0.876862 0 0 0.480741" type="mesh" mesh="obstacle_17_1"/>
    <geom name="obstacle_17_2" class="obstacle" pos="6.8032 -7.5257 0" quat="0.876862 0 0 0.480741" type="mesh" mesh="obstacle_17_2"/>
    <geom name="obstacle_18" class="obstacle" size="0.5521 0.3018 0.3" pos="1.8997 -3.8647 0.3" quat="0.99821 0 0 0.0598143" type="box"/>
    <geom name="obstacle_19" class="obstacle" size="0.2609 0.2605 0.3" pos="-1.2449 3.9792 0.3" quat="0.00364632 0 0 0.999993" type="box"/>
    <geom name="obstacle_20" class="obstacle" size="0.317 0.1669 0.3" pos="-4.5248 5.1375 0.3" quat="0.343787 0 0 -0.939048" type="box"/>
    <geom name="obstacle_21" class="obstacle" size="0.3161 0.3" pos="4.7124 -4.6648 0.3" type="cylinder"/>
    <geom name="obstacle_22" class="obstacle" size="0.6386 0.3" pos="3.2962 6.5287 0.3" type="cylinder"/>
    <geom name="obstacle_23" class="obstacle" size="0.776 0.5546 0.3" pos="7.2483 1.5026 0.3" quat="0.646049 0 0 -0.763296" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
