<mujoco model="hard-1200004">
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
    <mesh name="obstacle_9" content_type="model/stl" file="obstacle_9.stl"/>
    <mesh name="obstacle_10_0" content_type="model/stl" file="obstacle_10_0.stl"/>
    <mesh name="obstacle_10_1" content_type="model/stl" file="obstacle_10_1.stl"/>
    <mesh name="obstacle_14" content_type="model/stl" file="obstacle_14.stl"/>
    <mesh name="obstacle_17_0" content_type="model/stl" file="obstacle_17_0.stl"/>
    <mesh name="obstacle_17_1" content_type="model/stl" file="obstacle_17_1.stl"/>
    <mesh name="obstacle_17_2" content_type="model/stl" file="obstacle_17_2.stl"/>
    <mesh name="obstacle_20" content_type="model/stl" file="obstacle_20.stl"/>
    <mesh name="obstacle_23_0" content_type="model/stl" file="obstacle_23_0.stl"/>
    <mesh name="obstacle_23_1" content_type="model/stl" file="obstacle_23_1.stl"/>
    <mesh name="obstacle_27" content_type="model/stl" file="obstacle_27.stl"/>
    <mesh name="obstacle_29_0" content_type="model/stl" file="obstacle_29_0.stl"/>
    <mesh name="obstacle_29_1" content_type="model/stl" file="obstacle_29_1.stl"/>
    <mesh name="obstacle_29_2" content_type="model/stl" file="obstacle_29_2.stl"/>
    <mesh name="obstacle_37" content_type="model/stl" file="obstacle_37.stl"/>
    <mesh name="obstacle_38" content_type="model/stl" file="obstacle_38.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="2.3097 0.075 0.3" pos="-4.0477 -0.595 0.3" quat="0.906954 0 0 0.421229" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="2.3097 0.075 0.3" pos="-3.1518 -1.3515 0.3" quat="0.906954 0 0 0.421229" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="4.4111 0.075 0.3" pos="-6.1516 4.616 0.3" quat="0.261278 0 0 0.965263" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="3.8103 0.075 0.3" pos="2.0122 -0.1529 0.3" quat="0.261278 0 0 0.965263" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="2.6923 0.075 0.3" pos="5.5379 -4.2823 0.3" quat="0.996047 0 0 -0.0888327" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_5" class="obstacle" size="2.6923 0.075 0.3" pos="5.266 -5.7943 0.3" quat="0.996047 0 0 -0.0888327" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_6" class="obstacle" size="2.5927 0.075 0.3" pos="-4.3483 4.9154 0.3" quat="0.556192 0 0 0.831054" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_7" class="obstacle" size="2.3884 0.075 0.3" pos="-1.909 -0.9982 0.3" quat="0.556192 0 0 0.831054" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_8" class="obstacle" size="0.564 0.3" pos="-0.8593 7.3914 0.3" type="cylinder"/>
    <geom name="obstacle_9" class="obstacle" pos="0.1645 0.5053 0" quat="0.998944 0 0 -0.0459338" type="mesh" mesh="obstacle_9"/>
    <geom name="obstacle_10_0" class="obstacle" pos="2.7831 1.3683 0" quat="0.995462 0 0 0.0951558" type="mesh" mesh="obstacle_10_0"/>
    <geom name="obstacle_10_1" class="obstacle" pos="2.7831 1.3683 0" quat="0.995462 0 0 0.0951558" type="mesh" mesh="obstacle_10_1"/>
    <geom name="obstacle_11" class="obstacle" size="0.5653 0.3" pos="0.6305 5.7599 0.3" type="cylinder"/>
    <geom name="obstacle_12" class="obstacle" size="0.7641 0.3" pos="-4.4642 -1.9734 0.3" type="cylinder"/>
    <geom name="obstacle_13" class="obstacle" size="0.5772 0.3" pos="-0.1735 -6.9262 0.3" type="cylinder"/>
    <geom name="obstacle_14" class="obstacle" pos="3.6814 6.811 0" quat="0.524686 0 0 0.851296" type="mesh" mesh="obstacle_14"/>
    <geom name="obstacle_15" class="obstacle" size="0.6329 0.4334 0.3" pos="-0.222 4.7964 0.3" quat="0.989991 0 0 0.141127" type="box"/>
    <geom name="obstacle_16" class="obstacle" size="0.7171 0.5209 0.3" pos="8.3104 5.6349 0.3" quat="0.628751 0 0 -0.777606" type="box"/>
    <geom name="obstacle_17_0" class="obstacle" pos="6.4566 2.7647 0" quat="0.992767 0 0 0.12006" type="mesh" mesh="obstacle_17_0"/>
    <geom name="obstacle_17_1" class="obstacle" pos="6.4566 2.7647 0" quat="0.992767 0 0 0.12006" type="mesh" mesh="obstacle_17_1"/>
    <geom name="obstacle_17_2" class="obstacle" pos="6.4566 2.7647 0" quat="0.992767 0 0 0.12006" type="mesh" mesh="obstacle_17_2"/>
    <geom name="obstacle_18" class="obstacle" size="0.5166 0.2455 0.3" pos="3.8244 3.3919 0.3" quat="0.722144 0 0 -0.691743" type="box"/>
    <geom name="obstacle_19" class="obstacle" size="0.5529 0.3" pos="3.4552 3.1419 0.3" type="cylinder"/>
    <geom name="obstacle_20" class="obstacle" pos="-3.6606 -2.83 0" quat="0.340404 0 0 -0.940279" type="mesh" mesh="obstacle_20"/>
    <geom name="obstacle_21" class="obstacle" size="0.5012 0.2303 0.3" pos="6.685 -8.2496 0.3" quat="0.0525221 0 0 -0.99862" type="box"/>
    <geom name="obstacle_22" class="obstacle" size="1.1397 0.3" pos="-3.6555 -6.2126 0.3" type="cylinder"/>
    <geom name="obstacle_23_0" class="obstacle" pos="-4.4847 -1.6549 0" quat="0.84357 0 0 0.53702" type="mesh" mesh="obstacle_23_0"/>
    <geom name="obstacle_23_1" class="obstacle" pos="-4.4847 -1.6549 0" quat="0.84357 0 0 0.53702" type="mesh" mesh="obstacle_23_1"/>
    <geom name="obstacle_24" class="obstacle" size="0.616 0.4627 0.3" pos="-7.0409 -1.2377 0.3" quat="0.662871 0 0 0.748734" type="box"/>
    <geom name="obstacle_25" class="obstacle" size="0.8134 0.3" pos="-7.2545 -5.0412 0.3" type="cylinder"/>
    <geom name="obstacle_26" class="obstacle" size="0.457 0.3" pos="-3.306 -2.1204 0.3" type="cylinder"/>
    <geom name="obstacle_27" class="obstacle" pos="5.2357 6.1503 0" quat="0.677454 0 0 -0.735565" type="mesh" mesh="obstacle_27"/>
    <geom name="obstacle_28" class="obstacle" size="1.0072 0.8508 0.3" pos="6.9174 -7.408 0.3" quat="0.600516 0 0 0.799613" type="box"/>
    <geom name="obstacle_29_0" class="obstacle" pos="-7.7476 5.7969 0" quat="0.830161 0 0 -0.557524" type="mesh" mesh="obstacle_29_0"/>
    <geom name="obstacle_29_1" class="obstacle" pos="-7.7476 5.7969 0" quat="0.830161 0 0 -0.557524" type="mesh" mesh="obstacle_29_1"/>
    <geom name="obstacle_29_2" class="obstacle" pos="-7.7476 5.7969 0" quat="0.830161 0 0 -0.557524" type="mesh" mesh="obstacle_29_2"/>
    <geom name="obstacle_30" class="obstacle" size="0.842 0.3" pos="-4.7557 6.9413 0.3" type="cylinder"/>
    <geom name="obstacle_31" class="obstacle" size="0.7119 0.4968 0.3" pos="-2.3818 0.1438 0.3" quat="0.690729 0 0 -0.723114" type="box"/>
    <geom name="obstacle_32" class="obstacle" size="0.9144 0.3" pos="-7.878 -0.5076 0.3" type="cylinder"/>
    <geom name="obstacle_33" class="obstacle" size="0.6925 0.3" pos="0.0849 1.7132 0.3" type="cylinder"/>
    <geom name="obstacle_34" class="obstacle" size="0.3626 0.3" pos="6.7108 8.3951 0.3" type="cylinder"/>
    <geom name="obstacle_35" class="obstacle" size="0.5126 0.2695 0.3" pos="3.286 -1.4383 0.3" quat="0.717179 0 0 0.696889" type="box"/>
    <geom name="obstacle_36" class="obstacle" size="0.5651 0.3134 0.3" pos="2.9037 7.9313 0.3" quat="0.755748 0 0 0.654862" type="box"/>
    <geom name="obstacle_37" class="obstacle" pos="-0.1659 5.2713 0" quat="0.426117 0 0 0.904668" type="mesh" mesh="obstacle_37"/>
    <geom name="obstacle_38" class="obstacle" pos="0.2253 0.8642 0" quat="0.775462 0 0 -0.631394" type="mesh" mesh="obstacle_38"/>
    <geom name="obstacle_39" class="obstacle" size="0.379 0.1463 0.3" pos="-6.015 2.6255 0.3" quat="0.483935 0 0 0.875104" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
