<mujoco model="hard-1200015">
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
    <mesh name="obstacle_9" content_type="model/stl" file="obstacle_9.stl"/>
    <mesh name="obstacle_12_0" content_type="model/stl" file="obstacle_12_0.stl"/>
    <mesh name="obstacle_12_1" content_type="model/stl" file="obstacle_12_1.stl"/>
    <mesh name="obstacle_12_2" content_type="model/stl" file="obstacle_12_2.stl"/>
    <mesh name="obstacle_13" content_type="model/stl" file="obstacle_13.stl"/>
    <mesh name="obstacle_16_0" content_type="model/stl" file="obstacle_16_0.stl"/>
    <mesh name="obstacle_16_1" content_type="model/stl" file="obstacle_16_1.stl"/>
    <mesh name="obstacle_19_0" content_type="model/stl" file="obstacle_19_0.stl"/>
    <mesh name="obstacle_19_1" content_type="model/stl" file="obstacle_19_1.stl"/>
    <mesh name="obstacle_19_2" content_type="model/stl" file="obstacle_19_2.stl"/>
    <mesh name="obstacle_22" content_type="model/stl" file="obstacle_22.stl"/>
    <mesh name="obstacle_24_0" content_type="model/stl" file="obstacle_24_0.stl"/>
    <mesh name="obstacle_24_1" content_type="model/stl" file="obstacle_24_1.stl"/>
    <mesh name="obstacle_25" content_type="model/stl" file="obstacle_25.stl"/>
    <mesh name="obstacle_26_0" content_type="model/stl" file="obstacle_26_0.stl"/>
    <mesh name="obstacle_26_1" content_type="model/stl" file="obstacle_26_1.stl"/>
    <mesh name="obstacle_27_0" content_type="model/stl" file="obstacle_27_0.stl"/>
    <mesh name="obstacle_27_1" content_type="model/stl" file="obstacle_27_1.stl"/>
    <mesh name="obstacle_27_2" content_type="model/stl" file="obstacle_27_2.stl"/>
    <mesh name="obstacle_28_0" content_type="model/stl" file="obstacle_28_0.stl"/>
    <mesh name="obstacle_28_1" content_type="model/stl" file="obstacle_28_1.stl"/>
    <mesh name="obstacle_30_0" content_type="model/stl" file="obstacle_30_0.stl"/>
    <mesh name="obstacle_30_1" content_type="model/stl" file="obstacle_30_1.stl"/>
    <mesh name="obstacle_30_2" content_type="model/stl" file="obstacle_30_2.stl"/>
    <mesh name="obstacle_33_0" content_type="model/stl" file="obstacle_33_0.stl"/>
    <mesh name="obstacle_33_1" content_type="model/stl" file="obstacle_33_1.stl"/>
    <mesh name="obstacle_37_0" content_type="model/stl" file="obstacle_37_0.stl"/>
    <mesh name="obstacle_37_1" content_type="model/stl" file="obstacle_37_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="3.4044 0.075 0.3" pos="-1.1892 1.3943 0.3" quat="0.999905 0 0 -0.0137996" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="2.138 0.075 0.3" pos="-7.8587 1.5786 0.3" quat="0.999905 0 0 -0.0137996" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="2.2607 0.075 0.3" pos="0.5475 0.6236 0.3" quat="0.937594 0 0 -0.347731" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="4.4214 0.075 0.3" pos="-5.4698 5.7993 0.3" quat="0.937594 0 0 -0.347731" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="0.6607 0.3" pos="-4.1215 0.8586 0.3" type="cylinder"/>
    <geom name="obstacle_5" class="obstacle" pos="7.8137 6.7324 0" quat="0.986963 0 0 0.160947" type="mesh" mesh="obstacle_5"/>
    <geom name="obstacle_6" class="obstacle" size="0.7884 0.3" pos="-1.3814 5.3443 0.3" type="cylinder"/>
    <geom name="obstacle_7" class="obstacle" size="0.2832 0.3" pos="5.0119 -1.1583 0.3" type="cylinder"/>
    <geom name="obstacle_8" class="obstacle" size="0.767 0.3" pos="-4.3377 4.8124 0.3" type="cylinder"/>
    <geom name="obstacle_9" class="obstacle" pos="-3.7466 3.5885 0" quat="0.278514 0 0 -0.960432" type="mesh" mesh="obstacle_9"/>
    <geom name="obstacle_10" class="obstacle" size="1.2099 0.4843 0.3" pos="-2.1242 -0.758 0.3" quat="0.956014 0 0 0.293322" type="box"/>
    <geom name="obstacle_11" class="obstacle" size="1.0059 0.3" pos="5.8398 4.4776 0.3" type="cylinder"/>
    <geom name="obstacle_12_0" class="obstacle" pos="5.8575 4.3139 0" quat="0.907732 0 0 0.41955" type="mesh" mesh="obstacle_12_0"/>
    <geom name="obstacle_12_1" class="obstacle" pos="5.8575 4.3139 0" quat="0.907732 0 0 0.41955" type="mesh" mesh="obstacle_12_1"/>
    <geom name="obstacle_12_2" class="obstacle" pos="5.8575 4.3139 0" quat="0.907732 0 0 0.41955" type="mesh" mesh="obstacle_12_2"/>
    <geom name="obstacle_13" class="obstacle" pos="-5.3491 -7.4736 0" quat="0.699821 0 0 0.714319" type="mesh" mesh="obstacle_13"/>
    <geom name="obstacle_14" class="obstacle" size="0.8061 0.3" pos="4.0546 -7.191 0.3" type="cylinder"/>
    <geom name="obstacle_15" class="obstacle" size="0.5529 0.3739 0.3" pos="-4.2375 4.2203 0.3" quat="0.372542 0 0 0.928015" type="box"/>
    <geom name="obstacle_16_0" class="obstacle" pos="6.3025 4.3126 0" quat="0.129829 0 0 0.991536" type="mesh" mesh="obstacle_16_0"/>
    <geom name="obstacle_16_1" class="obstacle" pos="6.3025 4.3126 0" quat="0.129829 0 0 0.991536" type="mesh" mesh="obstacle_16_1"/>
    <geom name="obstacle_17" class="obstacle" size="0.7405 0.3" pos="-3.831 1.0734 0.3" type="cylinder"/>
    <geom name="obstacle_18" class="obstacle" size="1.2237 0.6756 0.3" pos="4.9758 0.0585 0.3" quat="0.473312 0 0 -0.880895" type="box"/>
    <geom name="obstacle_19_0" class="obstacle" pos="-7.1508 -5.7452 0" quat="0.982696 0 0 0.185224" type="mesh" mesh="obstacle_19_0"/>
    <geom name="obstacle_19_1" class="obstacle" pos="-7.1508 -5.7452 0" quat="0.982696 0 0 0.185224" type="mesh" mesh="obstacle_19_1"/>
    <geom name="obstacle_19_2" class="obstacle" pos="-7.1508 -5.7452 0" quat="0.982696 0 0 0.185224" type="mesh" mesh="obstacle_19_2"/>
    <geom name="obstacle_20" class="obstacle" size="0.3348 0.3" pos="-3.8494 1.2305 0.3" type="cylinder"/>
    <geom name="obstacle_21" class="obstacle" size="0.6026 0.5957 0.3" pos="-6.5717 -2.8911 0.3" quat="0.793017 0 0 0.609199" type="box"/>
    <geom name="obstacle_22" class="obstacle" pos="4.7459 -0.9937 0" quat="0.741898 0 0 -0.670513" type="mesh" mesh="obstacle_22"/>
    <geom name="obstacle_23" class="obstacle" size="0.7585 0.3" pos="-2.595 -7.7319 0.3" type="cylinder"/>
    <geom name="obstacle_24_0" class="obstacle" pos="2.559 -2.5034 0" quat="0.574175 0 0 -0.818732" type="mesh" mesh="obstacle_24_0"/>
    <geom name="obstacle_24_1" class="obstacle" pos="2.559 -2.5034 0" quat="0.574175 0 0 -0.818732" type="mesh" mesh="obstacle_24_1"/>
    <geom name="obstacle_25" class="obstacle" pos="-4.5023 7.864 0" quat="0.968015 0 0 0.25089" type="mesh" mesh="obstacle_25"/>
    <geom name="obstacle_26_0" class="obstacle" pos="7.9277 7.6253 0" quat="0.530971 0 0 -0.84739" type="mesh" mesh="obstacle_26_0"/>
    <geom name="obstacle_26_1" class="obstacle" pos="7.9277 7.6253 0" quat="0.530971 0 0 -0.84739" type="mesh" mesh="obstacle_26_1"/>
    <geom name="obstacle_27_0" class="obstacle" pos="-0.9914 4.5837 0" quat="0.100924 0 0 0.994894" type="mesh" mesh="obstacle_27_0"/>
    <geom name="obstacle_27_1" class="obstacle" pos="-0.9914 4.5837 0" quat="0.100924 0 0 0.994894" type="mesh" mesh="obstacle_27_1"/>
    <geom name="obstacle_27_2" class="obstacle" pos="-0.9914 4.5837 0" quat="0.100924 0 0 0.994894" type="mesh" mesh="obstacle_27_2"/>
    <geom name="obstacle_28_0" class="obstacle" pos="-5.701 -8.0552 0" quat="0.0688418 0 0 0.997628" type="mesh" mesh="obstacle_28_0"/>
    <geom name="obstacle_28_1" class="obstacle" pos="-5.701 -8.0552 0" quat="0.0688418 0 0 0.997628" type="mesh" mesh="obstacle_28_1"/>
    <geom name="obstacle_29" class="obstacle" size="0.565 0.4647 0.3" pos="8.1488 -1.8873 0.3" quat="0.369198 0 0 -0.929351" type="box"/>
    <geom name="obstacle_30_0" class="obstacle" pos="-3.5361 4.4142 0" quat="0.907795 0 0 -0.419414" type="mesh" mesh="obstacle_30_0"/>
    <geom name="obstacle_30_1" class="obstacle" pos="-3.5361 4.4142 0" quat="0.907795 0 0 -0.419414" type="mesh" mesh="obstacle_30_1"/>
    <geom name="obstacle_30_2" class="obstacle" pos="-3.5361 4.4142 0" quat="0.907795 0 0 -0.419414" type="mesh" mesh="obstacle_30_2"/>
    <geom name="obstacle_31" class="obstacle" size="0.7906 0.3784 0.3" pos="-1.2704 4.8992 0.3" quat="0.543748 0 0 -0.839249" type="box"/>
    <geom name="obstacle_32" class="obstacle" size="0.347 0.1745 0.3" pos="-2.2827 -0.3872 0.3" quat="0.328907 0 0 0.944362" type="box"/>
    <geom name="obstacle_33_0" class="obstacle" pos="-0.4227 -6.6519 0" quat="0.973871 0 0 0.227101" type="mesh" mesh="obstacle_33_0"/>
    <geom name="obstacle_33_1" class="obstacle" pos="-0.4227 -6.6519 0" quat="0.973871 0 0 0.227101" type="mesh" mesh="obstacle_33_1"/>
    <geom name="obstacle_34" class="obstacle" size="1.0203 0.7643 0.3" pos="5.7819 3.788 0.3" quat="0.999878 0 0 -0.0155994" type="box"/>
    <geom name="obstacle_35" class="obstacle" size="0.3357 0.2491 0.3" pos="-3.4914 -5.1995 0.3" quat="0.735698 0 0 0.67731" type="box"/>
    <geom name="obstacle_36" class="obstacle" size="0.8568 0.7367 0.3" pos="-3.8758 -5.1373 0.3" quat="0.435142 0 0 -0.900362" type="box"/>
    <geom name="obstacle_37_0" class="obstacle" pos="-1.9911 -0.3548 0" quat="0.565093 0 0 -0.825027" type="mesh" mesh="obstacle_37_0"/>
    <geom name="obstacle_37_1" class="obstacle" pos="-1.9911 -0.3548 0" quat="0.565093 0 0 -0.825027" type="mesh" mesh="obstacle_37_1"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
